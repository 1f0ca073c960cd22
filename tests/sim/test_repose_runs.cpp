// Whole sand piles (protocols/repose_run.hpp) on tiny soft beds: φ moves the
// right way with μ_gg, and a run interrupted, checkpointed and resumed ends
// bit for bit where an uninterrupted one does.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "io/repose_checkpoint.hpp"
#include "protocols/repose_run.hpp"
#include "scene/scene.hpp"

namespace {
using namespace malt::sim;

const std::string kTiny = std::string(MALT_TEST_DATA) + "/tiny_pile.toml";
// The smooth tiny pile's end (tiny(0.3, 0.3, 0.0069)) before glued bases.
constexpr long kSmoothSteps = 6800;
constexpr std::uint64_t kSmoothHash = 1718220318015074945ULL;

Scene tiny(double friction, double chi, double radius) {
  Scene s;
  std::string text, error;
  EXPECT_TRUE(read_scene_text(kTiny, text, error)) << error;
  // A wider saucer and box than the file's, same grains and protocol.
  auto set = [&](const std::string& key, const std::string& value) {
    const std::size_t at = text.find("\n" + key + " = ");
    ASSERT_NE(at, std::string::npos) << key;
    const std::size_t end = text.find('\n', at + 1);
    text.replace(at + 1, end - at - 1, key + " = " + value);
  };
  set("friction", std::to_string(friction));
  set("rolling_shape", std::to_string(chi));
  set("cylinder_radius", std::to_string(radius));
  set("fit_to", std::to_string(0.9 * radius));
  set("size_x", std::to_string(4 * radius));
  set("size_y", std::to_string(4 * radius));
  EXPECT_TRUE(parse_scene(text, kTiny, s, error)) << error;
  return s;
}

struct Pile {
  PileSlope fit;
  long on_saucer;
};

Pile run_pile(const Scene& s) {
  ReposeRun run(s);
  run.start();
  std::atomic<bool> stop{false};
  std::string error;
  EXPECT_EQ(run.run(stop, {}, error), RunStatus::done) << error;
  return {run.fit(), run.grains_on_saucer()};
}

TEST(ReposeRun, MoreFrictionHoldsASteeperPile) {
  // Two clearly different settings: μ_gg 0.1, χ 0.05 (type A) against 0.8, 0.6 (type C).
  const Pile slippery = run_pile(tiny(0.1, 0.05, 0.01));
  const Pile rough = run_pile(tiny(0.8, 0.6, 0.01));
  EXPECT_GT(rough.on_saucer, 3 * slippery.on_saucer + 10);
  ASSERT_TRUE(rough.fit.ok);
  EXPECT_GT(rough.fit.phi_deg, 5.0);
  if (slippery.fit.ok) {
    EXPECT_GT(rough.fit.phi_deg, slippery.fit.phi_deg + 3.0);
  }
}

TEST(ReposeRun, InterruptedAndResumedEndsBitForBitWhereAWholeRunDoes) {
  const Scene s = tiny(0.3, 0.3, 0.0069);
  ReposeRun whole(s);
  whole.start();
  std::atomic<bool> stop{false};
  std::string error;
  ASSERT_EQ(whole.run(stop, {}, error), RunStatus::done) << error;

  const std::string dir = testing::TempDir() + "/repose_resume";
  std::filesystem::create_directories(dir);
  std::string text;
  ASSERT_TRUE(read_scene_text(kTiny, text, error));
  // During the settle (step 3000), and once the lift has begun (the first
  // progress call in the lift or discharge): by phase, not by a step count,
  // since how long the pile takes depends on the contact law.
  for (long stop_at : {3000L, -1L}) {
    ReposeRun first(s);
    first.start();
    std::atomic<bool> halt{false};
    ReposeHooks hooks;
    hooks.on_progress = [&](const World& w, const ReposeState& st) {
      const bool lifting = st.phase == ReposePhase::lift || st.phase == ReposePhase::discharge;
      if (stop_at > 0 ? w.steps() >= stop_at : lifting) halt.store(true);
    };
    ASSERT_EQ(first.run(halt, hooks, error), RunStatus::interrupted);
    const std::string path = dir + "/checkpoint.bin";
    ASSERT_TRUE(save_repose_checkpoint(path, text, first, error, dir)) << error;
    ReposeRun resumed(s);
    ASSERT_TRUE(load_repose_checkpoint(path, resumed, error)) << error;
    EXPECT_EQ(resumed.world().steps(), first.world().steps());
    ASSERT_EQ(resumed.run(stop, {}, error), RunStatus::done) << error;
    ASSERT_EQ(resumed.world().steps(), whole.world().steps());
    const Particles& a = whole.world().particles();
    const Particles& b = resumed.world().particles();
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
      ASSERT_EQ(a.id[i], b.id[i]);
      ASSERT_EQ(a.x[i], b.x[i]) << "grain " << i << " after resuming at step " << stop_at;
    }
    EXPECT_EQ(whole.fit().phi_deg, resumed.fit().phi_deg);
  }
}

/// FNV-1a 64 of every grain's id and position bits, in the grains' order.
std::uint64_t positions_hash(const Particles& p) {
  std::uint64_t h = 1469598103934665603ULL;
  auto mix = [&](const void* data, std::size_t n) {
    const auto* c = static_cast<const unsigned char*>(data);
    for (std::size_t k = 0; k < n; ++k) h = (h ^ c[k]) * 1099511628211ULL;
  };
  for (std::size_t i = 0; i < p.size(); ++i) {
    mix(&p.id[i], sizeof p.id[i]);
    mix(p.x[i].data(), 3 * sizeof(double));
  }
  return h;
}

TEST(ReposeRun, ASmoothSaucerEndsBitForBitWhereItDidBeforeGluedBasesExisted) {
  // Pinned from the build before `repose.saucer_surface` (commit e23d439):
  // with no grain pinned, the engine's extra pass never runs.
  ReposeRun run(tiny(0.3, 0.3, 0.0069));
  run.start();
  std::atomic<bool> stop{false};
  std::string error;
  ASSERT_EQ(run.run(stop, {}, error), RunStatus::done) << error;
  EXPECT_EQ(run.world().steps(), kSmoothSteps);
  EXPECT_EQ(positions_hash(run.world().particles()), kSmoothHash);
}

Scene glued(const Scene& smooth) {
  Scene s = smooth;
  s.repose.saucer_surface = SaucerSurface::glued;
  return s;
}

/// Stable ids of the grains whose centre is less than a radius above the
/// saucer's plane and within its radius, worked out here from the scene.
std::vector<std::uint32_t> touching_saucer(const World& w, const Scene& s) {
  const Particles& p = w.particles();
  const double cx = 0.5 * s.world.domain.lx, cy = 0.5 * s.world.domain.ly;
  std::vector<std::uint32_t> ids;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double h = p.x[i].z() - s.repose.saucer_height;
    if (h > 0 && h < p.r[i] && std::hypot(p.x[i].x() - cx, p.x[i].y() - cy) <= s.repose.saucer_radius)
      ids.push_back(p.id[i]);
  }
  std::sort(ids.begin(), ids.end());
  return ids;
}

TEST(ReposeRun, AGluedSaucerPinsExactlyTheGrainsTouchingItAtTheEndOfTheRelaxation) {
  const Scene s = glued(tiny(0.3, 0.3, 0.0069));
  ReposeRun run(s);
  run.start();
  std::vector<std::uint32_t> expected;
  std::vector<Vec3> where;  // the pinned grains' centres at the pinning, by id order
  bool none_before = true;
  ReposeHooks hooks;
  hooks.on_progress = [&](const World& w, const ReposeState& st) {
    if (st.phase == ReposePhase::prepare || st.phase == ReposePhase::relax) none_before &= w.pinned().empty();
  };
  hooks.on_frame = [&](const World& w, const ReposeState&, const char* label) {
    if (std::string(label) != "relaxed") return;  // pinned as the relaxation ends, before this frame
    expected = touching_saucer(w, s);
    EXPECT_EQ(w.pinned(), expected);
    for (std::uint32_t id : expected)
      for (std::size_t i = 0; i < w.particles().size(); ++i)
        if (w.particles().id[i] == id) where.push_back(w.particles().x[i]);
  };
  std::atomic<bool> stop{false};
  std::string error;
  ASSERT_EQ(run.run(stop, hooks, error), RunStatus::done) << error;
  EXPECT_TRUE(none_before);
  ASSERT_GT(expected.size(), 10U);  // a base, not a grain or two
  EXPECT_EQ(run.pinned(), static_cast<long>(expected.size()));
  // They are where they were pinned, at rest, and counted on the saucer.
  const Particles& p = run.world().particles();
  std::size_t k = 0;
  for (std::uint32_t id : expected) {
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.id[i] == id) {
        EXPECT_EQ(p.x[i], where[k]) << "grain " << id;
        EXPECT_EQ(p.v[i], Vec3::Zero()) << "grain " << id;
      }
    ++k;
  }
  EXPECT_GE(run.grains_on_saucer(), run.pinned());
  // A smooth saucer pins nothing.
  ReposeRun smooth(tiny(0.3, 0.3, 0.0069));
  smooth.start();
  ASSERT_EQ(smooth.run(stop, {}, error), RunStatus::done) << error;
  EXPECT_EQ(smooth.pinned(), 0);
}

TEST(ReposeRun, AGluedPileInterruptedInTheDischargeAndResumedEndsBitForBitWhereAWholeRunDoes) {
  const Scene s = glued(tiny(0.3, 0.3, 0.0069));
  ReposeRun whole(s);
  whole.start();
  std::atomic<bool> stop{false};
  std::string error;
  ASSERT_EQ(whole.run(stop, {}, error), RunStatus::done) << error;
  ASSERT_GT(whole.pinned(), 0);

  const std::string dir = testing::TempDir() + "/repose_glued_resume";
  std::filesystem::create_directories(dir);
  std::string text;
  ASSERT_TRUE(read_scene_text(kTiny, text, error));
  ReposeRun first(s);
  first.start();
  std::atomic<bool> halt{false};
  ReposeHooks hooks;
  hooks.on_progress = [&](const World&, const ReposeState& st) {
    if (st.phase == ReposePhase::discharge) halt.store(true);
  };
  ASSERT_EQ(first.run(halt, hooks, error), RunStatus::interrupted);
  ASSERT_EQ(first.state().phase, ReposePhase::discharge);
  const std::string path = dir + "/checkpoint.bin";
  ASSERT_TRUE(save_repose_checkpoint(path, text, first, error, dir)) << error;
  ReposeRun resumed(s);
  ASSERT_TRUE(load_repose_checkpoint(path, resumed, error)) << error;
  EXPECT_EQ(resumed.world().pinned(), first.world().pinned());
  ASSERT_EQ(resumed.run(stop, {}, error), RunStatus::done) << error;
  ASSERT_EQ(resumed.world().steps(), whole.world().steps());
  EXPECT_EQ(resumed.world().pinned(), whole.world().pinned());
  EXPECT_EQ(positions_hash(resumed.world().particles()), positions_hash(whole.world().particles()));
  EXPECT_EQ(whole.fit().phi_deg, resumed.fit().phi_deg);
}

TEST(ReposeRun, AVersion1CheckpointLoadsAsASmoothSaucer) {
  // Version 1 had no pinned ids: the same bytes less the (empty) list.
  const Scene s = tiny(0.3, 0.3, 0.0069);
  ReposeRun run(s);
  run.start();
  std::string text, error;
  ASSERT_TRUE(read_scene_text(kTiny, text, error));
  const std::string v2 = repose_checkpoint_bytes(text, run, "/tmp");
  std::string payload = v2.substr(20, v2.size() - 28);
  payload.resize(payload.size() - 8);  // the pinned count, 0
  std::string v1 = v2.substr(0, 8);
  const std::uint32_t version = 1;
  const std::uint64_t size = payload.size(), sum = checkpoint_checksum(payload);
  v1.append(reinterpret_cast<const char*>(&version), 4);
  v1.append(reinterpret_cast<const char*>(&size), 8);
  v1 += payload;
  v1.append(reinterpret_cast<const char*>(&sum), 8);
  const std::string path = testing::TempDir() + "/pile_v1.bin";
  std::FILE* f = std::fopen(path.c_str(), "wb");
  ASSERT_NE(f, nullptr);
  std::fwrite(v1.data(), 1, v1.size(), f);
  std::fclose(f);
  ReposeRun loaded(s);
  ASSERT_TRUE(load_repose_checkpoint(path, loaded, error)) << error;
  EXPECT_TRUE(loaded.world().pinned().empty());
  EXPECT_EQ(loaded.world().particles().size(), run.world().particles().size());
}

TEST(ReposeRun, ADamagedCheckpointIsRefused) {
  const Scene s = tiny(0.3, 0.3, 0.0069);
  ReposeRun run(s);
  run.start();
  std::string text, error;
  ASSERT_TRUE(read_scene_text(kTiny, text, error));
  std::string bytes = repose_checkpoint_bytes(text, run, "/tmp");
  bytes[bytes.size() / 2] ^= 0x5a;
  const std::string path = testing::TempDir() + "/damaged_pile.bin";
  std::FILE* f = std::fopen(path.c_str(), "wb");
  ASSERT_NE(f, nullptr);
  std::fwrite(bytes.data(), 1, bytes.size(), f);
  std::fclose(f);
  ReposeRun other(s);
  EXPECT_FALSE(load_repose_checkpoint(path, other, error));
  EXPECT_NE(error.find("checksum"), std::string::npos) << error;
}

}  // namespace
