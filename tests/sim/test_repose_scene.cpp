// [repose] scenes: the defaults scale with the grain size, and bad sand-pile
// geometry is refused with file:line:key.
#include <gtest/gtest.h>

#include <string>

#include "scene/scene.hpp"

namespace {
using namespace malt::sim;

const std::string kBase = R"([material]
youngs_modulus = 1e7
[bed]
size_x = 0.05
size_y = 0.05
[engine]
timestep = 2e-5
)";

std::string refused(const std::string& repose_section) {
  Scene s;
  std::string error;
  EXPECT_FALSE(parse_scene(kBase + "[repose]\n" + repose_section, "pile.toml", s, error)) << repose_section;
  return error;
}

TEST(ReposeScene, DefaultsFollowTheGrainSize) {
  Scene s;
  std::string error;
  ASSERT_TRUE(parse_scene(kBase + "[repose]\n", "pile.toml", s, error)) << error;
  ASSERT_TRUE(s.repose.present);
  const double d = 2e-3;  // number-weighted mean of 1.7, 2.0, 2.3 mm in 1:2:1
  EXPECT_NEAR(s.repose.cylinder_radius, 10 * d, 1e-12);
  EXPECT_NEAR(s.repose.cylinder_height, 20 * d, 1e-12);
  EXPECT_EQ(s.repose.saucer_radius, s.repose.cylinder_radius);
  EXPECT_NEAR(s.repose.bin_width, d, 1e-12);
  EXPECT_EQ(s.bed.particles, repose_grain_count(s));
  EXPECT_GT(s.bed.particles, 5000);
  EXPECT_LT(s.bed.particles, 7000);
}

TEST(ReposeScene, BadGeometryIsRefusedWithFileLineAndKey) {
  // Cylinder wider than the box: its periodic images would touch the pile.
  std::string e = refused("cylinder_radius = 0.024\n");
  EXPECT_NE(e.find("pile.toml:"), std::string::npos) << e;
  EXPECT_NE(e.find("bed.size_x"), std::string::npos) << e;
  EXPECT_NE(e.find("periodic images"), std::string::npos) << e;
  // A saucer smaller than the cylinder lets the rain leak.
  e = refused("cylinder_radius = 0.015\nsaucer_radius = 0.01\n");
  EXPECT_NE(e.find("pile.toml:10: repose.saucer_radius"), std::string::npos) << e;
  // Negative lift speed, NaN, a fill above the top, a fit beyond the edge, too narrow.
  e = refused("lift_speed = -0.1\n");
  EXPECT_NE(e.find("pile.toml:9: repose.lift_speed"), std::string::npos) << e;
  e = refused("cylinder_height = nan\n");
  EXPECT_NE(e.find("pile.toml:9: repose.cylinder_height"), std::string::npos) << e;
  e = refused("cylinder_height = 0.02\nfill_height = 0.03\n");
  EXPECT_NE(e.find("pile.toml:10: repose.fill_height"), std::string::npos) << e;
  e = refused("fit_to = 0.05\n");
  EXPECT_NE(e.find("pile.toml:9: repose.fit_to"), std::string::npos) << e;
  e = refused("cylinder_radius = 0.003\n");
  EXPECT_NE(e.find("pile.toml:9: repose.cylinder_radius"), std::string::npos) << e;
  e = refused("saucer_height = 0.001\n");
  EXPECT_NE(e.find("pile.toml:9: repose.saucer_height"), std::string::npos) << e;
  e = refused("colour = 3\n");
  EXPECT_NE(e.find("repose.colour"), std::string::npos) << e;
}

}  // namespace

namespace {
TEST(ReposeScene, TheSaucerIsSmoothUnlessGluedAndAnUnknownSurfaceIsRefused) {
  Scene s;
  std::string error;
  ASSERT_TRUE(parse_scene(kBase + "[repose]\n", "pile.toml", s, error)) << error;
  EXPECT_EQ(s.repose.saucer_surface, SaucerSurface::smooth);
  ASSERT_TRUE(parse_scene(kBase + "[repose]\nsaucer_surface = \"glued\"\n", "pile.toml", s, error)) << error;
  EXPECT_EQ(s.repose.saucer_surface, SaucerSurface::glued);
  std::string e = refused("saucer_surface = \"rough\"\n");
  EXPECT_NE(e.find("pile.toml:9: repose.saucer_surface"), std::string::npos) << e;
  EXPECT_NE(e.find("smooth, glued"), std::string::npos) << e;
  e = refused("saucer_surface = 1\n");
  EXPECT_NE(e.find("pile.toml:9: repose.saucer_surface"), std::string::npos) << e;
}

TEST(ReposeScene, TheSaucersFrictionIsTheWallsUnlessGiven) {
  Scene s;
  std::string error;
  ASSERT_TRUE(parse_scene(kBase + "[repose]\nwall_friction = 0.4\n", "pile.toml", s, error)) << error;
  EXPECT_EQ(s.repose.saucer_friction, 0.4);
  ASSERT_TRUE(parse_scene(kBase + "[repose]\nwall_friction = 0.4\nsaucer_friction = 1.0\n", "pile.toml", s, error))
      << error;
  EXPECT_EQ(s.repose.wall_friction, 0.4);
  EXPECT_EQ(s.repose.saucer_friction, 1.0);
  const std::string e = refused("saucer_friction = -0.1\n");
  EXPECT_NE(e.find("pile.toml:9: repose.saucer_friction"), std::string::npos) << e;
}
}  // namespace
