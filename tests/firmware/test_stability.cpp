// Hard cases stay numerically stable: limits of the domain, degenerate
// inputs, float against double, and a property sweep of the valid domain.
#include <gtest/gtest.h>

#include <cmath>

#include "test_helpers.hpp"

using malt_test::kDeg;

namespace {
template <typename T>
malt::Model<T> make(T phi, T theta, malt::Shape shape, T cohesion, T mu_og, malt::Options opt = {}) {
  malt::SoilT<T> s;
  s.friction_angle = phi;
  s.cohesion = cohesion;
  malt::IntruderT<T> t;
  t.shape = shape;
  t.tip_half_angle = theta;
  t.interface_friction = mu_og;
  t.body_length = T(0.2);
  malt::Model<T> m;
  const auto r = malt::Model<T>::configure(s, t, opt, m);
  EXPECT_TRUE(r.ok()) << malt::field_name(r.field);
  return m;
}
}  // namespace

TEST(Stability, GeneralFailureCohesionFactorConvergesAsPhiVanishes) {
  for (auto acc : {malt::Accuracy::fast, malt::Accuracy::low, malt::Accuracy::standard, malt::Accuracy::high}) {
    const auto at_zero = malt::general_failure_factors(0.0, acc);
    ASSERT_TRUE(std::isfinite(at_zero.K_c));
    EXPECT_NEAR(at_zero.K_phi, 1.0, 1e-12);
    double previous_gap = INFINITY;
    for (double phi = 1e-2; phi >= 1e-10; phi /= 10) {
      const auto k = malt::general_failure_factors(phi, acc);
      const double gap = std::fabs(k.K_c - at_zero.K_c);
      EXPECT_LE(gap, previous_gap * 1.01 + 1e-12) << phi;
      previous_gap = gap;
    }
    EXPECT_LT(previous_gap, 1e-8);
    // float reaches the same limit without cancellation.
    const auto kf = malt::general_failure_factors(1e-7f, acc);
    EXPECT_NEAR(kf.K_c / static_cast<float>(at_zero.K_c), 1.0f, 1e-5f);
  }
}

TEST(Stability, GeneralFailureLimitIsAboveThePunchingLimit) {
  // At φ = 0 punching gives K_c = 2 + π; the slip-line integral adds 2 J'(0) > 0.
  const double kc0 = malt::general_failure_factors(0.0, malt::Accuracy::high).K_c;
  EXPECT_GT(kc0, 2.0 + M_PI);
  EXPECT_LT(kc0, 20.0);
}

TEST(Stability, MaximumFrictionAngleIsFiniteInFloatAndDouble) {
  const double phi = malt::limits::friction_angle_max;
  for (auto acc : {malt::Accuracy::fast, malt::Accuracy::standard}) {
    const auto d = malt::general_failure_factors(phi, acc);
    const auto f = malt::general_failure_factors(static_cast<float>(phi), acc);
    EXPECT_TRUE(std::isfinite(d.K_phi) && std::isfinite(d.K_c));
    EXPECT_NEAR(f.K_phi / static_cast<float>(d.K_phi), 1.0f, 1e-4f);
    EXPECT_NEAR(f.K_c / static_cast<float>(d.K_c), 1.0f, 1e-4f);
  }
}

TEST(Stability, TipAngleExtremesGiveFiniteForces) {
  for (double theta : {malt::limits::tip_half_angle_min, 1 * kDeg, 88 * kDeg, malt::limits::tip_half_angle_max}) {
    for (const malt::ShapeInfo& row : malt::kShapes) {
      const malt::Shape shape = row.shape;
      const auto m = make(35.6 * kDeg, theta, shape, 800.0, 0.3);
      for (double z : {0.0, 1e-6, 0.01, 0.1, 0.3, 5.0}) {
        const auto f = m.force(z);
        EXPECT_EQ(f.status, malt::Status::ok);
        EXPECT_TRUE(std::isfinite(f.force) && f.force >= 0) << theta << " " << z;
      }
    }
  }
}

TEST(Stability, SurfaceAboveAndBeyondTheIntruder) {
  const auto m = make(35.6 * kDeg, 30 * kDeg, malt::Shape::cone, 800.0, 0.3);
  EXPECT_EQ(m.force(0.0).force, 0.0);
  EXPECT_EQ(m.force(0.0).slope, 0.0);
  const auto above = m.force(-0.5);
  EXPECT_EQ(above.status, malt::Status::ok);
  EXPECT_EQ(above.force, 0.0);
  EXPECT_TRUE(above.flags & malt::flag_above_surface);
  const double end = m.geometry().total_length();
  const auto beyond = m.force(end + 0.1);
  EXPECT_TRUE(beyond.flags & malt::flag_past_body);
  EXPECT_DOUBLE_EQ(beyond.force, m.force(end).force);
  EXPECT_EQ(m.force(2000.0).status, malt::Status::out_of_range);
  EXPECT_EQ(m.force(2000.0).force, 0.0);
}

TEST(Stability, NonFiniteDepthIsRejectedWithZeros) {
  const auto m = make(25.0f * static_cast<float>(kDeg), 0.5f, malt::Shape::cone, 200.0f, 0.3f);
  for (float z : {NAN, INFINITY, -INFINITY}) {
    const auto f = m.force(z);
    EXPECT_EQ(f.status, malt::Status::not_finite);
    EXPECT_EQ(f.force, 0.0f);
    EXPECT_EQ(f.slope, 0.0f);
  }
}

TEST(Stability, InterfaceFrictionExtremes) {
  const auto smooth = make(35.6 * kDeg, 30 * kDeg, malt::Shape::cone, 800.0, 0.0);
  const auto rough = make(35.6 * kDeg, 30 * kDeg, malt::Shape::cone, 800.0, 5.0);
  EXPECT_DOUBLE_EQ(smooth.coefficients().friction_factor, 0.5);
  EXPECT_DOUBLE_EQ(rough.coefficients().friction_factor, 1.0);
  EXPECT_TRUE(rough.coefficients().n_clamped);
  EXPECT_NEAR(rough.force(0.03).force, 2 * smooth.force(0.03).force, 1e-9 * rough.force(0.03).force);
}

TEST(Stability, CohesionZeroAndVeryLarge) {
  const auto dry = make(38.6 * kDeg, 45 * kDeg, malt::Shape::square_pyramid, 0.0, 0.3);
  EXPECT_EQ(dry.force(0.02).cohesion, 0.0);
  EXPECT_EQ(dry.coefficients().characteristic_depth, 0.0);
  const auto hard = make(38.6f * static_cast<float>(kDeg), 0.785f, malt::Shape::square_pyramid, 1e9f, 0.3f);
  const auto f = hard.force(0.02f);
  EXPECT_TRUE(std::isfinite(f.force) && f.force > 0);
  EXPECT_TRUE(std::isfinite(hard.coefficients().characteristic_depth));
}

TEST(Stability, FloatAgreesWithDoubleOverTheDomain) {
  int checked = 0;
  for (double deg = 0; deg <= 60.0; deg += 2.5) {
    for (double theta_deg : {0.5, 10.0, 30.0, 60.0, 89.0}) {
      for (const malt::ShapeInfo& row : malt::kShapes) {
        const malt::Shape shape = row.shape;
        for (auto mode : {malt::FailureMode::general, malt::FailureMode::punching}) {
          malt::Options opt = malt::Options::modified(mode);
          const auto d = make(deg * kDeg, theta_deg * kDeg, shape, 500.0, 0.3, opt);
          const auto f = make(static_cast<float>(deg * kDeg), static_cast<float>(theta_deg * kDeg), shape, 500.0f,
                              0.3f, opt);
          for (double z : {1e-4, 0.003, 0.02, 0.1, 0.25}) {
            const double fd = d.force(z).force;
            const double ff = static_cast<double>(f.force(static_cast<float>(z)).force);
            EXPECT_NEAR(ff, fd, 2e-4 * fd + 1e-30) << deg << " " << theta_deg << " " << z;
            ++checked;
          }
        }
      }
    }
  }
  EXPECT_GT(checked, 3000);
}

TEST(Stability, PropertySweepFiniteNonNegativeMonotone) {
  // A deterministic sweep over the valid domain (a fixed-seed LCG picks points).
  unsigned state = 12345U;
  auto uniform = [&state](double lo, double hi) {
    state = state * 1664525U + 1013904223U;
    return lo + (hi - lo) * (state >> 8) / 16777216.0;
  };
  for (int trial = 0; trial < 400; ++trial) {
    malt::Soil s;
    s.friction_angle = uniform(0, malt::limits::friction_angle_max);
    s.grain_density = uniform(500, 8000);
    s.packing_fraction = uniform(0.3, 0.74);
    s.gravity = uniform(0.001, 30);
    s.cohesion = trial % 3 == 0 ? 0.0 : uniform(0, 1e5);
    s.grain_friction = uniform(0.05, 1.5);
    malt::Intruder t;
    t.shape = static_cast<malt::Shape>(trial % static_cast<int>(malt::shape_count));
    t.tip_half_angle = uniform(malt::limits::tip_half_angle_min, malt::limits::tip_half_angle_max);
    t.base_half_width = uniform(0.001, 0.5);
    t.prism_length = uniform(0.01, 2);
    t.body_length = trial % 2 == 0 ? INFINITY : uniform(0, 1);
    t.interface_friction = uniform(0, 1.5);
    t.tooth_count = static_cast<std::uint16_t>(1 + trial % 7);
    malt::Options o;
    o.failure_mode = static_cast<malt::FailureMode>(trial % 2);
    o.accuracy = static_cast<malt::Accuracy>(trial % 4);
    malt::Modeld m;
    ASSERT_TRUE(malt::Modeld::configure(s, t, o, m).ok()) << trial;
    malt::Modelf mf;
    ASSERT_TRUE(malt::Modelf::configure(
                    malt::Soilf{static_cast<float>(s.friction_angle), static_cast<float>(s.grain_density),
                                static_cast<float>(s.packing_fraction), static_cast<float>(s.gravity),
                                static_cast<float>(s.cohesion), static_cast<float>(s.grain_friction)},
                    malt::Intruderf{t.shape, static_cast<float>(t.tip_half_angle), static_cast<float>(t.base_half_width),
                                    static_cast<float>(t.prism_length), static_cast<float>(t.body_length),
                                    static_cast<float>(t.interface_friction), t.tooth_count},
                    o, mf)
                    .ok());
    double last = 0;
    float last_f = 0;
    for (double z = -0.1; z <= 3.0; z += 0.01) {
      const auto f = m.force(z);
      const auto ff = mf.force(static_cast<float>(z));
      ASSERT_EQ(f.status, malt::Status::ok);
      ASSERT_TRUE(std::isfinite(f.force) && std::isfinite(f.slope)) << trial << " z=" << z;
      ASSERT_TRUE(std::isfinite(ff.force)) << trial << " z=" << z;
      ASSERT_GE(f.force, 0.0);
      ASSERT_GE(f.slope, 0.0);
      ASSERT_GE(f.friction, 0.0);
      ASSERT_GE(f.cohesion, 0.0);
      ASSERT_GE(f.force, last) << trial << " z=" << z;
      ASSERT_GE(ff.force, last_f) << trial << " z=" << z;
      last = f.force;
      last_f = ff.force;
    }
  }
}
