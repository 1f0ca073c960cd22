// What `malt-sim run --engine liggghts` reads and decides without running
// LIGGGHTS: the substitutes a scene's deck makes (and the keys that ask for
// them), LIGGGHTS's log as it grows, a file read while it is written.
#include <gtest/gtest.h>

#include <array>
#include <cstdlib>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "liggghts/deck_writer.hpp"
#include "liggghts/liggghts_log.hpp"
#include "liggghts/liggghts_resume.hpp"

namespace {
using namespace malt::sim;

Scene dry_scene() {
  Scene s;
  s.name = "engine-test";
  s.world.effects = kDamping | kTangential;
  s.world.grains.friction = 0.5;
  s.bed.size_x = s.bed.size_y = 0.024;
  s.bed.particles = 300;
  s.penetration.intruder.base_half_width = 0.005;
  return s;
}

TEST(LiggghtsSubstitutes, DryHertzAndHistoryNeedNone) { EXPECT_TRUE(liggghts_substitutes(dry_scene()).empty()); }

TEST(LiggghtsSubstitutes, EachEq2And3EffectIsNamedByItsKey) {
  Scene s = dry_scene();
  s.world.effects |= kRolling | kTwisting | kCohesion;
  s.world.grains.cohesion = 100;
  s.world.grains.rolling_shape = 0.2;
  s.effect_lines = {"scene.toml:14: ", "scene.toml:15: ", "scene.toml:16: "};
  const std::vector<LiggghtsSubstitute> subs = liggghts_substitutes(s);
  ASSERT_EQ(subs.size(), 3U);
  EXPECT_EQ(subs[0].key, "effects.rolling");
  EXPECT_EQ(subs[0].model, "epsd2");
  EXPECT_EQ(subs[0].where, "scene.toml:14: ");
  EXPECT_NE(subs[0].substitute.find("mu_r = 0.105"), std::string::npos) << subs[0].substitute;  // 0.525 chi
  EXPECT_EQ(subs[1].key, "effects.twisting");
  EXPECT_EQ(subs[1].model, "none");
  EXPECT_EQ(subs[2].key, "effects.cohesion");
  EXPECT_EQ(subs[2].model, "sjkr");
}

TEST(LiggghtsSubstitutes, CohesionOnWithoutAForceNeedsNoSubstitute) {
  Scene s = dry_scene();
  s.world.effects |= kCohesion;  // grains.cohesion = 0: Eq. 3 gives nothing, the deck has no sjkr
  EXPECT_TRUE(liggghts_substitutes(s).empty());
}

TEST(LiggghtsLogReader, ReadsVersionPhasesBedStepsAndErrors) {
  LiggghtsLog log;
  for (const char* line : {"LIGGGHTS (Version LIGGGHTS-PUBLIC 3.8.0, compiled 2022-01-26-19:42:32 by buildd, git)",
                           "MALT phase settle", "Step Atoms KinEng c_vmax c_vtot c_vslab", "    1000      300   1e-05 0.1 2 3",
                           "MALT phase penetrate", "MALT bed: psi = 0.5731, surface = 0.00412 m, tip starts at 0.005 m",
                           "      200      298   1e-06 0.01 -0.1", "Loop time of 0.1 on 1 procs for 200 steps",
                           "ERROR: Lost atoms: original 300 current 298 (./src/thermo.cpp:123)"})
    log.feed(line);
  EXPECT_EQ(log.version, "LIGGGHTS-PUBLIC 3.8.0");
  EXPECT_EQ(log.phase, "penetrate");
  EXPECT_EQ(log.step, 200);
  EXPECT_EQ(log.atoms, 298);
  ASSERT_TRUE(log.bed_measured);
  EXPECT_DOUBLE_EQ(log.packing, 0.5731);
  EXPECT_DOUBLE_EQ(log.surface, 0.00412);
  EXPECT_FALSE(log.done);
  ASSERT_EQ(log.errors.size(), 1U);
  EXPECT_NE(log.errors[0].find("Lost atoms"), std::string::npos);
  log.feed("MALT done");
  EXPECT_TRUE(log.done);
}

TEST(GrowingFileReader, GivesCompleteLinesOnceAndHoldsBackAPartialOne) {
  const std::string path = ::testing::TempDir() + "growing.txt";
  std::remove(path.c_str());
  GrowingFile f(path);
  std::vector<std::string> lines;
  std::string error;
  ASSERT_TRUE(f.new_lines(lines, error)) << error;  // not there yet: nothing
  EXPECT_TRUE(lines.empty());
  { std::ofstream(path) << "one\ntw"; }
  ASSERT_TRUE(f.new_lines(lines, error)) << error;
  EXPECT_EQ(lines, std::vector<std::string>{"one"});
  { std::ofstream(path, std::ios::app) << "o\nthree\n"; }
  ASSERT_TRUE(f.new_lines(lines, error)) << error;
  EXPECT_EQ(lines, (std::vector<std::string>{"two", "three"}));
  ASSERT_TRUE(f.new_lines(lines, error)) << error;
  EXPECT_TRUE(lines.empty());
}

TEST(LiggghtsForces, OneLineParsesAsTheFileReaderDoes) {
  bool is_sample = false;
  LiggghtsForce df;
  std::string error;
  ASSERT_TRUE(parse_liggghts_force_line("# step depth", "f.dat", 1, is_sample, df, error));
  EXPECT_FALSE(is_sample);
  ASSERT_TRUE(parse_liggghts_force_line("100 0.0005 0.25 -0.5 1.25 0.004", "f.dat", 2, is_sample, df, error));
  EXPECT_TRUE(is_sample);
  EXPECT_DOUBLE_EQ(df.depth, 0.0005);
  EXPECT_DOUBLE_EQ(df.fx, 0.25);  // the sideways force is ours too (samples.csv, run.lcm)
  EXPECT_DOUBLE_EQ(df.fy, -0.5);
  EXPECT_DOUBLE_EQ(df.fz, 1.25);
  EXPECT_EQ(df.step, 100);
  EXPECT_FALSE(parse_liggghts_force_line("100 0.0005 0 0", "f.dat", 3, is_sample, df, error));
  EXPECT_NE(error.find("f.dat:3:"), std::string::npos) << error;
}

}  // namespace

namespace {
using namespace malt::sim;

std::string read_all(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(LiggghtsBedExport, TheDeckReadsOurBedInsteadOfRainingItsOwn) {
  Scene s = dry_scene();
  Particles p;
  p.add(Vec3(0.001, 0.002, 0.0011), 0.001, 2500);
  p.add(Vec3(-0.001, 0.025, 0.0031), 0.0008, 2500);  // outside the periodic box: wrapped
  p.v[0] = Vec3(0.1, 0.2, -0.3);
  p.w[1] = Vec3(4, 5, 6);
  const LiggghtsBed bed{&p, 0.59, 0.0042};
  const std::string dir = ::testing::TempDir() + "malt_deck_bed";
  LiggghtsDeckPlan plan;
  std::string error;
  ASSERT_TRUE(write_liggghts_deck(s, dir, plan, error, &bed)) << error;
  const std::string deck = read_all(dir + "/in.penetration");
  EXPECT_NE(deck.find("read_data bed.data\n"), std::string::npos);
  EXPECT_EQ(deck.find("create_box"), std::string::npos);
  EXPECT_EQ(deck.find("fix ins all insert/pack"), std::string::npos);  // no rain
  EXPECT_EQ(deck.find("MALT phase settle"), std::string::npos);
  EXPECT_NE(deck.find("variable psi equal 0.59\n"), std::string::npos);
  EXPECT_NE(deck.find("variable zsurf equal 0.0042\n"), std::string::npos);
  EXPECT_NE(deck.find("fix integr all nve/sphere"), std::string::npos);
  EXPECT_EQ(plan.relax_steps, 0);
  const std::string data = read_all(dir + "/bed.data");
  EXPECT_NE(data.find("\n2 atoms\n"), std::string::npos) << data;
  EXPECT_NE(data.find("\n1 1 0.002 2500 0.001 0.002 0.0011\n"), std::string::npos) << data;
  EXPECT_NE(data.find("\n2 1 0.0016 2500 0.023 0.001 0.0031\n"), std::string::npos) << data;  // wrapped into 0.024
  EXPECT_NE(data.find("\n1 0.1 0.2 -0.3 0 0 0\n"), std::string::npos) << data;
  EXPECT_NE(data.find("\n2 0 0 0 4 5 6\n"), std::string::npos) << data;
}

TEST(LiggghtsBedExport, WithoutABedTheDeckRainsAsBefore) {
  const std::string dir = ::testing::TempDir() + "malt_deck_nobed";
  std::string error;
  ASSERT_TRUE(write_liggghts_deck(dry_scene(), dir, error)) << error;
  const std::string deck = read_all(dir + "/in.penetration");
  EXPECT_EQ(deck.find("read_data"), std::string::npos);
  EXPECT_NE(deck.find("fix ins all insert/pack"), std::string::npos);
}

// --resume for this engine (liggghts/liggghts_resume.*): which restart file
// is complete, and force.dat cut back to it.
class LiggghtsResume : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/malt-liggghts-resume.XXXXXX";
    ASSERT_NE(mkdtemp(tmpl), nullptr);
    dir_ = tmpl;
  }
  void TearDown() override { std::system(("rm -rf '" + dir_ + "'").c_str()); }
  void write(const std::string& name, const std::string& text) { std::ofstream(dir_ + "/" + name) << text; }
  bool exists(const std::string& name) { return std::ifstream(dir_ + "/" + name).good(); }
  std::string read(const std::string& name) {
    std::ifstream in(dir_ + "/" + name);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }
  std::string forces() { return dir_ + "/force.dat"; }
  std::string dir_;
};

constexpr const char* kForceHeader = "# step depth_m fx_N fy_N fz_N ztip_reported_m\n";

TEST_F(LiggghtsResume, TheNewestRestartBeforeTheLastSampleIsTheOneToResumeFrom) {
  for (const char* f : {"restart.500", "restart.1000", "restart.1500", "restart.x", "restart."}) write(f, "r");
  // The sample of step 1500 is written: restart.1500 may still be partial, 1000 is complete.
  write("force.dat", std::string(kForceHeader) + "500 -0.0005 0 0 0 0.01\n1000 0 0 0 0.1 0.0095\n"
                                                 "1500 0.0005 0 0 0.2 0.009\n");
  EXPECT_EQ(liggghts_restart_steps(dir_), (std::vector<long>{500, 1000, 1500}));
  EXPECT_EQ(last_force_step(forces()), 1500);
  std::string error;
  EXPECT_EQ(resumable_restart_step(dir_, forces(), error), 1000) << error;
  remove_stale_restarts(dir_, 1500);
  EXPECT_FALSE(exists("restart.500"));
  EXPECT_TRUE(exists("restart.1000"));
  EXPECT_TRUE(exists("restart.1500"));
  EXPECT_TRUE(exists("restart.x"));  // not a restart file of the deck's: left alone
}

TEST_F(LiggghtsResume, ACutShortLastSampleDoesNotCount) {
  write("restart.500", "r");
  write("restart.1000", "r");
  write("force.dat", std::string(kForceHeader) + "500 -0.0005 0 0 0 0.01\n1000 0 0 0 0.1 0.0095\n1500 0.00");
  EXPECT_EQ(last_force_step(forces()), 1000);
  std::string error;
  EXPECT_EQ(resumable_restart_step(dir_, forces(), error), 500);
  ASSERT_TRUE(keep_forces_up_to(forces(), 500, error)) << error;
  EXPECT_EQ(read("force.dat"), std::string(kForceHeader) + "500 -0.0005 0 0 0 0.01\n");
}

TEST_F(LiggghtsResume, NoCompleteRestartSaysToStartAgain) {
  std::string error;
  EXPECT_EQ(resumable_restart_step(dir_, forces(), error), -1);  // nothing at all
  EXPECT_NE(error.find("run the scene again from its start"), std::string::npos) << error;
  write("restart.500", "r");
  write("force.dat", std::string(kForceHeader) + "500 -0.0005 0 0 0 0.01\n");  // its own step only
  error.clear();
  EXPECT_EQ(resumable_restart_step(dir_, forces(), error), -1);
  EXPECT_NE(error.find(dir_), std::string::npos) << error;
}

TEST_F(LiggghtsResume, ForcesAreKeptUpToTheRestartStepWithTheirComments) {
  write("force.dat", std::string(kForceHeader) + "500 -0.0005 0 0 0 0.01\n1000 0 0 0 0.1 0.0095\n"
                                                 "# Fix print output for fix out\n1500 0.0005 0 0 0.2 0.009\n");
  std::string error;
  ASSERT_TRUE(keep_forces_up_to(forces(), 1000, error)) << error;
  EXPECT_EQ(read("force.dat"), std::string(kForceHeader) + "500 -0.0005 0 0 0 0.01\n1000 0 0 0 0.1 0.0095\n"
                                                             "# Fix print output for fix out\n");
}

}  // namespace
