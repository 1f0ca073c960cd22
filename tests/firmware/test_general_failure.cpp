// Eq. 7-8 general failure: every accuracy setting against the independent
// long-double reference, and the reference against Table 3.
#include <gtest/gtest.h>

#include <cmath>

#include "reference_coefficients.hpp"
#include "test_helpers.hpp"

using malt_test::kDeg;

namespace {
struct Tolerance {
  malt::Accuracy accuracy;
  double relative;  // documented bound (docs/accuracy.md shows the measured error)
};
constexpr Tolerance kTolerances[] = {
    {malt::Accuracy::fast, 1e-9},
    {malt::Accuracy::low, 1e-4},
    {malt::Accuracy::standard, 1e-6},
    {malt::Accuracy::high, 1e-12},
};
}  // namespace

TEST(GeneralFailure, EverySettingMeetsItsBoundAgainstTheReference) {
  for (double deg = 0.5; deg <= 60.0; deg += 2.5) {
    const long double phi = static_cast<long double>(deg * kDeg);
    const auto ref = malt::reference::general_failure(phi);
    for (const Tolerance& t : kTolerances) {
      const auto k = malt::general_failure_factors(static_cast<double>(phi), t.accuracy);
      EXPECT_NEAR(k.K_phi / static_cast<double>(ref.K_phi), 1.0, t.relative) << deg << " acc=" << int(t.accuracy);
      EXPECT_NEAR(k.K_c / static_cast<double>(ref.K_c), 1.0, t.relative) << deg << " acc=" << int(t.accuracy);
    }
  }
}

TEST(GeneralFailure, Table3WithinTheDocumentedOffset) {
  // model.md: accurate quadrature of Eq. 7-8 gives values about 1 % above the
  // printed Table 3 for C and D and 0.5 % for B. We assert agreement within
  // 1.5 % and that the offset is the documented sign, not a tuned match.
  struct Row { double phi_deg, K_phi, K_c; };
  const Row rows[] = {{17.3, 7.3, 20.1}, {25.0, 20.0, 40.8}, {35.6, 103.7, 143.4}, {38.6, 177.8, 221.5}};
  for (const Row& r : rows) {
    const auto k = malt::general_failure_factors(r.phi_deg * kDeg, malt::Accuracy::standard);
    EXPECT_NEAR(k.K_phi / r.K_phi, 1.0, 0.015) << r.phi_deg;
    EXPECT_NEAR(k.K_c / r.K_c, 1.0, 0.015) << r.phi_deg;
    if (r.phi_deg > 30) {
      EXPECT_GT(k.K_phi, r.K_phi);
      EXPECT_GT(k.K_c, r.K_c);
    }
  }
}

TEST(GeneralFailure, ExceedsPunchingEverywhere) {
  for (double deg = 1; deg <= 60; deg += 1) {
    const auto g = malt::general_failure_factors(deg * kDeg, malt::Accuracy::standard);
    const auto p = malt::punching_factors(deg * kDeg);
    EXPECT_GT(g.K_phi, p.K_phi);
    EXPECT_GT(g.K_c, p.K_c);
  }
}
