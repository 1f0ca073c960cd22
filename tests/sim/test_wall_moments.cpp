// Eq. 2's rolling and twisting moments at the walls (the floor with μ_gg, the
// intruder with μ_og), and r* of Eq. 2 ([grains] rolling_radius): a grain
// rolling or spinning on the floor or on the intruder's flat top is slowed
// at the rate the limits of Eq. 2 give, and not at all without them; r*
// between grains is R* or 2 R*, at a wall the grain's radius either way.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/contact_kernel.hpp"
#include "engine/world.hpp"

namespace {
using namespace malt::sim;

constexpr double kR = 1e-3;  // grain radius [m]
constexpr double kG = 9.81;  // [m/s²]

// Where the grain rests: on the floor, or on the flat top of a cone's body.
enum class Surface { floor, intruder };

struct OneGrain {
  std::unique_ptr<World> w;
  double top{0};  ///< height of the surface it rests on [m]
};

/// One grain settled at rest on `where` (soft grains: a large step), with
/// χ, μ_gg and μ_og as given and the effects of `mask`.
OneGrain settled_grain(Surface where, std::uint32_t mask, double chi, double mu_gg, double mu_og,
                       RollingRadius rolling = RollingRadius::reduced) {
  WorldSettings s;
  s.material.youngs_modulus = 1e7;
  s.timestep = 2e-6;
  s.gravity = kG;
  s.effects = mask;
  s.grains.rolling_shape = chi;
  s.grains.friction = mu_gg;
  s.grains.intruder_friction = mu_og;
  s.grains.rolling_radius = rolling;
  OneGrain g;
  g.w = std::make_unique<World>(s);
  // Placed at the overlap where Hertz carries its weight: m g = 4/3 E* √r δ^{3/2}.
  const double m = s.material.density * 4.0 / 3.0 * M_PI * kR * kR * kR;
  const double e_star = LawConstants::of(s.material).e_star;
  const double sink = std::pow(m * kG / (4.0 / 3.0 * e_star * std::sqrt(kR)), 2.0 / 3.0);
  Vec3 at(0.018, 0.02, kR - sink);
  if (where == Surface::intruder) {
    IntruderGeometry cone;  // a 30° cone of R = 5 mm with a 2 mm body, tip 5 mm above the floor
    cone.base_half_width = 0.005;
    cone.body_length = 0.002;
    const Vec3 apex(0.02, 0.02, 0.005);
    g.w->set_intruder(cone, apex, Vec3::Zero());  // standing still
    g.top = apex.z() + cone.height();
    at.z() = g.top + kR - sink;
  }
  g.w->add_particle(at, kR);
  g.w->rebuild();
  StepError err;
  for (int k = 0; k < 5000; ++k) EXPECT_TRUE(g.w->step(err)) << err.message();  // 10 ms: at rest
  EXPECT_LT(g.w->particles().v[0].norm(), 1e-4);
  return g;
}

/// Sets the grain moving (v, ω) and steps `steps` times.
void move_and_step(OneGrain& g, const Vec3& v, const Vec3& w, int steps) {
  Particles& p = g.w->particles();
  p.v[0] = v;
  p.w[0] = w;
  StepError err;
  for (int k = 0; k < steps; ++k) ASSERT_TRUE(g.w->step(err)) << err.message();
}

constexpr double kV0 = 0.05;  // [m/s]
constexpr int kSteps = 5000;  // 10 ms
constexpr double kT = kSteps * 2e-6;

// Rolling without slipping along x (ω about +y: the contact point at rest).
// Against a moment limited to M = 0.525 F_n χ r* (Eq. 2, r* = r at a wall,
// F_n = m g) the sphere (I = 2/5 m r²) decelerates at a = M / (1.4 m r) =
// 0.375 χ g, once the rolling spring has reached its limit (a fraction of
// a millisecond here).
void expect_rolling(Surface where) {
  const double chi = 0.5;
  const std::uint32_t effects = kDamping | kTangential | kRolling | kTwisting;
  for (double x : {0.0, chi}) {
    OneGrain g = settled_grain(where, effects, x, 0.8, 0.6);
    move_and_step(g, Vec3(kV0, 0, 0), Vec3(0, kV0 / kR, 0), kSteps);
    const double v = g.w->particles().v[0].x();
    if (x == 0.0) {
      EXPECT_NEAR(v, kV0, 1e-3 * kV0) << "χ = 0: it keeps rolling";
    } else {
      const double expected = kV0 - 0.375 * chi * kG * kT;
      EXPECT_NEAR(v, expected, 0.05 * (kV0 - expected)) << "slowed at 0.375 χ g";
      EXPECT_NEAR(g.w->particles().w[0].y() * kR, v, 0.02 * v) << "still rolling without slipping";
    }
  }
  // Without the rolling effect χ does nothing either.
  OneGrain off = settled_grain(where, kDamping | kTangential, chi, 0.8, 0.6);
  move_and_step(off, Vec3(kV0, 0, 0), Vec3(0, kV0 / kR, 0), kSteps);
  EXPECT_NEAR(off.w->particles().v[0].x(), kV0, 1e-3 * kV0);
}

TEST(WallMoments, AGrainRollingOnTheFloorIsSlowedByTheRollingMoment) { expect_rolling(Surface::floor); }
TEST(WallMoments, AGrainRollingOnTheIntruderIsSlowedByTheRollingMoment) { expect_rolling(Surface::intruder); }

// Spinning about the normal: the contact point does not move, so only the
// twisting moment acts, limited to 0.65 μ F_n χ r* (Eq. 2), μ the
// surface's: μ_gg on the floor, μ_og on the intruder. The spin decays at
// α = M / (2/5 m r²) = 1.625 μ χ g / r.
void expect_twisting(Surface where, double mu_gg, double mu_og) {
  const double chi = 0.5, w0 = 100.0;
  const double mu = where == Surface::floor ? mu_gg : mu_og;
  const std::uint32_t effects = kDamping | kTangential | kRolling | kTwisting;
  OneGrain g = settled_grain(where, effects, chi, mu_gg, mu_og);
  move_and_step(g, Vec3::Zero(), Vec3(0, 0, w0), kSteps);
  const double expected = w0 - 1.625 * mu * chi * kG / kR * kT;
  ASSERT_GT(expected, 0.2 * w0);
  EXPECT_NEAR(g.w->particles().w[0].z(), expected, 0.05 * (w0 - expected)) << "slowed at 1.625 μ χ g / r";
  // Without the twisting effect (or with χ = 0) it keeps spinning.
  for (auto [mask, x] : {std::pair{kDamping | kTangential | kRolling, chi}, std::pair{effects, 0.0}}) {
    OneGrain free = settled_grain(where, mask, x, mu_gg, mu_og);
    move_and_step(free, Vec3::Zero(), Vec3(0, 0, w0), kSteps);
    EXPECT_NEAR(free.w->particles().w[0].z(), w0, 1e-6 * w0) << "mask " << mask << ", χ " << x;
  }
}

TEST(WallMoments, AGrainSpinningOnTheFloorIsSlowedByTwistingWithTheFloorsFriction) {
  expect_twisting(Surface::floor, 0.8, 0.3);
}
TEST(WallMoments, AGrainSpinningOnTheIntruderIsSlowedByTwistingWithMuOg) {
  expect_twisting(Surface::intruder, 0.8, 0.3);
}

TEST(WallMoments, AtAWallRStarIsTheGrainRadiusInBothConventions) {
  // The same run bit for bit whichever r* the scene chose between grains.
  for (Surface where : {Surface::floor, Surface::intruder}) {
    const std::uint32_t effects = kDamping | kTangential | kRolling | kTwisting;
    OneGrain a = settled_grain(where, effects, 0.5, 0.8, 0.3, RollingRadius::reduced);
    OneGrain b = settled_grain(where, effects, 0.5, 0.8, 0.3, RollingRadius::grain);
    move_and_step(a, Vec3(kV0, 0, 0), Vec3(3, kV0 / kR, 50), 2000);
    move_and_step(b, Vec3(kV0, 0, 0), Vec3(3, kV0 / kR, 50), 2000);
    EXPECT_EQ(a.w->particles().v[0], b.w->particles().v[0]);
    EXPECT_EQ(a.w->particles().w[0], b.w->particles().w[0]);
    const PairHistory& ha =
        where == Surface::floor ? a.w->histories().floor[0] : a.w->histories().intruder[0];
    EXPECT_NE(vec3(ha.roll).norm(), 0.0) << "the wall contact keeps δθ_r";
    EXPECT_NE(ha.twist, 0.0) << "... and δθ_s";
  }
}

TEST(WallMoments, SwitchingAnEffectOffForgetsItsWallHistory) {
  OneGrain g = settled_grain(Surface::floor, kDamping | kTangential | kRolling | kTwisting, 0.5, 0.8, 0.3);
  move_and_step(g, Vec3(kV0, 0, 0), Vec3(0, kV0 / kR, 20), 200);
  ASSERT_NE(vec3(g.w->histories().floor[0].roll).norm(), 0.0);
  ASSERT_NE(g.w->histories().floor[0].twist, 0.0);
  g.w->set_effects(kDamping | kTangential);
  EXPECT_TRUE(vec3(g.w->histories().floor[0].roll).isZero());
  EXPECT_EQ(g.w->histories().floor[0].twist, 0.0);
  EXPECT_FALSE(vec3(g.w->histories().floor[0].shear).isZero()) << "the tangential spring stays";
}

// r* between two equal grains: R* = r/2 ("reduced") or 2 R* = r ("grain").
// The elastic moments grow as (χ r*)² (4x), their limits as χ r* (2x).
struct EqualPair {
  LawConstants law = LawConstants::of(Material{});
  GrainInteraction g;
  PairHistory h;
  ContactResult at(RollingRadius rolling, const Vec3& wi, double ri = kR, double rj = kR) {
    g.rolling_radius = rolling;
    const double m = 2500 * 4.18879 * kR * kR * kR, overlap = 1e-6;
    const Vec3 d(0, 0, ri + rj - overlap);  // n = +z
    // Without the tangential spring: its torque would add to the rolling one.
    return grain_contact<Effects<kRolling | kTwisting>>(law, g, d, ri, rj, m, m, Vec3::Zero(),
                                                                      Vec3::Zero(), wi, Vec3::Zero(), 1e-7, h);
  }
};

TEST(RollingRadius, GrainDoublesRStarForEqualGrains) {
  const Vec3 spin(1.0, 0, 5.0);  // rolling about x, twisting about z
  EqualPair a, b;
  a.g.rolling_shape = b.g.rolling_shape = 0.6;
  a.g.friction = b.g.friction = 0.5;
  const ContactResult ra = a.at(RollingRadius::reduced, spin), rb = b.at(RollingRadius::grain, spin);
  // First step: the springs, 0.25 (χ r*)² k_n δθ_r and 0.5 (χ r*)² k_t δθ_s.
  EXPECT_NEAR(rb.torque.x() / ra.torque.x(), 4.0, 1e-12);
  EXPECT_NEAR(rb.torque.z() / ra.torque.z(), 4.0, 1e-12);
  // At the limits: 0.525 |F_n| χ r* and 0.65 μ |F_n| χ r*.
  ContactResult la, lb;
  for (int k = 0; k < 2000000; ++k) {
    la = a.at(RollingRadius::reduced, spin);
    lb = b.at(RollingRadius::grain, spin);
  }
  const double fn = la.force.z();
  ASSERT_EQ(fn, lb.force.z()) << "r* changes no force";
  EXPECT_NEAR(std::fabs(la.torque.x()), 0.525 * fn * 0.6 * 0.5 * kR, 1e-9 * fn * kR);
  EXPECT_NEAR(std::fabs(lb.torque.x()), 0.525 * fn * 0.6 * kR, 1e-9 * fn * kR);
  EXPECT_NEAR(std::fabs(la.torque.z()), 0.65 * 0.5 * fn * 0.6 * 0.5 * kR, 1e-9 * fn * kR);
  EXPECT_NEAR(std::fabs(lb.torque.z()), 0.65 * 0.5 * fn * 0.6 * kR, 1e-9 * fn * kR);
}

TEST(RollingRadius, GrainIsTheHarmonicMeanOfTwoRadii) {
  // Unequal grains: r* = 2 r_i r_j/(r_i+r_j) against R* = r_i r_j/(r_i+r_j),
  // exactly twice (a product by 2), and the limit follows it.
  const double ri = 0.85e-3, rj = 1.15e-3;
  const ContactMotion<double> red = grain_motion(ContactGeometry<double>{{0, 0, 1}, 1e-6, ri + rj}, {}, {}, {}, ri,
                                                 rj, 1.0, 1.0, RollingRadius::reduced);
  const ContactMotion<double> grn = grain_motion(ContactGeometry<double>{{0, 0, 1}, 1e-6, ri + rj}, {}, {}, {}, ri,
                                                 rj, 1.0, 1.0, RollingRadius::grain);
  EXPECT_EQ(red.r_roll, red.r_eff);
  EXPECT_EQ(grn.r_roll, 2.0 * red.r_eff);
  EXPECT_NEAR(grn.r_roll, 2 * ri * rj / (ri + rj), 1e-18);
  EXPECT_EQ(grn.r_eff, red.r_eff) << "Hertz's R* stays the reduced radius";
  const ContactMotion<double> wall = wall_motion(ContactGeometry<double>{{0, 0, 1}, 1e-6, ri}, ri, 1.0, {}, {});
  EXPECT_EQ(wall.r_roll, ri);
}

}  // namespace
