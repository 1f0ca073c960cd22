// The reference quadrature itself: Gauss-Kronrod exactness, convergence in
// its tolerance, and Z(η, φ) against a direct check.
#include <gtest/gtest.h>

#include <cmath>

#include "reference_coefficients.hpp"

namespace {
long double power(long double x, const void* k) { return std::pow(x, *static_cast<const int*>(k)); }
long double log_singular(long double x, const void*) { return std::log(x); }
}  // namespace

TEST(Reference, GaussKronrodIntegratesPolynomialsAndLogSingularity) {
  for (int k = 0; k <= 22; ++k) {
    int evals = 0;
    const long double got = malt::reference::adaptive_gauss_kronrod(power, &k, 0, 1, 1e-18L, &evals);
    EXPECT_NEAR(static_cast<double>(got), 1.0 / (k + 1), 1e-16) << k;
  }
  int evals = 0;
  const long double l = malt::reference::adaptive_gauss_kronrod(log_singular, nullptr, 0, 1, 1e-14L, &evals);
  EXPECT_NEAR(static_cast<double>(l), -1.0, 1e-12);
}

TEST(Reference, SelfConsistentAcrossTolerances) {
  for (long double deg : {10.0L, 35.6L, 55.0L}) {
    const long double phi = deg * 3.141592653589793238462643383279502884L / 180;
    const auto loose = malt::reference::general_failure(phi, 1e-8L);
    const auto tight = malt::reference::general_failure(phi, 1e-10L);
    EXPECT_NEAR(static_cast<double>(loose.K_phi / tight.K_phi), 1.0, 1e-12);
    EXPECT_NEAR(static_cast<double>(loose.K_c / tight.K_c), 1.0, 1e-12);
  }
}

TEST(Reference, ZVanishesAtEtaOneAndIsNegativeBelow) {
  const long double phi = 0.6L;
  EXPECT_NEAR(static_cast<double>(malt::reference::z_integral(1.0L, phi)), 0.0, 1e-18);
  long double last = 0;
  for (long double eta = 0.9L; eta > 1e-6L; eta /= 3) {
    const long double z = malt::reference::z_integral(eta, phi);
    EXPECT_LT(z, last);  // more negative as η → 0 (logarithmically)
    last = z;
  }
}
