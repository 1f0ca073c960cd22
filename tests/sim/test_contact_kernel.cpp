// The contact laws one pair at a time: Mindlin spring and Coulomb limit, the
// rolling and twisting limits of Eq. 2, the cohesion of Eq. 3 with its tail
// and the approach case.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/contact_kernel.hpp"

namespace {
using namespace malt::sim;

constexpr double kR = 1e-3;      // grain radius [m]
constexpr double kM = 1.047e-5;  // ~ 2500 kg/m³ sphere of 1 mm radius [kg]

struct Pair {
  LawConstants law = LawConstants::of(Material{});
  GrainInteraction g;
  PairHistory h;
  Vec3 vi{Vec3::Zero()}, vj{Vec3::Zero()}, wi{Vec3::Zero()}, wj{Vec3::Zero()};
  template <std::uint32_t Mask>
  ContactResult at(double overlap, double dt = 1e-7) {
    const Vec3 d(0, 0, 2 * kR - overlap);  // i above j: n = +z
    return grain_contact<Effects<Mask>>(law, g, d, kR, kR, kM, kM, vi, vj, wi, wj, dt, h);
  }
};

TEST(ContactKernel, HertzNormalForceIsFourThirdsEStarRootRDeltaToTheThreeHalves) {
  Pair p;
  const double delta = 1e-6;
  const ContactResult c = p.at<0>(delta);
  const double expected = 4.0 / 3.0 * p.law.e_star * std::sqrt(0.5 * kR) * std::pow(delta, 1.5);
  EXPECT_NEAR(c.force.z(), expected, 1e-12 * expected);
  EXPECT_DOUBLE_EQ(c.force.x(), 0.0);
}

TEST(ContactKernel, TangentialSpringSticksThenSlidesAtTheCoulombLimit) {
  Pair p;
  p.g.friction = 0.3;
  p.vi = Vec3(1e-3, 0, 0);  // i slides along x relative to j
  const double delta = 1e-6, dt = 1e-7;
  const double fn = 4.0 / 3.0 * p.law.e_star * std::sqrt(0.5 * kR) * std::pow(delta, 1.5);
  const double kt = 8.0 * p.law.g_star * std::sqrt(0.5 * kR * delta);
  // Sticking: F_t = -k_t ξ with ξ = v_t Δt per step (no dashpot without damping).
  ContactResult c = p.at<kTangential>(delta, dt);
  EXPECT_NEAR(c.force.x(), -kt * 1e-3 * dt, 1e-9 * kt * 1e-3 * dt);
  for (int k = 0; k < 10; ++k) c = p.at<kTangential>(delta, dt);
  EXPECT_NEAR(c.force.x(), -kt * 11 * 1e-3 * dt, 1e-9 * kt * 11e-3 * dt);
  // Sliding: long enough that k_t ξ would exceed μ F_n.
  for (int k = 0; k < 200000; ++k) c = p.at<kTangential>(delta, dt);
  EXPECT_NEAR(c.force.x(), -0.3 * fn, 1e-9 * fn);
  EXPECT_NEAR(vec3(p.h.shear).norm() * kt, 0.3 * fn, 1e-9 * fn);  // the spring is held at the limit
  // The friction torque on i: lever (r - δ/2) × F_t, about y.
  EXPECT_NEAR(c.torque.y(), (kR - 0.5 * delta) * (-0.3 * fn) * -1.0, 1e-9 * fn * kR);
}

TEST(ContactKernel, ATurningContactDropsTheNormalPartOfTheSpringAsLiggghtsDoes) {
  // LIGGGHTS 3.8: ξ += v_t Δt, then ξ -= (ξ·n) n, with no rescaling of |ξ|.
  Pair p;
  p.g.friction = 10;  // stays stuck
  const double delta = 1e-6, dt = 1e-7;
  p.h.shear = {2e-9, 0, 0};
  p.h.touched = 1;
  // The pair turned: n is now tilted by 0.1 rad about y, towards +x.
  const double a = 0.1, dist = 2 * kR - delta;
  const Vec3 n(std::sin(a), 0, std::cos(a));
  grain_contact<Effects<kTangential>>(p.law, p.g, dist * n, kR, kR, kM, kM, p.vi, p.vj, p.wi, p.wj, dt, p.h);
  const Vec3 expected = Vec3(2e-9, 0, 0) - Vec3(2e-9, 0, 0).dot(n) * n;
  const Vec3 shear = vec3(p.h.shear);
  EXPECT_NEAR((shear - expected).norm(), 0.0, 1e-12 * 2e-9);
  EXPECT_NEAR(shear.dot(n), 0.0, 1e-12 * 2e-9);
  EXPECT_LT(shear.norm(), 2e-9 * std::cos(a) + 1e-15);  // shortened, not rescaled
}

TEST(ContactKernel, WithoutTheTangentialEffectThereIsNoTangentialForce) {
  Pair p;
  p.vi = Vec3(1e-3, 0, 0);
  ContactResult c;
  for (int k = 0; k < 100; ++k) c = p.at<kDamping | kRolling>(1e-6);
  EXPECT_EQ(c.force.x(), 0.0);
  EXPECT_TRUE(vec3(p.h.shear).isZero());
}

TEST(ContactKernel, RollingTorqueIsASpringThenLimitedAsEq2Says) {
  Pair p;
  p.g.rolling_shape = 0.6;
  p.wi = Vec3(1.0, 0, 0);  // relative rolling about x
  const double delta = 1e-6, dt = 1e-7, r_eff = 0.5 * kR, chi_r = 0.6 * r_eff;
  const double kn = 4.0 / 3.0 * p.law.e_star * std::sqrt(r_eff * delta);
  const double fn = kn * delta;
  ContactResult c = p.at<kRolling>(delta, dt);
  EXPECT_NEAR(c.torque.x(), -0.25 * chi_r * chi_r * kn * 1.0 * dt, 1e-9 * 0.25 * chi_r * chi_r * kn * dt);
  for (int k = 0; k < 1000000 && std::fabs(c.torque.x()) < 0.525 * fn * chi_r * (1 - 1e-12); ++k)
    c = p.at<kRolling>(delta, dt);
  EXPECT_NEAR(std::fabs(c.torque.x()), 0.525 * fn * chi_r, 1e-9 * fn * chi_r);
  for (int k = 0; k < 100; ++k) c = p.at<kRolling>(delta, dt);
  EXPECT_NEAR(std::fabs(c.torque.x()), 0.525 * fn * chi_r, 1e-9 * fn * chi_r);  // stays at the limit
}

TEST(ContactKernel, TwistingTorqueIsLimitedAsEq2Says) {
  Pair p;
  p.g.rolling_shape = 0.6;
  p.g.friction = 0.5;
  p.wi = Vec3(0, 0, 5.0);  // relative spin about the normal
  const double delta = 1e-6, dt = 1e-7, r_eff = 0.5 * kR, chi_r = 0.6 * r_eff;
  const double fn = 4.0 / 3.0 * p.law.e_star * std::sqrt(r_eff * delta) * delta;
  const double kt = 8.0 * p.law.g_star * std::sqrt(r_eff * delta);
  ContactResult c = p.at<kTwisting>(delta, dt);
  EXPECT_NEAR(c.torque.z(), -0.5 * chi_r * chi_r * kt * 5.0 * dt, 1e-9 * 0.5 * chi_r * chi_r * kt * 5.0 * dt);
  for (int k = 0; k < 2000000; ++k) c = p.at<kTwisting>(delta, dt);
  EXPECT_NEAR(std::fabs(c.torque.z()), 0.65 * 0.5 * fn * chi_r, 1e-9 * fn * chi_r);
  EXPECT_DOUBLE_EQ(c.torque.x(), 0.0);
}

TEST(ContactKernel, CohesionInContactThenTheTailThenTheBondBreaks) {
  Pair p;
  p.g.cohesion = 800;
  p.g.friction = 0.8;
  const double f0 = 800 / 0.8 * (2 * kR) * (2 * kR);
  // In contact: attractive f0 on top of the Hertz repulsion.
  const double delta = 1e-7;
  const double hertz = 4.0 / 3.0 * p.law.e_star * std::sqrt(0.5 * kR) * std::pow(delta, 1.5);
  EXPECT_NEAR(p.at<kCohesion>(delta).force.z(), hertz - f0, 1e-9 * f0);
  EXPECT_TRUE(p.h.bonded);
  // Separated by half the tail: half the force, still attractive.
  const double gap = 0.5 * 0.1 * 2 * kR;
  EXPECT_NEAR(p.at<kCohesion>(-gap).force.z(), -0.5 * f0, 1e-9 * f0);
  // Beyond Δx (r_i + r_j): no force, and the bond is gone.
  EXPECT_EQ(p.at<kCohesion>(-0.11 * 2 * kR).force.z(), 0.0);
  EXPECT_FALSE(p.h.bonded);
  // Approaching inside the tail range without having touched: no force.
  EXPECT_EQ(p.at<kCohesion>(-gap).force.z(), 0.0);
}

TEST(ContactKernel, ThePairIsExactlyAntisymmetric) {
  const LawConstants law = LawConstants::of(Material{});
  GrainInteraction g;
  g.rolling_shape = 0.6;
  g.cohesion = 100;
  PairHistory hi, hj;
  const Vec3 d(0.3e-3, -0.2e-3, 1.95e-3);
  const Vec3 vi(1e-3, 2e-3, -3e-3), vj(-2e-3, 0.5e-3, 1e-3), wi(3, -1, 2), wj(-1, 4, 0.5);
  for (int k = 0; k < 50; ++k) {
    const auto a = grain_contact<Effects<kAllEffects>>(law, g, d, 1e-3, 1.1e-3, kM, 1.2 * kM, vi, vj, wi, wj, 1e-7, hi);
    const auto b = grain_contact<Effects<kAllEffects>>(law, g, Vec3(-d), 1.1e-3, 1e-3, 1.2 * kM, kM, vj, vi, wj, wi, 1e-7, hj);
    ASSERT_EQ(a.force, Vec3(-b.force)) << "step " << k;
  }
}

}  // namespace
