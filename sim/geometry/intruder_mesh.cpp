#include "geometry/intruder_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "atomic_file.hpp"

namespace malt::sim {

namespace {

// Builds the mesh face by face. Every solid here is convex, so a face is
// outward when a point inside the solid lies behind it: faces may be listed
// in either order and are turned round here, one rule for all three shapes
// instead of a hand-checked winding per face.
class MeshBuilder {
 public:
  explicit MeshBuilder(const Vec3& interior) : interior_(interior) {}

  std::uint32_t vertex(const Vec3& v) {
    m_.vertices.push_back(v);
    return static_cast<std::uint32_t>(m_.vertices.size() - 1);
  }

  /// A planar convex polygon, split into a fan from its first corner.
  void polygon(std::vector<std::uint32_t> idx) {
    const auto& v = m_.vertices;
    // Newell's normal: robust for any planar polygon, whatever its first corner.
    Vec3 n = Vec3::Zero();
    for (std::size_t k = 0; k < idx.size(); ++k) n += v[idx[k]].cross(v[idx[(k + 1) % idx.size()]]);
    if (n.dot(v[idx[0]] - interior_) < 0.0) std::reverse(idx.begin(), idx.end());
    for (std::size_t k = 1; k + 1 < idx.size(); ++k) m_.triangles.push_back({idx[0], idx[k], idx[k + 1]});
  }

  TriangleMesh take() { return std::move(m_); }

 private:
  Vec3 interior_;
  TriangleMesh m_;
};

// Apex, a rim of n corners at the top of the tip, a lid of n corners at the
// top of the body. Without a body the rim is the lid, so that no zero-height
// side faces (degenerate triangles) are made.
TriangleMesh cone_mesh(const IntruderGeometry& g, int n) {
  const double R = g.base_half_width, h = g.tip_height(), top = g.height();
  MeshBuilder b(Vec3(0, 0, 0.5 * top));  // the axis strictly inside, for any body length
  const std::uint32_t apex = b.vertex(Vec3::Zero());
  std::vector<std::uint32_t> rim(n), lid(n);
  for (int k = 0; k < n; ++k) {
    const double phi = 2.0 * M_PI * k / n;
    rim[k] = b.vertex(Vec3(R * std::cos(phi), R * std::sin(phi), h));
  }
  const bool body = g.body_length > 0.0;
  for (int k = 0; k < n; ++k) {
    const double phi = 2.0 * M_PI * k / n;
    lid[k] = body ? b.vertex(Vec3(R * std::cos(phi), R * std::sin(phi), top)) : rim[k];
  }
  // The lid is a fan from its centre rather than from one corner: no
  // needle-thin triangles, which LIGGGHTS's mesh checks warn about.
  const std::uint32_t centre = b.vertex(Vec3(0, 0, top));
  for (int k = 0; k < n; ++k) {
    const int k1 = (k + 1) % n;
    b.polygon({apex, rim[k], rim[k1]});
    if (body) b.polygon({rim[k], rim[k1], lid[k1], lid[k]});
    b.polygon({centre, lid[k], lid[k1]});
  }
  return b.take();
}

// A polyhedron (SP, TP): the faces of the engine's own surface, so that the
// mesh and the engine cannot disagree. A corner shared by several faces is
// one vertex: the faces were built from the same corner points, so equal
// coordinates are the same corner.
TriangleMesh polyhedron_mesh(const IntruderSurface& surface) {
  MeshBuilder b(Vec3(0, 0, 0.5 * surface.geometry().height()));
  std::vector<Vec3> corners;
  std::vector<std::uint32_t> ids;
  for (const IntruderSurface::Face& f : surface.faces()) {
    std::vector<std::uint32_t> idx;
    for (const Vec3& v : f.v) {
      const auto it = std::find(corners.begin(), corners.end(), v);
      if (it != corners.end()) {
        idx.push_back(ids[static_cast<std::size_t>(it - corners.begin())]);
      } else {
        corners.push_back(v);
        ids.push_back(b.vertex(v));
        idx.push_back(ids.back());
      }
    }
    b.polygon(std::move(idx));
  }
  return b.take();
}

}  // namespace

TriangleMesh intruder_mesh(const IntruderGeometry& g, int segments) {
  const IntruderSurface surface(g);
  if (!surface.faces().empty()) return polyhedron_mesh(surface);
  return cone_mesh(g, std::max(3, segments));
}

Vec3 triangle_normal(const TriangleMesh& m, std::size_t k) {
  const auto& t = m.triangles[k];
  const Vec3 n = (m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]);
  const double len = n.norm();
  return len > 0.0 ? Vec3(n / len) : Vec3(Vec3::Zero());
}

double mesh_volume(const TriangleMesh& m) {
  double six_v = 0.0;
  for (const auto& t : m.triangles) six_v += m.vertices[t[0]].dot(m.vertices[t[1]].cross(m.vertices[t[2]]));
  return six_v / 6.0;
}

bool write_stl_ascii(const TriangleMesh& m, const Vec3& offset, const std::string& path, std::string& error) {
  return write_file_atomically(
      path,
      [&](std::ostream& out, std::string&) {
        // 17 significant digits: the corners round-trip exactly, so the
        // mesh readers' duplicate-node matching sees shared corners as equal.
        char line[200];
        out << "solid intruder\n";
        for (std::size_t k = 0; k < m.triangles.size(); ++k) {
          const Vec3 n = triangle_normal(m, k);
          std::snprintf(line, sizeof line, "  facet normal %.17g %.17g %.17g\n    outer loop\n", n.x(), n.y(), n.z());
          out << line;
          for (std::uint32_t i : m.triangles[k]) {
            const Vec3 v = m.vertices[i] + offset;
            std::snprintf(line, sizeof line, "      vertex %.17g %.17g %.17g\n", v.x(), v.y(), v.z());
            out << line;
          }
          out << "    endloop\n  endfacet\n";
        }
        out << "endsolid intruder\n";
        return true;
      },
      error);
}

}  // namespace malt::sim
