// The intruder meshes are closed, outward and of the right volume: what the
// LIGGGHTS mesh checks and ParaView's normals rely on, and what makes the
// mesh the same solid as the engine's analytic surface.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <string>
#include <utility>

#include "geometry/intruder_mesh.hpp"
#include "malt/geometry.hpp"

namespace {
using namespace malt::sim;

IntruderGeometry geometry(malt::Shape shape, double tip_deg, double body) {
  IntruderGeometry g;
  g.shape = shape;
  g.tip_half_angle = tip_deg * M_PI / 180.0;
  g.base_half_width = 0.01;
  g.prism_length = 0.03;
  g.body_length = body;
  return g;
}

// V_tip + V_body of the exact solid: the model's V_p at full burial (Eq. 5).
double analytic_volume(const IntruderGeometry& g) {
  malt::Intruder tool;
  tool.shape = g.shape;
  tool.tip_half_angle = g.tip_half_angle;
  tool.base_half_width = g.base_half_width;
  tool.prism_length = g.prism_length;
  tool.body_length = g.body_length;
  malt::Geometry<double> model;
  model.configure(tool);
  return model.at(model.total_length()).volume;
}

struct Case {
  malt::Shape shape;
  double tip_deg, body;
};
const Case kCases[] = {{malt::Shape::cone, 30, 0.05},           {malt::Shape::cone, 15, 0.0},
                       {malt::Shape::cone, 60, 0.02},           {malt::Shape::square_pyramid, 30, 0.05},
                       {malt::Shape::square_pyramid, 45, 0.0},  {malt::Shape::square_pyramid, 10, 0.01},
                       {malt::Shape::triangular_prism, 30, 0.05}, {malt::Shape::triangular_prism, 20, 0.0},
                       {malt::Shape::triangular_prism, 70, 0.01}};

std::string name(const Case& c) {
  return std::to_string(static_cast<int>(c.shape)) + "/" + std::to_string(c.tip_deg) + "/" + std::to_string(c.body);
}

TEST(IntruderMesh, EveryEdgeIsSharedByTwoTrianglesWithOppositeOrientation) {
  for (const Case& c : kCases) {
    const TriangleMesh m = intruder_mesh(geometry(c.shape, c.tip_deg, c.body));
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
    for (const auto& t : m.triangles)
      for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
    for (const auto& [edge, count] : directed) {
      // Once in each direction: two triangles share it, wound oppositely.
      EXPECT_EQ(count, 1) << name(c) << " edge " << edge.first << "-" << edge.second;
      const auto back = directed.find({edge.second, edge.first});
      EXPECT_TRUE(back != directed.end() && back->second == 1) << name(c) << " edge " << edge.first << "-" << edge.second;
    }
    // Euler: V - E + F = 2 for a closed surface of genus 0.
    const long v = static_cast<long>(m.vertices.size()), f = static_cast<long>(m.triangles.size());
    EXPECT_EQ(v - static_cast<long>(directed.size()) / 2 + f, 2) << name(c);
  }
}

TEST(IntruderMesh, NormalsPointOutOfTheSolid) {
  for (const Case& c : kCases) {
    const IntruderGeometry g = geometry(c.shape, c.tip_deg, c.body);
    const TriangleMesh m = intruder_mesh(g);
    const IntruderSurface surface(g);
    const Vec3 inside(0, 0, 0.5 * g.height());
    for (std::size_t k = 0; k < m.triangles.size(); ++k) {
      const auto& t = m.triangles[k];
      const Vec3 centroid = (m.vertices[t[0]] + m.vertices[t[1]] + m.vertices[t[2]]) / 3.0;
      const Vec3 n = triangle_normal(m, k);
      ASSERT_NEAR(n.norm(), 1.0, 1e-12) << name(c) << " degenerate triangle " << k;
      EXPECT_GT(n.dot(centroid - inside), 0.0) << name(c) << " triangle " << k;
      // A point just outside the facet is outside the analytic solid. The
      // cone's facets are chords: they lie inside the cone by up to the
      // sagitta R (1 - cos(π/64)), so step out by that much more.
      const double sagitta = c.shape == malt::Shape::cone ? g.base_half_width * (1 - std::cos(M_PI / 64)) : 0.0;
      EXPECT_GE(surface.query(centroid).gap, -sagitta - 1e-15) << name(c) << " triangle " << k;
      EXPECT_GT(surface.query(centroid + (sagitta + 1e-6) * n).gap, 0.0) << name(c) << " triangle " << k;
      if (c.shape != malt::Shape::cone) {
        // Exact faces: on the analytic surface, with its normal.
        const SurfaceQuery q = surface.query(centroid + 1e-7 * n);
        EXPECT_NEAR(q.gap, 1e-7, 1e-12) << name(c) << " triangle " << k;
        EXPECT_NEAR(q.normal.dot(n), 1.0, 1e-9) << name(c) << " triangle " << k;
      }
    }
  }
}

TEST(IntruderMesh, VolumeIsTheSolidsVolume) {
  for (const Case& c : kCases) {
    const IntruderGeometry g = geometry(c.shape, c.tip_deg, c.body);
    const double exact = analytic_volume(g), meshed = mesh_volume(intruder_mesh(g, 64));
    const double tolerance = c.shape == malt::Shape::cone ? 0.01 : 1e-9;
    EXPECT_NEAR(meshed / exact, 1.0, tolerance) << name(c);
    if (c.shape == malt::Shape::cone) {
      // The inscribed polygon's area ratio, exactly.
      EXPECT_NEAR(meshed / exact, std::sin(2 * M_PI / 64) * 64 / (2 * M_PI), 1e-12) << name(c);
    }
  }
}

TEST(IntruderMesh, ConeSegmentsAreHonouredAndClamped) {
  const IntruderGeometry g = geometry(malt::Shape::cone, 30, 0.05);
  EXPECT_EQ(intruder_mesh(g, 16).triangles.size(), 16U * 4U);  // tip, 2 body, lid per segment
  EXPECT_EQ(intruder_mesh(g, 1).triangles.size(), 3U * 4U);
}

TEST(IntruderMesh, StlIsWrittenAtomicallyWithOneFacetPerTriangle) {
  const TriangleMesh m = intruder_mesh(geometry(malt::Shape::square_pyramid, 30, 0.05));
  const std::string path = ::testing::TempDir() + "malt_intruder_test.stl";
  std::string error;
  ASSERT_TRUE(write_stl_ascii(m, Vec3(1, 2, 3), path, error)) << error;
  std::ifstream in(path);
  ASSERT_TRUE(in.good());
  std::string word, first;
  in >> first;
  EXPECT_EQ(first, "solid");
  std::size_t facets = 0, vertices = 0;
  double min_z = 1e300;
  while (in >> word) {
    if (word == "facet") ++facets;
    if (word == "vertex") {
      double x, y, z;
      in >> x >> y >> z;
      min_z = std::fmin(min_z, z);
      ++vertices;
    }
  }
  EXPECT_EQ(facets, m.triangles.size());
  EXPECT_EQ(vertices, 3 * m.triangles.size());
  EXPECT_DOUBLE_EQ(min_z, 3.0);  // the apex, moved by the offset
  EXPECT_FALSE(std::ifstream(path + ".tmp").good());
  std::remove(path.c_str());
}

TEST(IntruderMesh, StlWriteFailureNamesThePath) {
  std::string error;
  EXPECT_FALSE(write_stl_ascii(intruder_mesh(IntruderGeometry{}), Vec3::Zero(), "/nonexistent-dir/x.stl", error));
  EXPECT_NE(error.find("/nonexistent-dir/x.stl"), std::string::npos) << error;
}

}  // namespace
