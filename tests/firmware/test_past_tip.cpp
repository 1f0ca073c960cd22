// Past the tip (issue 18 item 3): f(Θ) belongs to the stagnant zone in front
// of the tip (Eq. 9, Fig. 1b), so the body above it adds K_φ ρ_g ψ g S(h)
// (z - h) without f; and depths far beyond the tested range are flagged.
#include <gtest/gtest.h>

#include <cmath>

#include "malt.h"
#include "test_helpers.hpp"

using malt_test::kDeg;
using malt_test::kTypes;
using malt_test::soil_of;

namespace {
malt::Modeld cone(double theta_deg, double radius, const malt::Soil& soil, double body = INFINITY) {
  malt::Intruder t;
  t.tip_half_angle = theta_deg * kDeg;
  t.base_half_width = radius;
  t.body_length = body;
  malt::Modeld m;
  EXPECT_TRUE(malt::Modeld::configure(soil, t, malt::Options{}, m).ok());
  return m;
}
}  // namespace

TEST(PastTip, BodyAddsItsSectionWithoutTheTipCorrection) {
  const malt::Soil soil = soil_of(kTypes[2], true);  // type C, C = 800 Pa
  for (double theta : {30.0, 45.0, 75.0}) {
    const auto m = cone(theta, 0.0429, soil);
    const auto& c = m.coefficients();
    const double t = std::tan(theta * kDeg), h = 0.0429 / t;
    const double V_h = M_PI / 3 * h * h * h * t * t, S_h = M_PI * h * h * t * t;  // Eq. 5-6 at full burial
    const double gamma = 2500 * 0.6 * 9.8;
    for (double z : {1.5 * h, 2 * h, 0.1 + h}) {
      const auto f = m.force(z);
      const double friction = c.K_phi * gamma * (c.tip_correction * V_h + S_h * (z - h));
      EXPECT_NEAR(f.friction, friction, 1e-12 * friction) << theta << " " << z;
      EXPECT_NEAR(f.cohesion, c.K_c * 800 * S_h, 1e-12 * f.cohesion);
      EXPECT_NEAR(f.slope, c.K_phi * gamma * S_h, 1e-12 * f.slope);  // no f(Θ) on the body
    }
  }
}

TEST(PastTip, TheOldFormulaWasTheIssuesOverestimate) {
  // f(Θ) on the whole volume over-counted the friction term at 2h: 4f/(f+3)
  // for a cone (V(h) = S(h) h / 3), 1.09× at 30° on type C (issue 18 item 3).
  const malt::Soil soil = soil_of(kTypes[2], false);
  const auto m = cone(30.0, 0.0286, soil);
  const double f = m.coefficients().tip_correction;
  const double h = m.geometry().tip_height();
  const double old_over_new = 4 * f / (f + 3);
  EXPECT_NEAR(old_over_new, 1.09, 0.005);
  const double old_friction = m.coefficients().K_phi * 2500 * 0.6 * 9.8 * f * 4 * m.geometry().tip_volume();
  EXPECT_NEAR(old_friction / m.force(2 * h).friction, old_over_new, 1e-12);
}

TEST(PastTip, ContinuousAtTheTipHeightWithTheSlopeChangingThere) {
  for (const malt::ShapeInfo& row : malt::kShapes) {
    malt::Intruder t;
    t.shape = row.shape;
    t.tip_half_angle = 60 * kDeg;  // blunt: f(Θ) > 1 on type C
    malt::Modeld m;
    ASSERT_TRUE(malt::Modeld::configure(soil_of(kTypes[2], true), t, malt::Options{}, m).ok());
    ASSERT_GT(m.coefficients().tip_correction, 1.0);
    const double h = m.geometry().tip_height();
    const auto below = m.force(h), above = m.force(std::nextafter(h, 1.0));
    EXPECT_NEAR(above.force, below.force, 1e-14 * below.force);
    // Left of h the friction grows with f S, right of it with S only.
    const double dz = 1e-7 * h;
    const double left = (m.force(h).force - m.force(h - dz).force) / dz;
    const double right = (m.force(h + dz).force - m.force(h).force) / dz;
    EXPECT_NEAR(left, below.slope, 1e-5 * below.slope) << row.name;
    EXPECT_NEAR(right, m.force(h + 2 * dz).slope, 1e-5 * right) << row.name;
    EXPECT_GT(left, right);
  }
}

TEST(PastTip, HeldPastTheBodyWithZeroSlope) {
  const auto m = cone(30.0, 0.0286, soil_of(kTypes[3], true), 0.1);
  const double end = m.geometry().total_length();
  const auto at_end = m.force(end), past = m.force(end + 0.05);
  EXPECT_EQ(past.force, at_end.force);
  EXPECT_EQ(past.slope, 0.0);
  EXPECT_GT(m.force(end - 1e-4).slope, 0.0);
  EXPECT_TRUE(past.flags & malt::flag_past_body);
}

TEST(PastTip, BeyondTheTestedRangeIsFlaggedThreeWidthsPastBurial) {
  // Threshold z > h + 3 · 2 l (limits::tested_widths_past_tip).
  for (const malt::ShapeInfo& row : malt::kShapes) {
    malt::Intruder t;
    t.shape = row.shape;
    malt::Modeld m;
    ASSERT_TRUE(malt::Modeld::configure(malt::Soil{}, t, malt::Options{}, m).ok());
    const double h = m.geometry().tip_height();
    const double edge = h + malt::limits::tested_widths_past_tip * 2 * t.base_half_width;
    EXPECT_DOUBLE_EQ(m.geometry().tested_depth(), edge);
    EXPECT_FALSE(m.force(h).flags & malt::flag_beyond_tested);
    EXPECT_FALSE(m.force(edge).flags & malt::flag_beyond_tested);
    const auto far = m.force(std::nextafter(edge, 10.0));
    EXPECT_TRUE(far.flags & malt::flag_beyond_tested);
    EXPECT_TRUE(far.flags & malt::flag_past_tip);
    EXPECT_EQ(far.status, malt::Status::ok);  // a flag, not a refusal: the force is still given
    EXPECT_GT(far.force, 0.0);
  }
  // A short body: held and flagged at once.
  const auto short_body = cone(30.0, 0.0286, malt::Soil{}, 0.01);
  const auto f = short_body.force(1.0);
  EXPECT_EQ(f.flags, malt::flag_past_tip | malt::flag_past_body | malt::flag_beyond_tested);
  // The C API carries the same bit.
  EXPECT_EQ(MALT_FLAG_BEYOND_TESTED, static_cast<int>(malt::flag_beyond_tested));
  malt_soil s;
  malt_intruder tool;
  malt_options opt;
  malt_soil_default(&s);
  malt_intruder_default(&tool);
  malt_options_default(&opt);
  malt_model cm;
  ASSERT_EQ(malt_configure(&s, &tool, &opt, &cm, nullptr), MALT_OK);
  EXPECT_TRUE(malt_force(&cm, 1.0).flags & MALT_FLAG_BEYOND_TESTED);
  EXPECT_FALSE(malt_force(&cm, 0.04).flags & MALT_FLAG_BEYOND_TESTED);
}
