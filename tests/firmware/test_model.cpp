// Model<T>: Eq. 4 assembly, Table 7 C', Eq. 11 z*, Eq. 15 in the model,
// teeth, batch, derivative and the keep-last-good rule.
#include <gtest/gtest.h>

#include <cmath>

#include "test_helpers.hpp"

using malt_test::kDeg;
using malt_test::kTypes;
using malt_test::soil_of;

namespace {
malt::Modeld configured(const malt::Soil& soil, const malt::Intruder& tool, const malt::Options& opt) {
  malt::Modeld m;
  const auto r = malt::Modeld::configure(soil, tool, opt, m);
  EXPECT_TRUE(r.ok()) << malt::field_name(r.field);
  return m;
}
}  // namespace

TEST(Model, ForceIsEq4) {
  const malt::Soil soil = soil_of(kTypes[2], true);  // type C cohesive
  const malt::Intruder tool;                           // 30° cone, μ_og = 0.3
  const auto m = configured(soil, tool, malt::Options{});
  const auto& c = m.coefficients();
  const double z = 0.03, t = std::tan(tool.tip_half_angle);
  const double V = M_PI / 3 * z * z * z * t * t, S = M_PI * z * z * t * t;
  const double friction = c.tip_correction * c.K_phi * 2500 * 0.6 * 9.8 * V;
  const double cohesion = c.K_c * 800 * S;  // general failure: C' = C
  const auto f = m.force(z);
  EXPECT_EQ(f.status, malt::Status::ok);
  EXPECT_NEAR(f.friction, friction, 1e-12 * friction);
  EXPECT_NEAR(f.cohesion, cohesion, 1e-12 * cohesion);
  EXPECT_NEAR(f.force, friction + cohesion, 1e-12 * (friction + cohesion));
  EXPECT_EQ(c.bulk_cohesion, 800.0);
}

TEST(Model, Table7BulkCohesionPerFailureMode) {
  const malt::Soil soil = soil_of(kTypes[0], true);  // type A: C = 100, μ_gg = 0.1
  const auto punching = configured(soil, malt::Intruder{}, malt::Options::modified(malt::FailureMode::punching));
  EXPECT_NEAR(punching.coefficients().bulk_cohesion, 0.6 * 100 / 0.1, 1e-9);
  const auto general = configured(soil, malt::Intruder{}, malt::Options::modified(malt::FailureMode::general));
  EXPECT_EQ(general.coefficients().bulk_cohesion, 100.0);
  const auto unmodified = configured(soil, malt::Intruder{}, malt::Options::unmodified());
  EXPECT_EQ(unmodified.coefficients().bulk_cohesion, 100.0);
  EXPECT_EQ(unmodified.coefficients().friction_factor, 1.0);
}

TEST(Model, Eq15AppliedToBothFactors) {
  const malt::Soil soil = soil_of(kTypes[2], true);
  malt::Intruder tool;
  for (double mu : {0.0, 0.1, 0.3, 0.5, 0.7, 2.0}) {
    tool.interface_friction = mu;
    const auto m = configured(soil, tool, malt::Options{});
    const auto& c = m.coefficients();
    const double n = std::min(1.0, mu / std::tan(soil.friction_angle));
    EXPECT_NEAR(c.friction_factor, n + (1 - n * n) / 2, 1e-15) << mu;
    EXPECT_NEAR(c.K_phi, c.friction_factor * c.failure.K_phi, 1e-12 * c.K_phi);
    EXPECT_NEAR(c.K_c, c.friction_factor * c.failure.K_c, 1e-12 * c.K_c);
    EXPECT_EQ(c.n_clamped, mu > std::tan(soil.friction_angle));
  }
}

TEST(Model, CharacteristicDepthIsWhereTheTermsAreEqual) {
  for (const malt::ShapeInfo& row : malt::kShapes) {
    const malt::Shape shape = row.shape;
    malt::Intruder tool;
    tool.shape = shape;
    tool.tip_half_angle = 15 * kDeg;  // long tip so z* is inside it
    tool.base_half_width = 0.1;
    const auto m = configured(soil_of(kTypes[2], true), tool, malt::Options{});
    const double zs = m.coefficients().characteristic_depth;
    ASSERT_GT(zs, 0.0);
    ASSERT_LT(zs, m.geometry().tip_height());
    const auto f = m.force(zs);
    EXPECT_NEAR(f.friction / f.cohesion, 1.0, 1e-12);
    EXPECT_GT(m.force(zs * 0.5).cohesion, m.force(zs * 0.5).friction);  // cohesion dominates above
    EXPECT_LT(m.force(zs * 1.5).cohesion, m.force(zs * 1.5).friction);
  }
}

TEST(Model, CharacteristicDepthDryIsZeroAndCohesiveMatchesEq11) {
  const auto dry = configured(soil_of(kTypes[2], false), malt::Intruder{}, malt::Options{});
  EXPECT_EQ(dry.coefficients().characteristic_depth, 0.0);
  const auto wet = configured(soil_of(kTypes[2], true), malt::Intruder{}, malt::Options{});
  const auto& c = wet.coefficients();
  EXPECT_NEAR(c.characteristic_depth, 3 * c.K_c * 800 / (c.tip_correction * c.K_phi * 2500 * 0.6 * 9.8), 1e-15);
}

TEST(Model, TeethMultiplyTheForce) {
  malt::Intruder one, five;
  five.tooth_count = 5;
  const auto soil = soil_of(kTypes[3], true);
  const auto m1 = configured(soil, one, malt::Options{});
  const auto m5 = configured(soil, five, malt::Options{});
  EXPECT_NEAR(m5.force(0.02).force, 5 * m1.force(0.02).force, 1e-12 * m5.force(0.02).force);
  EXPECT_NEAR(m5.force(0.02).slope, 5 * m1.force(0.02).slope, 1e-9 * m5.force(0.02).slope);
}

TEST(Model, SlopeIsTheDerivative) {
  for (const malt::ShapeInfo& row : malt::kShapes) {
    const malt::Shape shape = row.shape;
    malt::Intruder tool;
    tool.shape = shape;
    const auto m = configured(soil_of(kTypes[1], true), tool, malt::Options{});
    for (double z : {0.005, 0.02, 0.04, 0.08}) {
      const double dz = 1e-7;
      const double fd = (m.force(z + dz).force - m.force(z - dz).force) / (2 * dz);
      EXPECT_NEAR(m.force(z).slope, fd, 1e-5 * std::fabs(fd) + 1e-6) << z;
    }
  }
}

TEST(Model, BatchEqualsSingleCallsAndReportsWorstStatus) {
  const auto m = configured(soil_of(kTypes[2], true), malt::Intruder{}, malt::Options{});
  const double z[5] = {-0.01, 0.0, 0.01, NAN, 0.04};
  malt::ForceResult<double> out[5];
  EXPECT_EQ(m.force_batch(z, out, 5), malt::Status::not_finite);
  for (int i = 0; i < 5; ++i) {
    const auto single = m.force(z[i]);
    EXPECT_EQ(out[i].status, single.status);
    EXPECT_EQ(out[i].force, single.force);
  }
  EXPECT_EQ(m.force_batch(z + 4, out, 1), malt::Status::ok);
  EXPECT_EQ(m.force_batch(nullptr, out, 1), malt::Status::inconsistent);
}

TEST(Model, FailedConfigureKeepsTheLastGoodModel) {
  auto m = configured(soil_of(kTypes[2], true), malt::Intruder{}, malt::Options{});
  const double before = m.force(0.03).force;
  malt::Soil bad = soil_of(kTypes[2], true);
  bad.friction_angle = NAN;
  const auto r = malt::Modeld::configure(bad, malt::Intruder{}, malt::Options{}, m);
  EXPECT_EQ(r.status, malt::Status::not_finite);
  EXPECT_EQ(r.field, malt::Field::friction_angle);
  EXPECT_EQ(m.force(0.03).force, before);
}

TEST(Model, UnconfiguredModelRefusesToAnswer) {
  const malt::Modelf m;
  const auto f = m.force(0.01f);
  EXPECT_EQ(f.status, malt::Status::not_configured);
  EXPECT_EQ(f.force, 0.0f);
}

TEST(Model, PunchingModeUsesEq14) {
  const auto m = configured(soil_of(kTypes[1], false), malt::Intruder{},
                            malt::Options::modified(malt::FailureMode::punching));
  const auto p = malt::punching_factors(25.0 * kDeg);
  EXPECT_DOUBLE_EQ(m.coefficients().failure.K_phi, p.K_phi);
  EXPECT_DOUBLE_EQ(m.coefficients().failure.K_c, p.K_c);
}
