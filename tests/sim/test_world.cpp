// Engine set-up and failure paths: the Rayleigh-time check, blow-up
// detection naming the particle and the contact, and only the chosen effects
// acting.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "engine/world.hpp"

namespace {
using namespace malt::sim;

TEST(World, TimestepAboveTheRayleighLimitIsRejectedWithTheNumbers) {
  WorldSettings s;
  s.timestep = 1e-4;
  const std::string why = World::check(s, 0.85e-3);
  EXPECT_NE(why.find("timestep"), std::string::npos) << why;
  EXPECT_NE(why.find("Rayleigh"), std::string::npos) << why;
  s.timestep = 4e-6;  // the paper's step for its grains
  EXPECT_EQ(World::check(s, 0.85e-3), "");
}

TEST(World, BadParametersAreNamed) {
  WorldSettings s;
  s.material.restitution = 0;
  EXPECT_NE(World::check(s, 1e-3).find("restitution"), std::string::npos);
  s = WorldSettings{};
  s.grains.cohesion = 100;
  s.grains.friction = 0;
  EXPECT_NE(World::check(s, 1e-3).find("friction"), std::string::npos);
}

TEST(World, OverlapBlowUpIsDetectedInTheStepThatCausesItNamingTheContact) {
  WorldSettings s;
  s.gravity = 0;
  s.timestep = 1e-7;
  World w(s);
  w.add_particle(Vec3(0.02, 0.02, 0.02), 1e-3);
  w.add_particle(Vec3(0.0215, 0.02, 0.02), 1e-3);  // 0.5 mm overlap: half a radius
  w.rebuild();
  StepError err;
  EXPECT_FALSE(w.step(err));
  EXPECT_TRUE(err.failed);
  EXPECT_EQ(err.step, 1);
  EXPECT_EQ(err.particle, 0U);
  EXPECT_EQ(err.partner, "particle 1");
  EXPECT_NE(err.cause.find("overlap"), std::string::npos);
  // How the pair moved, to tell a step too large from grains too soft.
  EXPECT_NE(err.detail.find("overlap 0.5 of the smaller radius"), std::string::npos) << err.detail;
  EXPECT_NE(err.detail.find("closing at"), std::string::npos) << err.detail;
  EXPECT_NE(err.message().find(err.detail), std::string::npos);
}

TEST(World, NonFiniteStateIsDetected) {
  WorldSettings s;
  World w(s);
  w.add_particle(Vec3(0.02, 0.02, 0.02), 1e-3);
  w.rebuild();
  w.particles().v[0] = Vec3(std::nan(""), 0, 0);
  StepError err;
  EXPECT_FALSE(w.step(err));
  EXPECT_NE(err.cause.find("non-finite"), std::string::npos) << err.message();
}

// The force pass makes the next step's half-step velocities; a velocity
// set by hand between steps must still be the one the next step uses.
TEST(World, AVelocitySetByHandBetweenStepsIsTheOneTheNextStepUses) {
  WorldSettings s;
  s.timestep = 1e-6;
  World w(s);
  w.add_particle(Vec3(0.02, 0.02, 0.02), 1e-3);  // free flight, far above the floor
  w.rebuild();
  StepError err;
  for (int k = 0; k < 3; ++k) ASSERT_TRUE(w.step(err));
  w.particles().v[0] = Vec3(0.5, 0, 0);
  const double x0 = w.particles().x[0].x();
  ASSERT_TRUE(w.step(err));
  EXPECT_NEAR(w.particles().x[0].x() - x0, 0.5 * s.timestep, 1e-15);
  EXPECT_DOUBLE_EQ(w.particles().v[0].x(), 0.5);  // no force along x
  // Its z velocity was set to 0 as well: one step of free fall since.
  EXPECT_NEAR(w.particles().v[0].z(), -s.gravity * s.timestep, 1e-15);
}

// A rebuild by hand re-sorts the particles; the next step must find the
// half-step velocities of each particle, not those of the one that was at
// its index before.
TEST(World, ARebuildByHandKeepsEachParticlesVelocity) {
  auto flying = [] {
    WorldSettings s;
    s.timestep = 1e-6;
    s.gravity = 0;
    s.skin_fraction = 2.0;  // few rebuilds on their own: the one by hand finds grains in new cells
    auto w = std::make_unique<World>(s);
    for (int k = 0; k < 60; ++k)
      w->add_particle(Vec3(0.002 + 0.0017 * (k % 12), 0.003 + 0.0031 * (k / 12), 0.01 + 0.0007 * (k % 5)), 0.4e-3);
    w->rebuild();
    Particles& p = w->particles();
    for (std::size_t i = 0; i < p.size(); ++i) p.v[i] = Vec3(0.7 * std::sin(1.0 + p.id[i]), 0.9 * std::cos(p.id[i]), 0);
    return w;
  };
  std::unique_ptr<World> a = flying(), b = flying();
  StepError err;
  for (int k = 0; k < 3000; ++k) ASSERT_TRUE(a->step(err) && b->step(err));
  const std::vector<std::uint32_t> before = static_cast<const World&>(*a).particles().id;
  a->rebuild();
  b->particles();  // b also takes its velocities from the particles again
  b->rebuild();
  ASSERT_NE(static_cast<const World&>(*a).particles().id, before) << "the rebuild should re-sort the grains";
  for (int k = 0; k < 10; ++k) ASSERT_TRUE(a->step(err) && b->step(err));
  EXPECT_EQ(static_cast<const World&>(*a).particles().x, static_cast<const World&>(*b).particles().x);
  // And against the velocities: each grain moved along its own.
  const Particles& p = static_cast<const World&>(*a).particles();
  for (std::size_t i = 0; i < p.size(); ++i)
    EXPECT_NEAR(p.v[i].x(), 0.7 * std::sin(1.0 + p.id[i]), 1e-9) << "grain id " << p.id[i];
}

TEST(World, CohesionActsOnlyWhenTheSceneAsksForIt) {
  for (std::uint32_t mask : {std::uint32_t{0}, std::uint32_t{kCohesion}}) {
    WorldSettings s;
    s.gravity = 0;
    s.timestep = 1e-7;
    s.effects = mask;
    s.grains.cohesion = 1000;
    s.grains.friction = 1.0;
    World w(s);
    w.add_particle(Vec3(0.02, 0.02, 0.02), 1e-3);
    w.add_particle(Vec3(0.02 + 2e-3 - 1e-9, 0.02, 0.02), 1e-3);  // barely touching
    w.rebuild();
    StepError err;
    ASSERT_TRUE(w.step(err));
    const Particles& p = w.particles();
    const std::size_t left = p.id[0] == 0 ? 0 : 1;
    if (mask & kCohesion) {
      EXPECT_GT(p.f[left].x(), 0.0) << "cohesion pulls the left grain towards the right one";
    } else {
      EXPECT_LT(p.f[left].x(), 0.0) << "plain Hertz pushes it away";
    }
  }
}

TEST(World, GrainsRestingOnTheFloorCarryTheirWeight) {
  WorldSettings s;
  s.timestep = 2e-6;
  s.effects = kDamping | kTangential;
  World w(s);
  for (int i = 0; i < 10; ++i) w.add_particle(Vec3(0.002 + 0.0035 * i, 0.02, 0.00101), 1e-3);
  w.rebuild();
  StepError err;
  for (int k = 0; k < 20000; ++k) ASSERT_TRUE(w.step(err)) << err.message();
  EXPECT_LT(w.kinetic_energy(), 1e-12);
  for (std::size_t i = 0; i < 10; ++i) {
    EXPECT_NEAR(w.particles().x[i].z(), 1e-3, 2e-6);  // resting, a few µm of Hertz overlap
    EXPECT_NEAR(w.particles().f[i].z(), 0.0, 1e-3 * w.particles().m[i] * 9.81);
  }
}

TEST(World, EffectListNamesTheEffects) {
  EXPECT_EQ(effect_list(0), "hertz");
  EXPECT_EQ(effect_list(kDamping | kCohesion), "hertz,damping,cohesion");
}

}  // namespace
