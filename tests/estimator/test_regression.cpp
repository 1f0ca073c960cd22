// Eq. 10 regression: k and R² against hand-computed answers.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "validate/regression.hpp"

using malt::validate::fit_through_origin;

TEST(Regression, ExactProportionalDataGivesKAndUnitR2) {
  const std::vector<double> dem = {1, 2, 4, 8, 16};
  std::vector<double> model;
  for (double d : dem) model.push_back(1.3 * d);
  const auto fit = fit_through_origin(dem, model);
  ASSERT_TRUE(fit.ok);
  EXPECT_NEAR(fit.k, 1.3, 1e-14);
  EXPECT_NEAR(fit.r_squared, 1.0, 1e-14);
  EXPECT_EQ(fit.samples, 5u);
}

TEST(Regression, MatchesTheClosedFormWithNoise) {
  std::mt19937 rng(7);
  std::normal_distribution<double> g(0, 0.05);
  std::vector<double> dem, model;
  for (int i = 1; i <= 100; ++i) {
    dem.push_back(i * i * 0.01);
    model.push_back(0.8 * dem.back() * (1 + g(rng)));
  }
  double sxy = 0, sxx = 0, mean = 0;
  for (size_t i = 0; i < dem.size(); ++i) {
    sxy += dem[i] * model[i];
    sxx += dem[i] * dem[i];
    mean += model[i] / dem.size();
  }
  const double k = sxy / sxx;
  double ss_res = 0, ss_tot = 0;
  for (size_t i = 0; i < dem.size(); ++i) {
    ss_res += std::pow(model[i] - k * dem[i], 2);
    ss_tot += std::pow(model[i] - mean, 2);
  }
  const auto fit = fit_through_origin(dem, model);
  EXPECT_NEAR(fit.k, k, 1e-12);
  EXPECT_NEAR(fit.r_squared, 1 - ss_res / ss_tot, 1e-12);
  EXPECT_LT(fit.r_squared, 1.0);
  EXPECT_NEAR(fit.k, 0.8, 0.02);
}

TEST(Regression, DegenerateInputIsNotAFit) {
  EXPECT_FALSE(fit_through_origin({}, {}).ok);
  EXPECT_FALSE(fit_through_origin({1.0}, {2.0}).ok);
  EXPECT_FALSE(fit_through_origin({0.0, 0.0}, {1.0, 2.0}).ok);
  EXPECT_FALSE(fit_through_origin({1.0, 2.0}, {1.0}).ok);
}
