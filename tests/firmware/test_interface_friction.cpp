// Eq. 15 interface-friction factor with n clamped to [0, 1].
#include <gtest/gtest.h>

#include <cmath>

#include "test_helpers.hpp"

using malt_test::kDeg;

TEST(InterfaceFriction, HalfAtZeroAndOneAtSaturation) {
  const double phi = 35.6 * kDeg;
  double n = -1;
  bool clamped = true;
  EXPECT_DOUBLE_EQ(malt::interface_friction_factor(0.0, phi, &n, &clamped), 0.5);
  EXPECT_EQ(n, 0.0);
  EXPECT_FALSE(clamped);
  EXPECT_DOUBLE_EQ(malt::interface_friction_factor(std::tan(phi), phi, &n, &clamped), 1.0);
  EXPECT_EQ(n, 1.0);
  EXPECT_FALSE(clamped);
}

TEST(InterfaceFriction, IntermediateFollowsEq15) {
  const double phi = 25.0 * kDeg, mu = 0.3;
  const double n = mu / std::tan(phi);
  EXPECT_NEAR(malt::interface_friction_factor(mu, phi), n + (1 - n * n) / 2, 1e-15);
}

TEST(InterfaceFriction, ClampedAboveTanPhiInsteadOfFallingAgain) {
  const double phi = 17.3 * kDeg;  // tan φ = 0.311
  double n = 0;
  bool clamped = false;
  EXPECT_DOUBLE_EQ(malt::interface_friction_factor(0.7, phi, &n, &clamped), 1.0);
  EXPECT_EQ(n, 1.0);
  EXPECT_TRUE(clamped);
  // Unclamped, n = 2.25 would give 2.25 + (1 - 5.06)/2 = 0.22: the clamp is what Table 5 needs.
}

TEST(InterfaceFriction, ZeroFrictionAngleIsDefined) {
  EXPECT_DOUBLE_EQ(malt::interface_friction_factor(0.0, 0.0), 0.5);
  EXPECT_DOUBLE_EQ(malt::interface_friction_factor(0.3, 0.0), 1.0);
}

TEST(InterfaceFriction, MonotoneInMu) {
  const double phi = 38.6 * kDeg;
  double last = 0;
  for (double mu = 0; mu < 2; mu += 0.01) {
    const double f = malt::interface_friction_factor(mu, phi);
    EXPECT_GE(f, last - 1e-15);
    EXPECT_LE(f, 1.0);
    last = f;
  }
}
