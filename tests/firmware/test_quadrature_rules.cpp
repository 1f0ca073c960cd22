// The committed Gauss-Legendre tables (gauss_legendre_rules.inc) are exact
// for polynomials up to degree 2n - 1, which pins every node and weight.
#include <gtest/gtest.h>

#include <cmath>

#include "gauss_legendre.hpp"
#include "malt/coefficients.hpp"

TEST(GaussLegendre, ExactForPolynomialsUpToDegree2nMinus1) {
  ASSERT_GE(malt::detail::gauss_rule_count(), 5);
  for (int i = 0; i < malt::detail::gauss_rule_count(); ++i) {
    const int n = malt::detail::gauss_rule_order(i);
    const auto rule = malt::detail::gauss_rule(n);
    ASSERT_EQ(rule.order, n);
    for (int k = 0; k <= 2 * n - 1; ++k) {
      const double got = malt::detail::integrate(rule, 0.0, 1.0, [k](double x) { return std::pow(x, k); });
      EXPECT_NEAR(got, 1.0 / (k + 1), 4e-15) << "n=" << n << " k=" << k;
    }
    // ... and not for degree 2n (so the rule really has order n).
    const double got = malt::detail::integrate(rule, -1.0, 1.0, [n](double x) { return std::pow(x, 2 * n); });
    EXPECT_GT(std::fabs(got - 2.0 / (2 * n + 1)), 1e-17) << n;
  }
}

TEST(GaussLegendre, UnknownOrderIsEmpty) {
  EXPECT_EQ(malt::detail::gauss_rule(5).order, 0);
  EXPECT_TRUE(std::isnan(malt::slip_line_integral_gauss(0.5, 5, 8)));
}
