#include "io/vtk_writer.hpp"

#include <cstdio>

#include "atomic_file.hpp"

namespace malt::sim {

namespace {

// ASCII rather than binary: legacy binary must be big-endian and is easy to
// get subtly wrong; ASCII can be checked by eye and diffed. 9 significant
// digits keep positions to the nanometre in a metre-sized box, more than a
// picture needs.
void put3(std::ostream& out, const Vec3& v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%.9g %.9g %.9g\n", v.x(), v.y(), v.z());
  out << buf;
}

void put1(std::ostream& out, double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.9g\n", x);
  out << buf;
}

void header(std::ostream& out, const char* title) {
  out << "# vtk DataFile Version 3.0\n" << title << "\nASCII\nDATASET POLYDATA\n";
}

}  // namespace

bool write_particles_vtk(const Particles& p, const std::string& path, std::string& error) {
  return write_file_atomically(
      path,
      [&](std::ostream& out, std::string&) {
        const std::size_t n = p.size();
        header(out, "MALT-RT DEM grains");
        out << "POINTS " << n << " double\n";
        for (const Vec3& x : p.x) put3(out, x);
        out << "VERTICES " << n << ' ' << 2 * n << '\n';
        for (std::size_t i = 0; i < n; ++i) out << "1 " << i << '\n';
        out << "POINT_DATA " << n << '\n';
        out << "SCALARS radius double 1\nLOOKUP_TABLE default\n";
        for (double r : p.r) put1(out, r);
        out << "VECTORS velocity double\n";
        for (const Vec3& v : p.v) put3(out, v);
        // A FIELD array, not a second SCALARS: VTK's legacy reader keeps only
        // the first SCALARS block unless told to read all of them.
        out << "FIELD FieldData 1\nid 1 " << n << " unsigned_int\n";
        for (std::uint32_t id : p.id) out << id << '\n';
        return true;
      },
      error);
}

bool write_mesh_vtk(const TriangleMesh& m, const Vec3& offset, const std::string& path, std::string& error) {
  return write_file_atomically(
      path,
      [&](std::ostream& out, std::string&) {
        header(out, "MALT-RT intruder");
        out << "POINTS " << m.vertices.size() << " double\n";
        for (const Vec3& v : m.vertices) put3(out, v + offset);
        out << "POLYGONS " << m.triangles.size() << ' ' << 4 * m.triangles.size() << '\n';
        for (const auto& t : m.triangles) out << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
        return true;
      },
      error);
}

}  // namespace malt::sim
