// Scene files (errors name file, line and key), and a whole tiny run:
// interrupted, checkpointed and resumed, it gives the same samples bit for
// bit as a run that was never stopped; damaged checkpoints are refused.
#include <gtest/gtest.h>
#include <omp.h>

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "io/checkpoint.hpp"
#include "io/phase_costs_output.hpp"
#include "protocols/bed_reuse.hpp"
#include "protocols/penetration_run.hpp"
#include "scene/scene.hpp"
#include "tiny_scene.hpp"

namespace {
using namespace malt::sim;

using malt::sim::test::kTinyScene;

Scene tiny() {
  Scene s;
  std::string error;
  EXPECT_TRUE(parse_scene(kTinyScene, "tiny.toml", s, error)) << error;
  return s;
}

TEST(Scene, ErrorsNameTheFileLineAndKey) {
  Scene s;
  std::string error;
  EXPECT_FALSE(parse_scene("[bed]\nsize_x = -1\n", "a.toml", s, error));
  EXPECT_EQ(error.rfind("a.toml:2: bed.size_x must be in", 0), 0U) << error;
  EXPECT_FALSE(parse_scene("[bed]\nsize_z = 1\n", "b.toml", s, error));
  EXPECT_EQ(error.rfind("b.toml:2: bed.size_z is not a known key", 0), 0U) << error;
  EXPECT_FALSE(parse_scene("[intruder]\nshape = \"sphere\"\n", "c.toml", s, error));
  EXPECT_NE(error.find("c.toml:2: intruder.shape must be one of cone"), std::string::npos) << error;
  EXPECT_FALSE(parse_scene("[bed]\ndiameters = [1e-3, 2e-3]\n", "d.toml", s, error));
  EXPECT_NE(error.find("number_ratio"), std::string::npos) << error;
  EXPECT_FALSE(parse_scene("[engine]\ntimestep = 1e-4\n", "e.toml", s, error));
  EXPECT_NE(error.find("e.toml:2: timestep"), std::string::npos) << error;
  EXPECT_NE(error.find("Rayleigh"), std::string::npos) << error;
  EXPECT_FALSE(parse_scene("[bed\n", "f.toml", s, error));
  EXPECT_EQ(error.rfind("f.toml:1:", 0), 0U) << error;
  EXPECT_FALSE(parse_scene("[effects]\ncohesion = true\n[grains]\nfriction = 0\n", "g.toml", s, error));
  EXPECT_NE(error.find("grains.friction"), std::string::npos) << error;
  EXPECT_FALSE(parse_scene("[penetration]\nfreeze_beyond = 0.3\n", "h.toml", s, error));
  EXPECT_EQ(error.rfind("h.toml:2: penetration.freeze_beyond = 0.3 would freeze grains the intruder meets", 0), 0U)
      << error;
}

TEST(Scene, EffectsListedInTheFileAreTheOnesTheEngineRuns) {
  Scene s;
  std::string error;
  // (The intruder set narrower than the default 40 mm box: the default one is wider.)
  ASSERT_TRUE(parse_scene("[effects]\nrolling = false\ntwisting = false\ncohesion = true\n[grains]\ncohesion = 200\n"
                          "[intruder]\nbase_half_width = 0.01\n",
                          "x.toml", s, error))
      << error;
  EXPECT_EQ(s.world.effects, static_cast<std::uint32_t>(kDamping | kTangential | kCohesion));
}

TEST(Scene, RollingRadiusIsReducedUnlessTheSceneSaysGrain) {
  Scene s;
  std::string error;
  EXPECT_EQ(tiny().world.grains.rolling_radius, RollingRadius::reduced);
  ASSERT_TRUE(parse_scene("[grains]\nrolling_radius = \"grain\"\n[intruder]\nbase_half_width = 0.01\n", "r.toml", s,
                          error))
      << error;
  EXPECT_EQ(s.world.grains.rolling_radius, RollingRadius::grain);
  EXPECT_FALSE(parse_scene("[grains]\nfriction = 0.2\nrolling_radius = \"mean\"\n", "m.toml", s, error));
  EXPECT_EQ(error.rfind("m.toml:3: grains.rolling_radius must be one of reduced, grain (got \"mean\")", 0), 0U)
      << error;
}

TEST(Scene, ABedPreparedWithOneRollingRadiusIsNotReusedWithTheOther) {
  const Scene bed = tiny();
  Scene run = bed;
  EXPECT_EQ(bed_mismatch(bed, run), "");
  run.world.grains.rolling_radius = RollingRadius::grain;
  EXPECT_NE(bed_mismatch(bed, run).find("grains.rolling_radius"), std::string::npos) << bed_mismatch(bed, run);
}

std::vector<Sample> run_to_end(PenetrationRun& run) {
  std::atomic<bool> stop{false};
  std::string error;
  EXPECT_EQ(run.run(stop, RunHooks{}, error), RunStatus::done) << error;
  return run.state().samples;
}

/// Starts `run` and stops it (as an interruption) once it has 3 samples.
void start_and_stop_after_three_samples(PenetrationRun& run) {
  run.start();
  std::atomic<bool> stop{false};
  RunHooks hooks;
  hooks.on_sample = [&](const Sample&) {
    if (run.state().samples.size() == 3) stop = true;
  };
  std::string error;
  ASSERT_EQ(run.run(stop, hooks, error), RunStatus::interrupted) << error;
}

TEST(PenetrationRun, InterruptedAndResumedGivesTheSameSamplesBitForBit) {
  const Scene scene = tiny();
  PenetrationRun straight(scene);
  straight.start();
  const std::vector<Sample> expected = run_to_end(straight);
  ASSERT_GE(expected.size(), 4U);
  EXPECT_GT(straight.state().bed.packing_fraction, 0.4);

  // Interrupt in the middle of the penetration, checkpoint, resume in a new run.
  PenetrationRun first(scene);
  start_and_stop_after_three_samples(first);
  std::string error;
  const std::string path = ::testing::TempDir() + "tiny_checkpoint.bin";
  ASSERT_TRUE(save_checkpoint(path, kTinyScene, first, error)) << error;

  std::string scene_text;
  ASSERT_TRUE(read_checkpoint_scene(path, scene_text, error)) << error;
  EXPECT_EQ(scene_text, kTinyScene);
  PenetrationRun resumed(scene);
  ASSERT_TRUE(load_checkpoint(path, resumed, error)) << error;
  EXPECT_EQ(resumed.world().steps(), first.world().steps());
  const std::vector<Sample> got = run_to_end(resumed);
  ASSERT_EQ(got.size(), expected.size());
  for (std::size_t k = 0; k < got.size(); ++k) {
    EXPECT_EQ(got[k].time, expected[k].time) << "sample " << k;
    EXPECT_EQ(got[k].depth, expected[k].depth) << "sample " << k;
    EXPECT_EQ(got[k].force, expected[k].force) << "sample " << k;  // bit for bit
  }
  EXPECT_EQ(resumed.world().particles().x, straight.world().particles().x);
}

// What each phase cost (phase_costs.json): every step and every rebuild of
// the run is counted in exactly one phase, the rebuilds' stages add up to
// no more than their phase's wall time, and the file says so.
TEST(PenetrationRun, EveryStepAndRebuildIsCountedInOnePhase) {
  const Scene scene = tiny();
  PenetrationRun run(scene);
  run.start();
  const long builds_at_start = run.world().neighbors().builds();
  run_to_end(run);
  long steps = 0, rebuilds = 0;
  for (const PhaseCost& c : run.phase_costs()) {
    EXPECT_GT(c.steps, 0);
    EXPECT_EQ(c.grains, run.world().particles().size());
    EXPECT_GE(c.rebuild.sort, 0.0);
    EXPECT_GE(c.rebuild.search, 0.0);
    EXPECT_LE(c.rebuild.total(), c.seconds);
    steps += c.steps;
    rebuilds += c.rebuilds;
  }
  EXPECT_EQ(steps, run.world().steps());
  EXPECT_EQ(rebuilds, run.world().neighbors().builds() - builds_at_start);
  EXPECT_GT(run.phase_costs()[0].rebuilds, 0);  // the rain moves grains past the skin

  const std::string dir = ::testing::TempDir() + "phase_costs_run";
  std::filesystem::create_directories(dir);
  std::string error;
  ASSERT_TRUE(write_phase_costs_json(run, dir, 1, error)) << error;
  std::ifstream in(dir + "/phase_costs.json");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const char* key : {"\"settle\"", "\"relax\"", "\"penetrate\"", "\"rebuild_share\"", "\"search\""})
    EXPECT_NE(text.find(key), std::string::npos) << key;

  // A run that took no step in this process writes nothing.
  PenetrationRun idle(scene);
  const std::string empty_dir = ::testing::TempDir() + "phase_costs_idle";
  std::filesystem::create_directories(empty_dir);
  std::filesystem::remove(empty_dir + "/phase_costs.json");
  ASSERT_TRUE(write_phase_costs_json(idle, empty_dir, 1, error)) << error;
  EXPECT_FALSE(std::filesystem::exists(empty_dir + "/phase_costs.json"));
}

// Eq. 2's histories at the walls (δθ_r, δθ_s of each grain's contact with the
// floor and with the intruder) go into the checkpoint and come back: a run
// resumed mid-penetration ends as the one never stopped, with r* = "grain".
TEST(PenetrationRun, WallContactsRollingAndTwistingHistoriesSurviveACheckpoint) {
  std::string text = kTinyScene;
  const std::string chi = "rolling_shape = 0.3\n";
  text.replace(text.find(chi), chi.size(), chi + "rolling_radius = \"grain\"\n");
  Scene scene;
  std::string error;
  ASSERT_TRUE(parse_scene(text, "tiny_grain.toml", scene, error)) << error;
  ASSERT_EQ(scene.world.grains.rolling_radius, RollingRadius::grain);
  PenetrationRun straight(scene);
  straight.start();
  const std::vector<Sample> expected = run_to_end(straight);

  PenetrationRun first(scene);
  first.start();
  std::atomic<bool> stop{false};
  RunHooks hooks;
  hooks.on_sample = [&](const Sample&) {
    if (first.state().samples.size() == 4) stop = true;  // the cone is in the bed
  };
  ASSERT_EQ(first.run(stop, hooks, error), RunStatus::interrupted) << error;
  // Some wall contacts hold rolling and twisting history at the interruption.
  const ParticleHistories& h = first.world().histories();
  int floor_rolls = 0, floor_twists = 0, intruder_rolls = 0, intruder_twists = 0;
  for (std::size_t i = 0; i < h.floor.size(); ++i) {
    floor_rolls += vec3(h.floor[i].roll).norm() > 0;
    floor_twists += h.floor[i].twist != 0;
    intruder_rolls += vec3(h.intruder[i].roll).norm() > 0;
    intruder_twists += h.intruder[i].twist != 0;
  }
  EXPECT_GT(floor_rolls, 0);
  EXPECT_GT(floor_twists, 0);
  EXPECT_GT(intruder_rolls, 0);
  EXPECT_GT(intruder_twists, 0);
  const std::string path = ::testing::TempDir() + "tiny_grain_checkpoint.bin";
  ASSERT_TRUE(save_checkpoint(path, text, first, error)) << error;
  PenetrationRun resumed(scene);
  ASSERT_TRUE(load_checkpoint(path, resumed, error)) << error;
  const ParticleHistories& back = resumed.world().histories();
  ASSERT_EQ(back.floor.size(), h.floor.size());
  for (std::size_t i = 0; i < h.floor.size(); ++i) {
    EXPECT_EQ(back.floor[i].roll, h.floor[i].roll) << "grain " << i;
    EXPECT_EQ(back.floor[i].twist, h.floor[i].twist) << "grain " << i;
    EXPECT_EQ(back.intruder[i].roll, h.intruder[i].roll) << "grain " << i;
    EXPECT_EQ(back.intruder[i].twist, h.intruder[i].twist) << "grain " << i;
  }
  const std::vector<Sample> got = run_to_end(resumed);
  ASSERT_EQ(got.size(), expected.size());
  for (std::size_t k = 0; k < got.size(); ++k) EXPECT_EQ(got[k].force, expected[k].force) << "sample " << k;
  EXPECT_EQ(resumed.world().particles().x, straight.world().particles().x);
}

TEST(PenetrationRun, TheSameSamplesForAnyNumberOfThreads) {
  // Each grain sums its own pairs and then what its partners' lists gave it,
  // in entry order, whichever thread computed them: the thread count cannot
  // change a single bit. Three threads make a partner fed by three chunks.
  Scene scene = tiny();
  scene.world.parallel_min_grains = 0;  // a tiny bed would otherwise run on one thread
  scene.world.balance_every_steps = 1;  // the threads' shares move every step: they must not matter
  std::vector<Sample> by_threads[3];
  for (int t = 1; t <= 3; ++t) {
    omp_set_num_threads(t);
    PenetrationRun run(scene);
    run.start();
    by_threads[t - 1] = run_to_end(run);
  }
  omp_set_num_threads(omp_get_num_procs());
  for (int t = 2; t <= 3; ++t) {
    ASSERT_EQ(by_threads[0].size(), by_threads[t - 1].size());
    for (std::size_t k = 0; k < by_threads[0].size(); ++k)
      EXPECT_EQ(by_threads[0][k].force, by_threads[t - 1][k].force) << t << " threads, sample " << k;
  }
}

TEST(PenetrationRun, DamagedCheckpointsAreRefusedWithAReason) {
  const Scene scene = tiny();
  PenetrationRun run(scene);
  run.start();
  std::string error;
  const std::string path = ::testing::TempDir() + "damaged_checkpoint.bin";
  ASSERT_TRUE(save_checkpoint(path, kTinyScene, run, error)) << error;
  std::string bytes;
  {
    std::ifstream f(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(f), {});
  }
  auto attempt = [&](const std::string& content) {
    std::ofstream(path, std::ios::binary | std::ios::trunc) << content;
    PenetrationRun target(scene);
    std::string why;
    EXPECT_FALSE(load_checkpoint(path, target, why));
    return why;
  };
  std::string flipped = bytes;
  flipped[bytes.size() / 2] = static_cast<char>(flipped[bytes.size() / 2] ^ 0x10);
  EXPECT_NE(attempt(flipped).find("checksum"), std::string::npos);
  EXPECT_NE(attempt(bytes.substr(0, bytes.size() - 100)).find("truncated"), std::string::npos);
  EXPECT_NE(attempt("not a checkpoint at all, just some text").find("not a MALT-RT checkpoint"), std::string::npos);
  std::string version = bytes;
  version[8] = 9;
  EXPECT_NE(attempt(version).find("version"), std::string::npos);
}

// The last good state is rewritten into the same buffer every thousand
// steps: what the buffer held before (a larger, later state) leaves no
// trace, and the bytes are those of a fresh checkpoint.
TEST(PenetrationRun, ACheckpointBuiltIntoAReusedBufferIsTheSameFile) {
  const Scene scene = tiny();
  PenetrationRun early(scene), late(scene);
  early.start();
  start_and_stop_after_three_samples(late);
  std::string buffer;
  checkpoint_bytes_into(buffer, kTinyScene, late, "/some/where/else");
  const std::string late_bytes = buffer;
  checkpoint_bytes_into(buffer, kTinyScene, early);
  EXPECT_EQ(buffer, checkpoint_bytes(kTinyScene, early));
  EXPECT_NE(buffer, late_bytes);
  PenetrationRun loaded(scene);
  std::string error;
  ASSERT_TRUE(load_checkpoint_from_bytes(buffer, "reused.bin", loaded, error)) << error;
  EXPECT_EQ(loaded.world().steps(), early.world().steps());
}

// A checkpoint of an older format, or one whose contact histories have other
// parts (another build's effects), is refused naming the file and both sides.
TEST(PenetrationRun, CheckpointsOfAnotherVersionOrHistoryLayoutAreRefusedNamingBoth) {
  const Scene scene = tiny();
  PenetrationRun run(scene);
  run.start();
  const std::string bytes = checkpoint_bytes(kTinyScene, run);
  const std::string path = ::testing::TempDir() + "other_checkpoint.bin";
  auto attempt = [&](const std::string& content) {
    std::ofstream(path, std::ios::binary | std::ios::trunc) << content;
    PenetrationRun target(scene);
    std::string why;
    EXPECT_FALSE(load_checkpoint(path, target, why));
    return why;
  };
  std::string old = bytes;
  old[8] = 1;  // u32 version after the magic: version 1, before the layout was stored
  const std::string why_version = attempt(old);
  EXPECT_EQ(why_version.find(path), 0U) << why_version;
  EXPECT_NE(why_version.find("checkpoint version 1, this build reads version 5 and 4 only (version 1 has no history "
                             "layout"),
            std::string::npos)
      << why_version;
  old[8] = 2;  // before the output directory was recorded
  const std::string why_v2 = attempt(old);
  EXPECT_NE(why_v2.find("checkpoint version 2, this build reads version 5 and 4 only (version 2 does not record its "
                        "output directory"),
            std::string::npos)
      << why_v2;
  old[8] = 3;  // before the strain-rate windows were stored
  const std::string why_v3 = attempt(old);
  EXPECT_NE(why_v3.find("checkpoint version 3, this build reads version 5 and 4 only (version 3 has no strain-rate "
                        "windows"),
            std::string::npos)
      << why_v3;
  ASSERT_EQ(kCheckpointVersion, 5U);

  // The layout is the payload's first text (u64 length, then the text); the
  // payload starts after magic, version and size, and its FNV-1a ends the file.
  const std::size_t head = 8 + 4 + 8;
  std::string other = bytes;
  const std::size_t at = other.find("shear:3", head);
  ASSERT_NE(at, std::string::npos);
  other[at + 6] = '4';
  std::uint64_t sum = 1469598103934665603ULL;
  for (std::size_t k = head; k + 8 < other.size(); ++k) {
    sum ^= static_cast<unsigned char>(other[k]);
    sum *= 1099511628211ULL;
  }
  other.replace(other.size() - 8, 8, reinterpret_cast<const char*>(&sum), 8);
  const std::string why_layout = attempt(other);
  EXPECT_EQ(why_layout.find(path), 0U) << why_layout;
  EXPECT_NE(why_layout.find("laid out as 'shear:4,roll:3,twist:1,bonded:flag,touched:flag', this build's as "
                            "'shear:3,roll:3,twist:1,bonded:flag,touched:flag'"),
            std::string::npos)
      << why_layout;
  // The unchanged bytes load: the refusals are the edits'.
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
  PenetrationRun target(scene);
  std::string why;
  EXPECT_TRUE(load_checkpoint(path, target, why)) << why;
}

// A version-4 checkpoint (the same payload without the pinned grains'
// count at its end) still loads: runs and prepared beds made before
// version 5 resume.
TEST(PenetrationRun, AVersion4CheckpointStillLoads) {
  const Scene scene = tiny();
  PenetrationRun run(scene);
  run.start();
  std::string v4 = checkpoint_bytes(kTinyScene, run);
  const std::size_t head = 8 + 4 + 8;
  v4.erase(v4.size() - 16, 8);  // the u64 count of no pinned grains, before the checksum
  v4[8] = 4;
  const std::uint64_t size = v4.size() - head - 8;
  v4.replace(12, 8, reinterpret_cast<const char*>(&size), 8);
  const std::uint64_t sum = checkpoint_checksum(v4.substr(head, size));
  v4.replace(v4.size() - 8, 8, reinterpret_cast<const char*>(&sum), 8);
  PenetrationRun target(scene);
  std::string why;
  EXPECT_TRUE(load_checkpoint_from_bytes(v4, "v4.bin", target, why)) << why;
  EXPECT_EQ(target.world().particles().x, run.world().particles().x);
  EXPECT_TRUE(target.world().pinned().empty());
}

// penetration.freeze_beyond: the grains farther than that many intruder
// widths from its axis stay where they were when the penetration began,
// their mutual pairs leave the lists, and the frozen set survives a
// checkpoint (the resumed run ends bit for bit as the straight one).
TEST(PenetrationRun, FrozenFarGrainsStayPutAndSurviveACheckpoint) {
  std::string text = kTinyScene;
  const std::string key = "[penetration]\n";
  ASSERT_NE(text.find(key), std::string::npos);
  text.replace(text.find(key), key.size(), key + "freeze_beyond = 0.75\n");
  Scene scene;
  std::string error;
  ASSERT_TRUE(parse_scene(text, "tiny.toml", scene, error)) << error;
  PenetrationRun free_run(tiny());
  free_run.start();
  const std::vector<Sample> free_samples = run_to_end(free_run);
  PenetrationRun straight(scene);
  straight.start();
  const std::vector<Sample> expected = run_to_end(straight);
  const World& w = straight.world();
  ASSERT_FALSE(w.pinned().empty());
  EXPECT_LT(w.pinned().size(), w.particles().size());
  EXPECT_LT(w.neighbors().entry_count(), free_run.world().neighbors().entry_count());
  for (std::size_t i = 0; i < w.particles().size(); ++i)
    if (w.is_pinned(w.particles().id[i])) {
      EXPECT_EQ(w.particles().v[i], Vec3::Zero());
      for (std::uint32_t e = w.neighbors().offsets()[i]; e < w.neighbors().offsets()[i + 1]; ++e)
        EXPECT_FALSE(w.is_pinned(w.particles().id[w.neighbors().partner(e)])) << "a pair of two frozen grains";
    }
  EXPECT_EQ(expected.size(), free_samples.size());

  PenetrationRun first(scene);
  start_and_stop_after_three_samples(first);
  PenetrationRun resumed(scene);
  ASSERT_TRUE(load_checkpoint_from_bytes(checkpoint_bytes(text, first), "frozen.bin", resumed, error)) << error;
  EXPECT_EQ(resumed.world().pinned(), first.world().pinned());
  const std::vector<Sample> got = run_to_end(resumed);
  ASSERT_EQ(got.size(), expected.size());
  for (std::size_t k = 0; k < got.size(); ++k) EXPECT_EQ(got[k].force, expected[k].force) << "sample " << k;
  EXPECT_EQ(resumed.world().particles().x, straight.world().particles().x);
}

// Where the run wrote goes into its checkpoints, for --resume to write there
// again (issue 19, item 2); none recorded reads back as "".
TEST(PenetrationRun, CheckpointsRecordTheRunsOutputDirectory) {
  const Scene scene = tiny();
  PenetrationRun run(scene);
  run.start();
  const std::string path = ::testing::TempDir() + "origin_checkpoint.bin";
  std::string error;
  ASSERT_TRUE(save_checkpoint(path, kTinyScene, run, error, "/data/runs/seed-3")) << error;
  CheckpointOrigin origin;
  ASSERT_TRUE(read_checkpoint_origin(path, origin, error)) << error;
  EXPECT_EQ(origin.output_dir, "/data/runs/seed-3");
  EXPECT_EQ(origin.scene_text, kTinyScene);
  PenetrationRun resumed(scene);
  EXPECT_TRUE(load_checkpoint(path, resumed, error)) << error;
  EXPECT_EQ(resumed.world().particles().size(), run.world().particles().size());
  ASSERT_TRUE(save_checkpoint(path, kTinyScene, run, error)) << error;
  ASSERT_TRUE(read_checkpoint_origin(path, origin, error)) << error;
  EXPECT_EQ(origin.output_dir, "");
}

}  // namespace
