// The float path's accuracy, as a test rather than only a benchmark figure
// (issue 18 item 5): K_φ and K_c of every accuracy setting in float against
// the long-double reference over the benchmark's φ grid (0..60° by 0.5° and
// the paper's 17.3°, 35.6°, 38.6°, φ rounded to float towards 0, so that the
// error measured is the float computation's, not φ's rounding), and the whole
// Model<float> force against a long-double evaluation of Eq. 4.
//
// docs/accuracy.md measured the worst errors at 5.4e-7 (fast), 3.2e-5 (low),
// 9.3e-7 (standard, 7 % inside 1e-6) and 9.3e-7 (high). The bounds below are
// the documented goals: 1e-6 for the default and for every setting at least
// as accurate, 1e-4 for low.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "reference_coefficients.hpp"
#include "test_helpers.hpp"

namespace {

using LD = long double;

struct GridPoint {
  float phi;  // the float φ; double and long double see the same value
  LD K_phi, K_c;
};

/// φ rounded to float towards zero, as bench/bench_accuracy.cpp does.
float float_towards_zero(double phi) {
  float f = static_cast<float>(phi);
  if (static_cast<double>(f) > phi) f = std::nextafter(f, 0.0f);
  return f;
}

const std::vector<GridPoint>& grid() {
  static const std::vector<GridPoint> points = [] {
    std::vector<double> degrees;
    for (int i = 0; i <= 120; ++i) degrees.push_back(0.5 * i);
    for (double d : {17.3, 35.6, 38.6}) degrees.push_back(d);
    std::vector<GridPoint> out;
    for (double d : degrees) {
      const float phi = float_towards_zero(d * malt::limits::deg);
      if (phi == 0.0f) continue;  // the reference's K_c = (K_φ - 1) cot φ is 0/0 there
      const auto r = malt::reference::general_failure(static_cast<LD>(phi));
      out.push_back({phi, r.K_phi, r.K_c});
    }
    return out;
  }();
  return points;
}

struct Worst {
  double error{0};
  double phi_deg{0};
};

}  // namespace

TEST(FloatAccuracy, EverySettingMeetsItsBoundInFloatOverTheBenchmarkGrid) {
  struct Bound {
    malt::Accuracy accuracy;
    double relative;
  };
  const Bound bounds[] = {{malt::Accuracy::fast, 1e-6},
                          {malt::Accuracy::low, 1e-4},
                          {malt::Accuracy::standard, 1e-6},
                          {malt::Accuracy::high, 1e-6}};
  ASSERT_EQ(grid().size(), 123U);
  for (const Bound& b : bounds) {
    Worst worst;
    for (const GridPoint& p : grid()) {
      const malt::BearingFactors<float> k = malt::general_failure_factors(p.phi, b.accuracy);
      const double e_phi = static_cast<double>(std::fabs(static_cast<LD>(k.K_phi) / p.K_phi - 1));
      const double e_c = static_cast<double>(std::fabs(static_cast<LD>(k.K_c) / p.K_c - 1));
      const double e = std::max(e_phi, e_c);
      if (!(e <= worst.error)) worst = {e, static_cast<double>(p.phi) / malt::limits::deg};
    }
    const char* name = malt::kAccuracies[static_cast<int>(b.accuracy)].name;
    EXPECT_LE(worst.error, b.relative) << name << ": worst at " << worst.phi_deg << " deg";
    // The measured figure goes into the test's XML output, beside docs/accuracy.md's.
    char text[64];
    std::snprintf(text, sizeof text, "%.2e at %g deg", worst.error, worst.phi_deg);
    RecordProperty(std::string("float_worst_rel_err_") + name, text);
  }
}

// The default setting end to end: Model<float>::force (Eq. 4 with Eq. 15, 9,
// the geometry and the teeth) against the same formula in long double from
// the reference's K, for every shape, at depths in the tip and on the body.
TEST(FloatAccuracy, DefaultFloatModelForceWithinTwoMillionthsOfLongDouble) {
  const malt::Options opt;  // the default: general failure, table7, Eq. 15, Accuracy::fast
  ASSERT_EQ(opt.accuracy, malt::Accuracy::fast);
  double worst = 0;
  for (const GridPoint& p : grid()) {
    for (const malt::ShapeInfo& row : malt::kShapes) {
      malt::Soilf s;
      s.friction_angle = p.phi;
      s.cohesion = 800.0f;
      malt::Intruderf t;
      t.shape = row.shape;
      t.tooth_count = 3;
      malt::Modelf m;
      ASSERT_TRUE(malt::Modelf::configure(s, t, opt, m).ok());
      // Eq. 15 and Eq. 9 in long double, from the same float inputs.
      const LD phi = p.phi, mu = t.interface_friction, theta = t.tip_half_angle;
      const LD n = std::min(1.0L, mu / std::tan(phi));
      const LD factor = n + (1 - n * n) / 2;
      const LD beta = 3.141592653589793238462643383279502884L / 4 - phi / 2;
      const LD f = theta > beta ? std::tan(theta) / std::tan(beta) : 1.0L;
      const LD gamma = static_cast<LD>(s.grain_density) * s.packing_fraction * s.gravity;
      const int mexp = row.section_exponent;
      LD a = static_cast<LD>(row.section_factor) * std::pow(std::tan(theta), mexp);
      if (row.uses_prism_length) a *= static_cast<LD>(t.prism_length);
      const LD h = static_cast<LD>(t.base_half_width) / std::tan(theta);
      for (float fraction : {0.25f, 0.9f, 2.0f}) {
        // The depth the float model sees, widened exactly: the comparison measures arithmetic only.
        const float zf = fraction * m.geometry().tip_height();
        const LD z = zf;
        const LD zt = std::min(z, h);
        const LD S_tip = a * std::pow(zt, mexp);
        const LD V = f * S_tip * zt / (mexp + 1) + (z > h ? a * std::pow(h, mexp) * (z - h) : 0.0L);
        const LD want = 3 * factor * (p.K_phi * gamma * V + p.K_c * static_cast<LD>(s.cohesion) * S_tip);
        const LD got = m.force(zf).force;
        worst = std::max(worst, static_cast<double>(std::fabs(got / want - 1)));
      }
    }
  }
  EXPECT_LE(worst, 2e-6);
  EXPECT_GT(worst, 0.0);  // float rounding is there to see: the comparison is real
}
