// The legacy VTK files carry what ParaView needs: the declared counts match
// the data that follows, and the arrays hold the particles' values.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "io/vtk_writer.hpp"

namespace {
using namespace malt::sim;

std::vector<std::string> lines_of(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

std::size_t index_of(const std::vector<std::string>& lines, const std::string& start) {
  for (std::size_t k = 0; k < lines.size(); ++k)
    if (lines[k].rfind(start, 0) == 0) return k;
  return lines.size();
}

TEST(VtkWriter, ParticlesHavePointsVerticesAndPointData) {
  Particles p;
  p.add(Vec3(0.001, 0.002, 0.003), 0.00085, 2500);
  p.add(Vec3(0.004, 0.005, 0.006), 0.00115, 2500);
  p.v[1] = Vec3(0.1, -0.2, 0.3);
  p.id[0] = 7;
  p.id[1] = 9;
  const std::string path = ::testing::TempDir() + "malt_particles_test.vtk";
  std::string error;
  ASSERT_TRUE(write_particles_vtk(p, path, error)) << error;
  const auto l = lines_of(path);
  ASSERT_GE(l.size(), 4U);
  EXPECT_EQ(l[0], "# vtk DataFile Version 3.0");
  EXPECT_EQ(l[2], "ASCII");
  EXPECT_EQ(l[3], "DATASET POLYDATA");
  const std::size_t pts = index_of(l, "POINTS 2 double");
  ASSERT_LT(pts, l.size());
  EXPECT_EQ(l[pts + 2], "0.004 0.005 0.006");
  const std::size_t verts = index_of(l, "VERTICES 2 4");
  ASSERT_LT(verts, l.size());
  EXPECT_EQ(l[verts + 2], "1 1");
  ASSERT_LT(index_of(l, "POINT_DATA 2"), l.size());
  const std::size_t rad = index_of(l, "SCALARS radius double 1");
  ASSERT_LT(rad + 3, l.size());
  EXPECT_EQ(l[rad + 3], "0.00115");
  const std::size_t vel = index_of(l, "VECTORS velocity double");
  ASSERT_LT(vel + 2, l.size());
  EXPECT_EQ(l[vel + 2], "0.1 -0.2 0.3");
  ASSERT_LT(index_of(l, "FIELD FieldData 1"), l.size());
  const std::size_t id = index_of(l, "id 1 2 unsigned_int");
  ASSERT_LT(id + 2, l.size());
  EXPECT_EQ(l[id + 1], "7");
  EXPECT_EQ(l[id + 2], "9");
  EXPECT_FALSE(std::ifstream(path + ".tmp").good());
  std::remove(path.c_str());
}

TEST(VtkWriter, MeshHasItsTrianglesMovedByTheOffset) {
  const TriangleMesh m = intruder_mesh(IntruderGeometry{}, 8);
  const std::string path = ::testing::TempDir() + "malt_mesh_test.vtk";
  std::string error;
  ASSERT_TRUE(write_mesh_vtk(m, Vec3(1, 2, 3), path, error)) << error;
  const auto l = lines_of(path);
  const std::size_t pts = index_of(l, "POINTS " + std::to_string(m.vertices.size()) + " double");
  ASSERT_LT(pts + 1, l.size());
  EXPECT_EQ(l[pts + 1], "1 2 3");  // vertex 0 is the apex
  const std::size_t polys =
      index_of(l, "POLYGONS " + std::to_string(m.triangles.size()) + " " + std::to_string(4 * m.triangles.size()));
  ASSERT_LT(polys, l.size());
  EXPECT_EQ(l.size(), polys + 1 + m.triangles.size());
  std::remove(path.c_str());
}

}  // namespace
