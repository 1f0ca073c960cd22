// Eq. 14 punching factors against Table 3 and at the φ → 0 limit.
#include <gtest/gtest.h>

#include <cmath>

#include "test_helpers.hpp"

using malt_test::kDeg;

TEST(Punching, MatchesTable3WithinItsPrintedOffset) {
  // Eq. 14 is closed-form, yet at the printed φ every Table 3 punching value
  // comes out 0.2-0.4 % low (e.g. 35.89 vs 36.0, 20.72 vs 20.8): consistent
  // with the paper evaluating φ to more digits than it prints. We assert the
  // agreement and the sign of the offset; docs/model.md reports each one.
  struct Row { double phi_deg, K_phi, K_c; };
  const Row rows[] = {{17.3, 4.9, 12.6}, {25.0, 10.7, 20.8}, {35.6, 36.0, 48.8}, {38.6, 53.1, 65.3}};
  for (const Row& r : rows) {
    const auto k = malt::punching_factors(r.phi_deg * kDeg);
    EXPECT_NEAR(k.K_phi / r.K_phi, 1.0, 5e-3) << "phi=" << r.phi_deg;
    EXPECT_NEAR(k.K_c / r.K_c, 1.0, 5e-3) << "phi=" << r.phi_deg;
    EXPECT_LT(k.K_c, r.K_c) << "phi=" << r.phi_deg;
  }
}

TEST(Punching, MatchesTheLiteralFormulaAwayFromZero) {
  for (double deg = 1.0; deg <= 60.0; deg += 1.0) {
    const double phi = deg * kDeg, s = std::sin(phi);
    const double K_phi = (1 + s) / (1 - s) * std::exp(M_PI * std::tan(phi));
    const double K_c = (K_phi - 1) / std::tan(phi);
    const auto k = malt::punching_factors(phi);
    EXPECT_NEAR(k.K_phi / K_phi, 1.0, 1e-14);
    EXPECT_NEAR(k.K_c / K_c, 1.0, 1e-12);
  }
}

TEST(Punching, CohesionFactorTendsToTwoPlusPiAsPhiVanishes) {
  // K_c = (K_φ - 1) cot φ is 0/0 at φ = 0; its limit is dK_φ/dφ(0) = 2 + π.
  EXPECT_DOUBLE_EQ(malt::punching_factors(0.0).K_c, 2.0 + M_PI);
  EXPECT_DOUBLE_EQ(malt::punching_factors(0.0).K_phi, 1.0);
  double previous = malt::punching_factors(1e-1).K_c;
  for (double phi = 1e-2; phi >= 1e-12; phi /= 10) {
    const double kc = malt::punching_factors(phi).K_c;
    EXPECT_LT(std::fabs(kc - (2.0 + M_PI)), std::fabs(previous - (2.0 + M_PI)) + 1e-15) << phi;
    previous = kc;
  }
  // K_c(φ) - (2 + π) is linear in φ with a finite slope: no cancellation
  // noise even at φ = 1e-12 (the literal formula would be pure noise there).
  const double slope = (malt::punching_factors(1e-4).K_c - (2.0 + M_PI)) / 1e-4;
  for (double phi = 1e-6; phi >= 1e-12; phi /= 100)
    EXPECT_NEAR((malt::punching_factors(phi).K_c - (2.0 + M_PI)) / phi, slope, 1e-2 * slope + 4e-16 / phi) << phi;
  EXPECT_NEAR(malt::punching_factors(1e-6f).K_c, static_cast<float>(2.0 + M_PI), 2e-5f);
  EXPECT_FLOAT_EQ(malt::punching_factors(0.0f).K_c, static_cast<float>(2.0 + M_PI));
}
