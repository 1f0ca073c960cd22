// Engine set-up and failure paths: the Rayleigh-time check, blow-up
// detection naming the particle and the contact, and only the chosen effects
// acting.
#include <gtest/gtest.h>

#include <cmath>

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
