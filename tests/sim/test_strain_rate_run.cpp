// The strain-rate field in a penetration run (issue 14, part 3): the
// scene's [strain_rate] keys, the windows, a probe that changes no sample,
// the measured failure mode in the results' header, and a resumed run that
// ends with the same fields bit for bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <string>

#include "io/checkpoint.hpp"
#include "io/run_messages.hpp"
#include "protocols/penetration_run.hpp"
#include "scene/scene.hpp"
#include "tiny_scene.hpp"

namespace {
using namespace malt::sim;

// The run tests' tiny scene, penetrating 2 mm in two 1 mm windows of 1 mm cells.
const std::string kTiny = malt::sim::test::kTinyScene;

const std::string kProbe =
    "[strain_rate]\nenabled = true\ncell = 0.001\nhalf_thickness = 0.002\nwindow_depth = 0.001\nevery_steps = 5\n";

Scene parse(const std::string& text, const std::string& name = "tiny.toml") {
  Scene s;
  std::string error;
  EXPECT_TRUE(parse_scene(text, name, s, error)) << error;
  return s;
}

std::string refusal(const std::string& text) {
  Scene s;
  std::string error;
  EXPECT_FALSE(parse_scene(text, "bad.toml", s, error));
  return error;
}

void run_to_end(PenetrationRun& run, const RunHooks& hooks = {}) {
  std::atomic<bool> stop{false};
  std::string error;
  ASSERT_EQ(run.run(stop, hooks, error), RunStatus::done) << error;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

TEST(StrainRateScene, DefaultsFollowThePapersGridScaledWithTheGrains) {
  const Scene s = parse(kTiny + "[strain_rate]\nenabled = true\n");
  EXPECT_DOUBLE_EQ(s.strain_rate.cell, 2e-3);  // the paper's 2 mm, diameter_scale 1
  EXPECT_DOUBLE_EQ(s.strain_rate.half_thickness, 2e-3);
  EXPECT_DOUBLE_EQ(s.strain_rate.window_depth, 4e-3);
  Scene half;
  std::string error;
  std::string text = kTiny;
  text.replace(text.find("particles = 250"), 15, "particles = 250\ndiameter_scale = 0.5");
  ASSERT_TRUE(parse_scene(text + "[strain_rate]\nenabled = true\n", "half.toml", half, error)) << error;
  EXPECT_DOUBLE_EQ(half.strain_rate.cell, 1e-3);
  EXPECT_FALSE(parse(kTiny).strain_rate.enabled);  // off unless asked for
}

TEST(StrainRateScene, BadSettingsNameTheFileLineAndKey) {
  // Line numbers count from the scene's first line (kTiny starts with a newline).
  const int after = static_cast<int>(std::count(kTiny.begin(), kTiny.end(), '\n')) + 1;
  const std::string wide = refusal(kTiny + "[strain_rate]\nenabled = true\ncell = 0.005\n");
  EXPECT_EQ(wide.rfind("bad.toml:" + std::to_string(after + 2) + ": strain_rate.cell", 0), 0U) << wide;
  EXPECT_NE(wide.find("fewer than 3 cells"), std::string::npos) << wide;
  const std::string many = refusal(kTiny + "[strain_rate]\nenabled = true\nwindow_depth = 1e-6\n");
  EXPECT_EQ(many.rfind("bad.toml:" + std::to_string(after + 2) + ": strain_rate.window_depth", 0), 0U) << many;
  EXPECT_NE(many.find("2000 windows"), std::string::npos) << many;
  const std::string steps = refusal(kTiny + "[strain_rate]\nevery_steps = 0\n");
  EXPECT_EQ(steps.rfind("bad.toml:" + std::to_string(after + 1) + ": strain_rate.every_steps", 0), 0U) << steps;
  const std::string unknown = refusal(kTiny + "[strain_rate]\ngrid = 1\n");
  EXPECT_NE(unknown.find("strain_rate.grid is not a known key"), std::string::npos) << unknown;
}

TEST(StrainRateWindows, TheLastEndsAtTheTargetDepthAndTheFirstAtTheSurface) {
  Scene s = parse(kTiny + kProbe);
  ASSERT_EQ(strain_rate_window_count(s), 2);
  EXPECT_DOUBLE_EQ(strain_rate_window_start(s, 0), 0.0);
  EXPECT_DOUBLE_EQ(strain_rate_window_start(s, 1), 0.001);
  EXPECT_DOUBLE_EQ(strain_rate_window_start(s, 2), 0.002);
  s.strain_rate.window_depth = 0.0015;  // not a divisor: the first window is the short one
  ASSERT_EQ(strain_rate_window_count(s), 2);
  EXPECT_DOUBLE_EQ(strain_rate_window_start(s, 0), 0.0);
  EXPECT_DOUBLE_EQ(strain_rate_window_start(s, 1), 0.0005);
  EXPECT_DOUBLE_EQ(strain_rate_window_start(s, 2), 0.002);
  // The grid is centred on the axis and reaches above the surface.
  const StrainRateGrid g = strain_rate_grid(s, 0.006);
  EXPECT_EQ(g.nx, 12);
  EXPECT_NEAR(g.x_min + 0.5 * g.nx * g.cell, 0.006, 1e-15);
  EXPECT_GT(g.z_min + g.nz * g.cell, 0.006 + 2 * g.cell);
  EXPECT_DOUBLE_EQ(g.y_plane, 0.006);
}

TEST(StrainRateRun, TheProbeChangesNoSampleAndGivesEveryWindow) {
  PenetrationRun plain(parse(kTiny));
  plain.start();
  run_to_end(plain);
  PenetrationRun probed(parse(kTiny + kProbe));
  probed.start();
  int reported = 0;
  RunHooks hooks;
  hooks.on_strain_window = [&](const StrainRateWindow& w, const StrainRateField& f) {
    EXPECT_EQ(w.index, reported++);
    EXPECT_EQ(f.gamma_dot.size(), w.gamma_dot.size());
    EXPECT_TRUE(same_bits(f.gamma_dot, w.gamma_dot));
  };
  run_to_end(probed, hooks);
  ASSERT_EQ(probed.state().samples.size(), plain.state().samples.size());
  for (std::size_t k = 0; k < plain.state().samples.size(); ++k)
    EXPECT_EQ(probed.state().samples[k].force, plain.state().samples[k].force) << "sample " << k;  // bit for bit
  const StrainRateProgress& p = probed.state().strain;
  ASSERT_EQ(p.done.size(), 2U);
  EXPECT_EQ(reported, 2);
  EXPECT_FALSE(p.active);
  for (const StrainRateWindow& w : p.done) {
    EXPECT_GT(w.snapshots, 10U);
    EXPECT_TRUE(w.verdict.ok);
    std::size_t fitted = 0;
    for (double g : w.gamma_dot) fitted += std::isfinite(g) ? 1 : 0;
    EXPECT_GT(fitted, 20U);  // the bed below the surface has rates
  }
  EXPECT_NEAR(p.done.back().depth_to, 0.002, 1e-4);
  EXPECT_TRUE(plain.state().strain.done.empty());  // off: no windows at all

  // failure_mode = -1 (the default): the results' header carries the measured mode.
  const int measured = measured_failure_mode(p);
  ASSERT_TRUE(measured == 0 || measured == 1);
  EXPECT_EQ(run_header(probed).failure_mode, measured);
  EXPECT_EQ(run_header(plain).failure_mode, -1);  // no field: the validator's rule decides
  // A mode the scene states is what the header carries, measured or not.
  std::string text = kTiny + kProbe;
  text.replace(text.find("seed = 3"), 8, "seed = 3\nfailure_mode = " + std::to_string(1 - measured));
  PenetrationRun stated(parse(text));
  stated.start();
  run_to_end(stated);
  EXPECT_EQ(measured_failure_mode(stated.state().strain), measured);
  EXPECT_EQ(run_header(stated).failure_mode, 1 - measured);
}

TEST(StrainRateRun, AResumedRunEndsWithTheSameFieldsBitForBit) {
  const std::string text = kTiny + kProbe;
  const Scene scene = parse(text);
  PenetrationRun straight(scene);
  straight.start();
  run_to_end(straight);

  PenetrationRun first(scene);
  first.start();
  std::atomic<bool> stop{false};
  RunHooks hooks;
  hooks.on_sample = [&](const Sample&) {
    if (first.state().samples.size() == 2) stop = true;  // inside the first window
  };
  std::string error;
  ASSERT_EQ(first.run(stop, hooks, error), RunStatus::interrupted) << error;
  ASSERT_TRUE(first.state().strain.active);
  ASSERT_GT(first.state().strain.sums.snapshots(), 0U);
  const std::string path = ::testing::TempDir() + "strain_checkpoint.bin";
  ASSERT_TRUE(save_checkpoint(path, text, first, error)) << error;
  PenetrationRun resumed(scene);
  ASSERT_TRUE(load_checkpoint(path, resumed, error)) << error;
  run_to_end(resumed);
  const auto& a = straight.state().strain.done;
  const auto& b = resumed.state().strain.done;
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_TRUE(same_bits(a[k].gamma_dot, b[k].gamma_dot)) << "window " << k;
    EXPECT_EQ(a[k].samples, b[k].samples) << "window " << k;
    EXPECT_EQ(a[k].snapshots, b[k].snapshots) << "window " << k;
    EXPECT_EQ(a[k].verdict.surface_reach, b[k].verdict.surface_reach) << "window " << k;
  }
}

}  // namespace
