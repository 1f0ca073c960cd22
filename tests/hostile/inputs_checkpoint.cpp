// Hostile inputs (issue 19, item 6): a forged checkpoint or bed, with a valid
// checksum, cannot crash the loader or the run after it. Each count,
// offset, index and physical value is checked before use; the refusal names
// what is wrong, and the run it was to be loaded into is left untouched.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <string>

#include "io/checkpoint.hpp"
#include "io/prepared_bed.hpp"
#include "protocols/bed_analysis.hpp"
#include "protocols/penetration_run.hpp"
#include "scene/scene.hpp"

namespace {
using namespace malt::sim;

// 40 soft grains in a 6 mm box: a run of 1000 steps takes milliseconds.
std::string scene_text(int particles = 40) {
  return R"(
[scene]
name = "forge"
seed = 5
[material]
youngs_modulus = 1e7
[bed]
size_x = 0.006
size_y = 0.006
particles = )" + std::to_string(particles) + R"(
[engine]
timestep = 2e-5
[intruder]
base_half_width = 0.002
body_length = 0.004
[penetration]
target_depth = 0.001
)";
}

Scene scene_of(const std::string& text) {
  Scene s;
  std::string error;
  EXPECT_TRUE(parse_scene(text, "forge.toml", s, error)) << error;
  return s;
}

/// A genuine checkpoint of a run that has settled for 1000 steps (so that
/// its neighbour lists have entries).
std::string genuine_checkpoint(const std::string& text) {
  const Scene scene = scene_of(text);
  PenetrationRun run(scene);
  run.start();
  std::atomic<bool> stop{false};
  RunHooks hooks;
  hooks.on_progress = [&](const World&, const RunState&) { stop = true; };
  std::string error;
  EXPECT_EQ(run.run(stop, hooks, error), RunStatus::interrupted) << error;
  EXPECT_GT(run.world().neighbors().entry_count(), 0U);
  return checkpoint_bytes(text, run);
}

// The file format (io/checkpoint.hpp): "MALTCKPT" | u32 version | u64 size |
// payload | u64 FNV-1a of the payload. A forger recomputes the checksum.
void reseal(std::string& file) {
  const std::size_t head = 20;
  std::uint64_t h = 1469598103934665603ULL;
  for (std::size_t i = head; i < file.size() - 8; ++i) {
    h ^= static_cast<unsigned char>(file[i]);
    h *= 1099511628211ULL;
  }
  std::memcpy(&file[file.size() - 8], &h, 8);
}

template <typename T>
std::string bytes_of(const T& v) {
  return std::string(reinterpret_cast<const char*>(&v), sizeof v);
}
std::string bytes_of_vec3(const Vec3& v) { return bytes_of(v.x()) + bytes_of(v.y()) + bytes_of(v.z()); }

/// Where a grain's record starts: the first place its centre's bytes are
/// (the same bytes come again as its last-rebuild position when it has not
/// moved since).
std::size_t find_first(const std::string& file, const std::string& pattern) {
  const std::size_t at = file.find(pattern);
  EXPECT_NE(at, std::string::npos);
  return at;
}

/// Where `pattern` is in the file (it must be there, once).
std::size_t find_once(const std::string& file, const std::string& pattern) {
  const std::size_t at = file.find(pattern);
  EXPECT_NE(at, std::string::npos);
  EXPECT_EQ(file.find(pattern, at + 1), std::string::npos);
  return at;
}

template <typename T>
void overwrite(std::string& file, std::size_t at, const T& v) {
  std::memcpy(&file[at], &v, sizeof v);
  reseal(file);
}

/// Loads the bytes through the file path, as `malt-sim run --resume` does.
bool load(const std::string& file, PenetrationRun& run, std::string& error, const std::string& name) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path, std::ios::binary) << file;
  return load_checkpoint(path, run, error);
}

/// A fresh run of the forge scene, the state of a 1000-step run, and its checkpoint.
struct InputsForgedCheckpoint : ::testing::Test {
  std::string text = scene_text();
  Scene scene = scene_of(text);
  PenetrationRun original{scene};
  std::string file;
  void SetUp() override {
    original.start();
    std::atomic<bool> stop{false};
    RunHooks hooks;
    hooks.on_progress = [&](const World&, const RunState&) { stop = true; };
    std::string error;
    ASSERT_EQ(original.run(stop, hooks, error), RunStatus::interrupted) << error;
    ASSERT_GT(original.world().neighbors().entry_count(), 0U);
    file = checkpoint_bytes(text, original);
  }
  /// Where grain i's record starts (its centre).
  std::size_t grain_at(std::size_t i) const { return find_first(file, bytes_of_vec3(original.world().particles().x[i])); }
  /// Where the neighbour entries end: after them come the pinned grains
  /// (a u64 count, none in this run) and the checksum.
  std::size_t entries_end() const {
    return file.size() - 8 - 8 - 4 * original.world().pinned().size();
  }
  std::size_t offsets_at() const {
    const auto& off = original.world().neighbors().offsets();
    std::string pattern = bytes_of(static_cast<std::uint64_t>(off.size()));
    for (std::uint32_t x : off) pattern += bytes_of(x);
    return find_once(file, pattern) + 8;  // the first offset
  }
  /// Loads the forged file into a fresh run; expects a refusal naming `what`
  /// and an untouched run.
  void expect_refused(const std::string& what, const std::string& name) {
    PenetrationRun run(scene);
    std::string error;
    EXPECT_FALSE(load(file, run, error, name)) << "a forged checkpoint was accepted";
    EXPECT_NE(error.find(what), std::string::npos) << error;
    EXPECT_EQ(run.world().particles().size(), 0U) << "a refused checkpoint changed the run";
  }
};

TEST_F(InputsForgedCheckpoint, AGenuineCheckpointStillLoadsAndRuns) {
  PenetrationRun run(scene);
  std::string error;
  ASSERT_TRUE(load(file, run, error, "genuine.bin")) << error;
  EXPECT_EQ(run.world().particles().x, original.world().particles().x);
  StepError step_error;
  EXPECT_TRUE(run.world().step(step_error)) << step_error.message();
}

// The issue's reproducer: with a valid checksum, one neighbour offset set to
// 0xFFFFFF00 made the resumed run read far outside its lists (segfault).
TEST_F(InputsForgedCheckpoint, ANeighbourOffsetOutOfRangeIsRefused) {
  overwrite(file, offsets_at() + 4, std::uint32_t{0xFFFFFF00U});
  expect_refused("neighbour lists", "offset.bin");
}

TEST_F(InputsForgedCheckpoint, OffsetsThatGoBackwardsAreRefused) {
  const auto& off = original.world().neighbors().offsets();
  std::size_t k = 1;
  while (k + 1 < off.size() && off[k] == 0) ++k;  // an offset above 0
  ASSERT_GT(off[k], 0U);
  overwrite(file, offsets_at() + 4 * (k + 1), std::uint32_t{0});
  expect_refused("is below the one before it", "offset_order.bin");
}

// The issue's second reproducer: a negative radius was accepted.
TEST_F(InputsForgedCheckpoint, ANegativeRadiusIsRefused) {
  const double r = original.world().particles().r[3];
  overwrite(file, grain_at(3) + 5 * 24, -r);
  expect_refused("radius", "radius.bin");
}

TEST_F(InputsForgedCheckpoint, ARadiusTheSceneCannotDrawIsRefused) {
  overwrite(file, grain_at(4) + 5 * 24, 1.0);  // a 2 m grain in a 6 mm box
  expect_refused("outside the scene's radii", "radius_big.bin");
}

TEST_F(InputsForgedCheckpoint, ANonFinitePositionIsRefused) {
  overwrite(file, grain_at(5), std::numeric_limits<double>::quiet_NaN());
  expect_refused("centre", "nan_position.bin");
}

TEST_F(InputsForgedCheckpoint, AGrainOutsideThePeriodicBoxIsRefused) {
  overwrite(file, grain_at(6) + 8, 1e6);  // y far outside [0, 6 mm)
  expect_refused("outside the box", "outside.bin");
}

TEST_F(InputsForgedCheckpoint, AnInfiniteVelocityIsRefused) {
  overwrite(file, grain_at(7) + 24, std::numeric_limits<double>::infinity());
  expect_refused("not finite", "velocity.bin");
}

// Found by fuzz_checkpoint: a finite but absurd speed threw the grain out of
// any range in one step, before the force loop could report it.
TEST_F(InputsForgedCheckpoint, ASpeedNoRunReachesIsRefused) {
  overwrite(file, grain_at(7) + 24, 1e100);
  expect_refused("speed 1e+100 m/s is beyond", "speed.bin");
}

TEST_F(InputsForgedCheckpoint, AStableIdOutOfRangeOrUsedTwiceIsRefused) {
  const std::size_t id_at = grain_at(8) + 5 * 24 + 8;
  const std::string clean = file;
  overwrite(file, id_at, std::uint32_t{0xFFFFFFF0U});
  expect_refused("id out of range", "id_range.bin");
  file = clean;
  overwrite(file, id_at, original.world().particles().id[9]);
  expect_refused("id used twice", "id_twice.bin");
}

TEST_F(InputsForgedCheckpoint, APartnerIndexOutOfRangeIsRefused) {
  // The last entry's partner: each entry is a u32 partner and a history;
  // find it from the entries' end.
  const NeighborList& list = original.world().neighbors();
  const std::size_t entry_bytes = (entries_end() - (offsets_at() + 4 * list.offsets().size() + 8)) /
                                  list.entry_count();
  const std::size_t last_partner = entries_end() - entry_bytes;
  std::uint32_t j;
  std::memcpy(&j, &file[last_partner], 4);
  ASSERT_EQ(j, list.partner(static_cast<std::uint32_t>(list.entry_count() - 1)));
  overwrite(file, last_partner, std::uint32_t{1000000});
  expect_refused("out of range", "partner.bin");
}

// The frozen grains of a penetration (version 5): the pinned ids follow the
// entries, before the checksum; one beyond the grains, or out of order, is
// refused before World::pin could index with it.
TEST_F(InputsForgedCheckpoint, APinnedGrainThatIsNoGrainIsRefused) {
  original.world().pin({1, 3});
  file = checkpoint_bytes(text, original);
  const std::size_t last_id = file.size() - 8 - 4;
  std::uint32_t id;
  std::memcpy(&id, &file[last_id], 4);
  ASSERT_EQ(id, 3U);
  const std::string good = file;
  overwrite(file, last_id, std::uint32_t{1000000});
  expect_refused("pinned grain 1000000 is not a grain id", "pinned.bin");
  file = good;
  overwrite(file, last_id, std::uint32_t{0});  // 1 then 0: not ascending
  expect_refused("pinned grain 0 is not a grain id", "pinned_order.bin");
}

TEST_F(InputsForgedCheckpoint, AGrainPairedWithItselfIsRefused) {
  const NeighborList& list = original.world().neighbors();
  std::size_t owner = 0;
  while (list.begin(owner) == list.end(owner)) ++owner;
  const std::size_t first_entry = offsets_at() + 4 * list.offsets().size() + 8;
  const std::size_t entry_bytes = (entries_end() - first_entry) / list.entry_count();
  overwrite(file, first_entry + list.begin(owner) * entry_bytes, static_cast<std::uint32_t>(owner));
  expect_refused("is not a grain of larger id", "self.bin");
}

TEST_F(InputsForgedCheckpoint, ANonFiniteClockIsRefused) {
  const World& w = original.world();
  const std::size_t at = find_once(file, bytes_of(w.time()) + bytes_of(w.steps()));
  overwrite(file, at, std::numeric_limits<double>::infinity());
  expect_refused("clock", "clock.bin");
}

TEST(InputsForgedCheckpointCount, AGrainCountOtherThanTheScenesIsRefused) {
  // A checkpoint of 40 grains given to a run whose scene has 41.
  const std::string file = genuine_checkpoint(scene_text(40));
  PenetrationRun run(scene_of(scene_text(41)));
  std::string error;
  EXPECT_FALSE(load(file, run, error, "count.bin"));
  EXPECT_NE(error.find("40 grains, the scene's bed has 41"), std::string::npos) << error;
  EXPECT_EQ(run.world().particles().size(), 0U);
}

// A prepared bed is a checkpoint too (malt-sim run SCENE --bed bed.bin): the
// same checks, and it must be a bed (phase penetrate, no samples).
TEST(InputsForgedBed, ABedWithAForgedRadiusIsRefusedAndAGenuineOneOpens) {
  const std::string text = scene_text();
  const Scene scene = scene_of(text);
  PenetrationRun prepared(scene);
  prepared.start();
  prepared.state().phase = Phase::penetrate;  // as `malt-sim prepare` leaves it
  prepared.state().bed = measure_bed(prepared.world());
  prepared.restart_penetration();
  std::string bed = checkpoint_bytes(text, prepared);
  {
    PenetrationRun run(scene);
    std::string error;
    ASSERT_TRUE(open_prepared_bed(bed, "bed.bin", scene, run, error)) << error;
    EXPECT_EQ(run.state().phase, Phase::penetrate);
  }
  const std::size_t at = find_first(bed, bytes_of_vec3(prepared.world().particles().x[2]));
  overwrite(bed, at + 5 * 24, -1e-3);
  PenetrationRun run(scene);
  std::string error;
  EXPECT_FALSE(open_prepared_bed(bed, "bed.bin", scene, run, error));
  EXPECT_NE(error.find("radius"), std::string::npos) << error;
  EXPECT_EQ(run.world().particles().size(), 0U);
}

TEST(InputsForgedBed, ACheckpointThatIsNotABedIsRefusedWithoutTouchingTheRun) {
  const std::string text = scene_text();
  const Scene scene = scene_of(text);
  const std::string file = genuine_checkpoint(text);  // phase settle
  PenetrationRun run(scene);
  std::string error;
  EXPECT_FALSE(open_prepared_bed(file, "ckpt.bin", scene, run, error));
  EXPECT_NE(error.find("is not a prepared bed (phase settle"), std::string::npos) << error;
  EXPECT_EQ(run.world().particles().size(), 0U);
}

}  // namespace
