// A whole DEM penetration (sim/scenes/slope_cone.toml, ~9 s on 2 cores):
// the settled bed is near the paper's packing of 0.6, and once the tip is a
// few grains deep F_p grows with depth as Eq. 4-5 say for a cone in the tip
// regime, F ∝ z³ (log-log slope near 3). The scene is sized for this: grains
// 0.6x the paper's and a 5 mm cone, so the tip is 3-7 grains deep, where
// surface roughness no longer flattens the curve.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <fstream>
#include <sstream>

#include "protocols/penetration_run.hpp"
#include "scene/scene.hpp"

namespace {
using namespace malt::sim;

TEST(DemRun, SettledBedNearPacking06AndConeForceGrowsAsDepthCubed) {
  std::ifstream in(MALT_SCENES_DIR "/slope_cone.toml");
  std::stringstream text;
  text << in.rdbuf();
  Scene scene;
  std::string error;
  ASSERT_TRUE(parse_scene(text.str(), "slope_cone.toml", scene, error)) << error;
  PenetrationRun run(scene);
  run.start();
  std::atomic<bool> stop{false};
  ASSERT_EQ(run.run(stop, RunHooks{}, error), RunStatus::done) << error;
  const RunState& st = run.state();
  EXPECT_TRUE(st.settled);
  EXPECT_NEAR(st.bed.packing_fraction, 0.60, 0.04);
  // Least-squares slope of ln F against ln z over z >= 3 grain diameters.
  const double d_mean = 2.0e-3 * scene.bed.diameter_scale;
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  for (const Sample& s : st.samples) {
    if (s.depth < 3 * d_mean) continue;
    ASSERT_GT(s.force.z(), 0.0) << "no resistance at depth " << s.depth;
    const double x = std::log(s.depth), y = std::log(s.force.z());
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
    ++n;
  }
  ASSERT_GE(n, 6);
  const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  EXPECT_GT(slope, 2.2);
  EXPECT_LT(slope, 3.8);
  RecordProperty("loglog_slope", std::to_string(slope));
  std::printf("packing %.3f, log-log slope of F_p(z) %.2f over %d samples\n", st.bed.packing_fraction, slope, n);
}

}  // namespace
