// Eq. 9 tip correction and the stagnant-zone angle.
#include <gtest/gtest.h>

#include <cmath>

#include "test_helpers.hpp"

using malt_test::kDeg;

TEST(TipCorrection, BetaIsFortyFiveMinusHalfPhi) {
  EXPECT_NEAR(malt::stagnant_zone_angle(35.6 * kDeg), (45 - 17.8) * kDeg, 1e-15);
}

TEST(TipCorrection, OneAtAndBelowBetaAndTanRatioAbove) {
  const double phi = 35.6 * kDeg, beta = malt::stagnant_zone_angle(phi);
  EXPECT_EQ(malt::tip_correction(beta * 0.5, phi), 1.0);
  EXPECT_EQ(malt::tip_correction(beta, phi), 1.0);
  EXPECT_NEAR(malt::tip_correction(60 * kDeg, phi), std::tan(60 * kDeg) / std::tan(beta), 1e-14);
}

TEST(TipCorrection, ContinuousAtBeta) {
  for (double deg : {0.0, 17.3, 25.0, 35.6, 38.6, 60.0}) {
    const double phi = deg * kDeg, beta = malt::stagnant_zone_angle(phi);
    const double below = malt::tip_correction(std::nextafter(beta, 0.0), phi);
    const double above = malt::tip_correction(std::nextafter(beta, 2.0), phi);
    EXPECT_NEAR(below, 1.0, 1e-15);
    EXPECT_NEAR(above, 1.0, 1e-14) << deg;
    const float bf = malt::stagnant_zone_angle(static_cast<float>(phi));
    EXPECT_NEAR(malt::tip_correction(std::nextafter(bf, 2.0f), static_cast<float>(phi)), 1.0f, 1e-6f);
  }
}
