// The LIGGGHTS deck carries the scene's numbers, says where it differs, and
// its force file reader points at the bad line.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/stat.h>

#include "liggghts/deck_writer.hpp"

namespace {
using namespace malt::sim;

// Distinctive values, so that a substring can only come from the scene.
Scene scene() {
  Scene s;
  s.name = "deck-test";
  s.world.material.youngs_modulus = 2.5e8;
  s.world.material.poisson_ratio = 0.3;
  s.world.material.restitution = 0.85;
  s.world.material.density = 2600;
  s.world.timestep = 3e-6;
  s.world.effects = kDamping | kTangential;
  s.world.grains.friction = 0.8;
  s.world.grains.intruder_friction = 0.35;
  s.bed.size_x = s.bed.size_y = 0.024;
  s.bed.particles = 321;
  s.penetration.velocity = 0.04;
  s.penetration.intruder.base_half_width = 0.005;
  s.penetration.intruder.body_length = 0.02;
  return s;
}

std::string dir_for(const std::string& name) {
  const std::string d = ::testing::TempDir() + name;
  ::mkdir(d.c_str(), 0777);
  return d;
}

std::string deck_text(const Scene& s, const std::string& dir) {
  std::string error;
  EXPECT_TRUE(write_liggghts_deck(s, dir, error)) << error;
  std::ifstream in(dir + "/in.penetration");
  std::ostringstream t;
  t << in.rdbuf();
  return t.str();
}

bool contains(const std::string& text, const std::string& what) { return text.find(what) != std::string::npos; }

TEST(LiggghtsDeck, CarriesTheScenesNumbers) {
  const std::string dir = dir_for("malt_deck_numbers");
  const std::string d = deck_text(scene(), dir);
  EXPECT_TRUE(contains(d, "\ntimestep 3e-06\n")) << d;
  EXPECT_TRUE(contains(d, "youngsModulus peratomtype 250000000 250000000\n"));
  EXPECT_TRUE(contains(d, "poissonsRatio peratomtype 0.3 0.3\n"));
  EXPECT_TRUE(contains(d, "coefficientRestitution peratomtypepair 2 0.85 0.85 0.85 0.85\n"));
  EXPECT_TRUE(contains(d, "particles_in_region 321\n"));
  EXPECT_TRUE(contains(d, "move/mesh mesh cad linear 0.0 0.0 -0.04\n"));
  EXPECT_TRUE(contains(d, "density constant 2600 radius constant 0.00085"));
  // Rain friction first, the bed type's after settling; μ_og on the 1-2 pair.
  EXPECT_TRUE(contains(d, "coefficientFriction peratomtypepair 2 0.3 0.35 0.35 0.35"));
  EXPECT_TRUE(contains(d, "coefficientFriction peratomtypepair 2 0.8 0.35 0.35 0.35"));
  EXPECT_TRUE(contains(d, "particledistribution/discrete/numberbased"));
  EXPECT_TRUE(contains(d, "pts1 0.25 pts2 0.5 pts3 0.25"));
  EXPECT_TRUE(contains(d, "pair_style gran model hertz tangential history\n"));
  EXPECT_TRUE(contains(d, "boundary p p f"));
  EXPECT_TRUE(contains(d, "primitive type 1 zplane 0.0"));
  EXPECT_TRUE(contains(d, "mesh/surface/stress file intruder.stl type 2"));
  // Nothing asked for, nothing written: no rolling, no cohesion.
  EXPECT_FALSE(contains(d, "rolling_friction"));
  EXPECT_FALSE(contains(d, "sjkr"));
  EXPECT_TRUE(std::ifstream(dir + "/intruder.stl").good());
}

TEST(LiggghtsDeck, RollingAndCohesionAreWrittenAndCalledApproximations) {
  Scene s = scene();
  s.world.effects = kAllEffects;
  s.world.grains.rolling_shape = 0.6;
  s.world.grains.cohesion = 800;
  const std::string d = deck_text(s, dir_for("malt_deck_effects"));
  EXPECT_TRUE(contains(d, "pair_style gran model hertz tangential history cohesion sjkr rolling_friction epsd2\n"));
  EXPECT_TRUE(contains(d, "coefficientRollingFriction peratomtypepair 2 0.315 0 0 0"));  // 0.525 χ
  EXPECT_TRUE(contains(d, "NOT Eq. 2"));
  EXPECT_TRUE(contains(d, "NOT Eq. 3"));
  EXPECT_TRUE(contains(d, "twisting (M_s of Eq. 2): no LIGGGHTS"));
  // The walls stay Hertz-Mindlin only here; the header says that ours has Eq. 2's moments there.
  EXPECT_TRUE(contains(d, "fix floor all wall/gran model hertz tangential history primitive"));
  EXPECT_TRUE(contains(d, "ours adds Eq. 2's rolling and twisting"));
  EXPECT_FALSE(contains(d, "rolling_radius = \"grain\""));
}

TEST(LiggghtsDeck, TheGrainRollingRadiusDoublesEpsd2sCoefficient) {
  // epsd2 caps M_r at mu_r |F_n| R* (reduced radius); r* = 2 R* needs mu_r = 2 x 0.525 χ.
  Scene s = scene();
  s.world.effects = kAllEffects & ~kCohesion;
  s.world.grains.rolling_shape = 0.6;
  s.world.grains.rolling_radius = RollingRadius::grain;
  const std::string d = deck_text(s, dir_for("malt_deck_grain_radius"));
  EXPECT_TRUE(contains(d, "coefficientRollingFriction peratomtypepair 2 0.63 0 0 0"));  // 1.05 χ
  EXPECT_TRUE(contains(d, "rolling_radius = \"grain\""));
}

TEST(LiggghtsDeck, RefusesAnIntruderWiderThanTheBox) {
  Scene s = scene();
  s.penetration.intruder.base_half_width = 0.013;
  std::string error;
  EXPECT_FALSE(write_liggghts_deck(s, dir_for("malt_deck_wide"), error));
  EXPECT_NE(error.find("wider"), std::string::npos) << error;
}

TEST(LiggghtsDeck, PlanCountsStepsFromTheScene) {
  Scene s = scene();
  LiggghtsDeckPlan plan;
  std::string error;
  ASSERT_TRUE(write_liggghts_deck(s, dir_for("malt_deck_plan"), plan, error)) << error;
  // (start_gap + target_depth) / (v dt) = 0.022 / 1.2e-7; sample_dz / (v dt).
  EXPECT_EQ(plan.penetration_steps, 183334);
  EXPECT_EQ(plan.sample_every, 4167);
  EXPECT_GE(plan.settle_max_chunks, plan.settle_min_chunks);
}

std::string write_file(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

TEST(LiggghtsForces, ReadsDepthAndVerticalForce) {
  const std::string path = write_file("malt_force_ok.dat",
                                      "# step depth_m fx_N fy_N fz_N ztip_reported_m\n"
                                      "100 -0.0015 0.01 -0.02 0 0.05\n"
                                      "\n"
                                      "200 -0.001 0.0 0.0 1.5e-3 0.0495\n");
  std::vector<LiggghtsForce> df;
  std::string error;
  ASSERT_TRUE(read_liggghts_forces(path, df, error)) << error;
  ASSERT_EQ(df.size(), 2U);
  EXPECT_DOUBLE_EQ(df[1].depth, -0.001);
  EXPECT_DOUBLE_EQ(df[1].fz, 1.5e-3);
  EXPECT_DOUBLE_EQ(df[0].fx, 0.01);
  EXPECT_DOUBLE_EQ(df[0].fy, -0.02);
}

TEST(LiggghtsForces, MalformedLineIsReportedWithFileAndLine) {
  const std::string path = write_file("malt_force_bad.dat",
                                      "# step depth_m fx_N fy_N fz_N ztip_reported_m\n"
                                      "100 -0.0015 0.01 -0.02 0 0.05\n"
                                      "200 -0.001 0.0 oops 1.5e-3 0.0495\n");
  std::vector<LiggghtsForce> df;
  std::string error;
  EXPECT_FALSE(read_liggghts_forces(path, df, error));
  EXPECT_NE(error.find(path + ":3:"), std::string::npos) << error;
  const std::string short_line = write_file("malt_force_short.dat", "100 -0.0015 0.01\n");
  EXPECT_FALSE(read_liggghts_forces(short_line, df, error));
  EXPECT_NE(error.find(short_line + ":1:"), std::string::npos) << error;
  const std::string long_line = write_file("malt_force_long.dat", "1 2 3 4 5 6 7\n");
  EXPECT_FALSE(read_liggghts_forces(long_line, df, error));
  EXPECT_NE(error.find(":1:"), std::string::npos) << error;
  EXPECT_FALSE(read_liggghts_forces("/nonexistent/force.dat", df, error));
  EXPECT_NE(error.find("/nonexistent/force.dat"), std::string::npos) << error;
}

}  // namespace
