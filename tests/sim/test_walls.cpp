// The sand pile's walls (engine/walls.hpp): a grain pressed against the
// cylinder or the saucer feels the Hertz force of a wall contact (Eq. 1's
// law with R* = r, engine/contact_law.hpp) along the wall's normal, and a
// grain beyond the saucer's edge falls past it while one on it stays.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <utility>

#include "engine/contact_kernel.hpp"
#include "engine/world.hpp"

namespace {
using namespace malt::sim;

constexpr double kR = 1e-3;        // grain radius [m]
constexpr double kOverlap = 2e-5;  // [m]

WorldSettings settings(double gravity) {
  WorldSettings s;
  s.domain = Domain{0.06, 0.06};
  s.gravity = gravity;
  s.timestep = 1e-7;
  return s;
}

Walls walls() {
  Walls w;
  w.saucer = {true, 0.03, 0.03, 0.01, 0.02};
  w.cylinder = {true, 0.03, 0.03, 0.01, 0.02, 0.02, 0.0};
  return w;
}

/// Hertz against a wall: 4/3 E* √(r δ) δ (no motion: no dashpot).
double hertz(const WorldSettings& s) {
  const LawConstants law = LawConstants::of(s.material);
  return 4.0 / 3.0 * law.e_star * std::sqrt(kR * kOverlap) * kOverlap;
}

TEST(Walls, AGrainOnTheSaucerFeelsTheHertzForceUpwards) {
  const WorldSettings s = settings(0.0);
  World w(s);
  w.set_walls(walls());
  w.add_particle(Vec3(0.031, 0.03, 0.02 + kR - kOverlap), kR);
  w.rebuild();
  StepError e;
  ASSERT_TRUE(w.step(e)) << e.message();
  const Vec3 f = w.particles().f[0];
  EXPECT_NEAR(f.z(), hertz(s), 1e-3 * hertz(s));
  EXPECT_NEAR(f.x(), 0.0, 1e-9 * hertz(s));
  EXPECT_NEAR(f.y(), 0.0, 1e-9 * hertz(s));
}

TEST(Walls, AGrainAgainstTheCylinderFeelsTheHertzForceTowardsTheAxis) {
  const WorldSettings s = settings(0.0);
  World w(s);
  w.set_walls(walls());
  // Inside, at mid-height, pressed against the wall along +y.
  w.add_particle(Vec3(0.03, 0.03 + 0.01 - kR + kOverlap, 0.03), kR);
  w.rebuild();
  StepError e;
  ASSERT_TRUE(w.step(e)) << e.message();
  const Vec3 f = w.particles().f[0];
  EXPECT_NEAR(f.y(), -hertz(s), 1e-3 * hertz(s));
  EXPECT_NEAR(f.x(), 0.0, 1e-9 * hertz(s));
  EXPECT_NEAR(f.z(), 0.0, 1e-9 * hertz(s));
}

TEST(Walls, AGrainBeyondTheSaucersEdgeFallsAndOneOnItStays) {
  WorldSettings s = settings(9.81);
  s.timestep = 4e-6;
  World w(s);
  Walls walls_only_saucer = walls();
  walls_only_saucer.cylinder.present = false;
  w.set_walls(walls_only_saucer);
  w.add_particle(Vec3(0.03 + 0.01 + 2.0 * kR, 0.03, 0.02 + kR), kR);  // past the edge
  w.add_particle(Vec3(0.03, 0.03, 0.02 + kR), kR);                    // on it
  w.rebuild();
  StepError e;
  double lowest = 1;  // of the grain past the edge (it bounces off the floor: e = 0.9)
  for (int k = 0; k < 25000; ++k) {  // 0.1 s
    ASSERT_TRUE(w.step(e)) << e.message();
    for (std::size_t i = 0; i < w.particles().size(); ++i)
      if (w.particles().id[i] == 0) lowest = std::fmin(lowest, w.particles().x[i].z());
  }
  EXPECT_LT(lowest, 0.005) << "fell past the saucer, to the floor";
  const Particles& p = w.particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.id[i] != 0) {
      EXPECT_NEAR(p.x[i].z(), 0.02 + kR, 0.05 * kR) << "rests on the saucer";
    }
  }
}

}  // namespace

// What holds the pile on the saucer, and what the lift does (issue 14: why
// the first pile ran off). The saucer is a wall_contact() with the walls'
// friction, like the floor: a grain sliding on it decelerates at μ_wall g,
// a grain rolling on it is slowed by Eq. 2's rolling moment (r* = r at a
// wall), and the tangential spring is remembered between steps and follows
// its grain when the neighbour list re-sorts the grains. The cylinder rises
// at lift_speed, and its friction on a grain is Coulomb-bounded: it drags
// up only as hard as μ_wall times the grain's push on it.
namespace {
using namespace malt::sim;

constexpr double kG = 9.81;

/// Soft grains (a large step), only the saucer, effects as the repose scene.
WorldSettings saucer_settings(double mu_gg, double chi) {
  WorldSettings s;
  s.domain = Domain{0.06, 0.06};
  s.material.youngs_modulus = 1e7;
  s.timestep = 2e-6;
  s.gravity = kG;
  s.grains.friction = mu_gg;  // the grains' μ: not the saucer's
  s.grains.rolling_shape = chi;
  return s;
}

Walls saucer_only(double mu_saucer) {
  Walls w = walls();
  w.cylinder.present = false;
  w.friction = 0.9;  // the cylinder's: not used by the saucer
  w.saucer_friction = mu_saucer;
  return w;
}

/// Places grains resting on the saucer (z = 0.02) at the Hertz sink that
/// carries their weight, and steps 10 ms to rest.
std::unique_ptr<World> grains_at_rest_on_saucer(const WorldSettings& s, const Walls& walls,
                                                std::initializer_list<Vec3> xy) {
  auto w = std::make_unique<World>(s);
  w->set_walls(walls);
  const double m = s.material.density * 4.0 / 3.0 * M_PI * kR * kR * kR;
  const double sink = std::pow(m * kG / (4.0 / 3.0 * LawConstants::of(s.material).e_star * std::sqrt(kR)), 2.0 / 3.0);
  for (const Vec3& p : xy) w->add_particle(Vec3(p.x(), p.y(), 0.02 + kR - sink), kR);
  w->rebuild();
  StepError e;
  for (int k = 0; k < 5000; ++k) EXPECT_TRUE(w->step(e)) << e.message();
  for (std::size_t i = 0; i < w->particles().size(); ++i) EXPECT_LT(w->particles().v[i].norm(), 1e-4);
  return w;
}

TEST(Walls, AGrainSlidingOnTheSaucerDeceleratesAtTheWallsFrictionTimesG) {
  const double mu_wall = 0.3, v0 = 0.05;
  const WorldSettings s = saucer_settings(0.8, 0.0);
  auto w = grains_at_rest_on_saucer(s, saucer_only(mu_wall), {Vec3(0.025, 0.03, 0)});
  // Sliding without spin: friction slows it at μ g and spins it up; it
  // slides until v = r ω, at 5/7 v0 after 2 v0 / (7 μ g) = 4.9 ms.
  w->particles().v[0] = Vec3(v0, 0, 0);
  StepError e;
  const int steps = 1500;  // 3 ms: still sliding
  for (int k = 0; k < steps; ++k) ASSERT_TRUE(w->step(e)) << e.message();
  const double t = steps * s.timestep, v = w->particles().v[0].x();
  const double expected = v0 - mu_wall * kG * t;
  EXPECT_NEAR(v, expected, 0.03 * (v0 - expected)) << "slowed at the saucer's μ g, not at μ_gg's or the cylinder's";
  EXPECT_GT(v, w->particles().w[0].y() * kR) << "still sliding";
  // The Mindlin spring ξ (the slip, held at the Coulomb limit; the force
  // -k_t ξ opposes it) is kept from step to step.
  const PairHistory& h = w->histories().saucer[0];
  EXPECT_GT(h.shear.x, 0.0);
  EXPECT_EQ(h.touched, 1);
}

TEST(Walls, TheSaucersTangentialHistoryFollowsItsGrainWhenTheGrainsAreResorted) {
  // Two grains sliding, one along +x, one along +y; then their places are
  // swapped, so that the rebuild sorts them the other way round, and each
  // grain's saucer spring must still point along its own slip.
  const WorldSettings s = saucer_settings(0.8, 0.0);
  auto w = grains_at_rest_on_saucer(s, saucer_only(0.3), {Vec3(0.036, 0.036, 0), Vec3(0.024, 0.024, 0)});
  Particles& p = w->particles();
  for (std::size_t i = 0; i < p.size(); ++i) p.v[i] = p.id[i] == 0 ? Vec3(0.05, 0, 0) : Vec3(0, 0.05, 0);
  StepError e;
  for (int k = 0; k < 200; ++k) ASSERT_TRUE(w->step(e)) << e.message();
  const std::uint32_t first_before = p.id[0];
  std::swap(p.x[0], p.x[1]);
  w->rebuild();
  ASSERT_NE(p.id[0], first_before) << "the test needs a rebuild that swaps the two grains";
  for (int k = 0; k < 200; ++k) ASSERT_TRUE(w->step(e)) << e.message();
  for (std::size_t i = 0; i < p.size(); ++i) {
    const V3<double>& xi = w->histories().saucer[i].shear;
    const double along = p.id[i] == 0 ? xi.x : xi.y, across = p.id[i] == 0 ? xi.y : xi.x;
    EXPECT_GT(along, 0.0) << "grain " << p.id[i];
    EXPECT_NEAR(across, 0.0, 1e-3 * std::fabs(along)) << "grain " << p.id[i];
  }
}

TEST(Walls, AGrainRollingOnTheSaucerIsSlowedByEq2sRollingMoment) {
  // Rolling without slipping: only the rolling moment 0.525 F_n χ r acts
  // (r* = r at a wall), a deceleration of 0.375 χ g (tests/sim/test_wall_moments.cpp);
  // with χ = 0 it keeps rolling.
  const double chi = 0.5, v0 = 0.05;
  for (double x : {0.0, chi}) {
    const WorldSettings s = saucer_settings(0.8, x);
    auto w = grains_at_rest_on_saucer(s, saucer_only(0.3), {Vec3(0.025, 0.03, 0)});
    w->particles().v[0] = Vec3(v0, 0, 0);
    w->particles().w[0] = Vec3(0, v0 / kR, 0);
    StepError e;
    const int steps = 5000;  // 10 ms
    for (int k = 0; k < steps; ++k) ASSERT_TRUE(w->step(e)) << e.message();
    const double v = w->particles().v[0].x(), expected = v0 - 0.375 * x * kG * steps * s.timestep;
    if (x == 0.0) {
      EXPECT_NEAR(v, v0, 1e-3 * v0) << "χ = 0: it keeps rolling";
    } else {
      EXPECT_NEAR(v, expected, 0.05 * (v0 - expected)) << "slowed at 0.375 χ g";
      EXPECT_NE(vec3(w->histories().saucer[0].roll).norm(), 0.0) << "the saucer keeps δθ_r";
    }
  }
}

TEST(Walls, TheCylinderRisesAtTheLiftSpeedAndDragsAGrainOnlyByCoulombFriction) {
  WorldSettings s = settings(0.0);  // no gravity: only the cylinder touches the grain
  s.material.youngs_modulus = 1e7;
  s.timestep = 2e-6;
  Walls walls_only_cylinder = walls();
  walls_only_cylinder.saucer.present = false;
  walls_only_cylinder.friction = 0.3;
  walls_only_cylinder.cylinder.lift_speed = 0.07;
  World w(s);
  w.set_walls(walls_only_cylinder);
  const Vec3 at(0.03, 0.03 + 0.01 - kR + kOverlap, 0.03);  // pressed against the wall along +y
  w.add_particle(at, kR);
  w.rebuild();
  StepError e;
  const double bottom0 = w.walls().cylinder.bottom;
  const int steps = 2000;
  for (int k = 0; k < steps; ++k) {
    // Held in place (a grain in a pile pressed outwards): only the wall's force acts.
    w.particles().x[0] = at;
    w.particles().v[0].setZero();
    w.particles().w[0].setZero();
    ASSERT_TRUE(w.step(e)) << e.message();
    const Vec3 f = w.particles().f[0];
    ASSERT_LT(f.y(), 0.0) << "pushed towards the axis";
    EXPECT_GE(f.z(), 0.0) << "dragged upwards, with the wall";
  }
  EXPECT_NEAR(w.walls().cylinder.bottom - bottom0, steps * s.timestep * 0.07, 1e-12) << "rises at lift_speed";
  // Once the wall slides past the grain: exactly the Coulomb limit (while
  // it sticks, LIGGGHTS' dashpot may add to a spring below the limit).
  const Vec3 f = w.particles().f[0];
  EXPECT_NEAR(f.z() / -f.y(), 0.3, 1e-9) << "μ_wall times the normal force, no more";
}

}  // namespace
