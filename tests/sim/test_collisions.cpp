// Whole-engine checks on a few grains: a head-on collision gives the set
// restitution coefficient and the Hertz contact time; without damping energy
// is conserved; the box is periodic in x and y.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/world.hpp"

namespace {
using namespace malt::sim;

WorldSettings quiet_box(std::uint32_t effects, double dt = 2e-8) {
  WorldSettings s;
  s.domain = Domain{0.05, 0.05};
  s.effects = effects;
  s.timestep = dt;
  s.gravity = 0.0;
  return s;
}

struct Collision {
  double restitution;
  double contact_time;
};

// Two equal spheres, head on along x, far above the floor.
Collision collide(std::uint32_t effects, double speed, double e) {
  WorldSettings s = quiet_box(effects);
  s.material.restitution = e;
  World w(s);
  const double r = 1e-3;
  w.add_particle(Vec3(0.02, 0.025, 0.025), r);
  w.add_particle(Vec3(0.02 + 2 * r + 1e-6, 0.025, 0.025), r);
  w.rebuild();
  Particles& p = w.particles();
  const int a = p.id[0] == 0 ? 0 : 1, b = 1 - a;
  p.v[a] = Vec3(speed, 0, 0);
  p.v[b] = Vec3(-speed, 0, 0);
  StepError err;
  double t_start = -1, t_end = -1;
  for (int k = 0; k < 200000; ++k) {
    EXPECT_TRUE(w.step(err)) << err.message();
    const bool touching = (p.x[b] - p.x[a]).norm() < 2 * r;
    if (touching && t_start < 0) t_start = w.time();
    if (!touching && t_start >= 0) {
      t_end = w.time();
      break;
    }
  }
  const double v_after = (p.v[b] - p.v[a]).x();
  return Collision{v_after / (2 * speed), t_end - t_start};
}

TEST(Collisions, HeadOnCollisionGivesTheSetRestitution) {
  for (double e : {0.5, 0.9}) {
    const Collision c = collide(kDamping, 0.1, e);
    // LIGGGHTS's Hertz damping gives a speed-independent restitution close
    // to the set one (its β is that of the linear spring-dashpot).
    EXPECT_NEAR(c.restitution, e, 0.03 * e) << "e = " << e;
  }
}

TEST(Collisions, RestitutionDoesNotDependOnTheImpactSpeed) {
  const double slow = collide(kDamping, 0.02, 0.9).restitution, fast = collide(kDamping, 0.5, 0.9).restitution;
  EXPECT_NEAR(slow, fast, 1e-3);
}

TEST(Collisions, WithoutDampingTheContactTimeIsHertzs) {
  const double speed = 0.1;
  const Collision c = collide(0, speed, 0.9);
  EXPECT_NEAR(c.restitution, 1.0, 1e-4);
  // t_c = 2.868 (m*² / (R* E*² v_rel))^{1/5}
  const Material m;
  const LawConstants law = LawConstants::of(m);
  const double r = 1e-3, mass = m.density * 4.0 / 3.0 * M_PI * r * r * r;
  const double m_eff = mass / 2, r_eff = r / 2, v = 2 * speed;
  const double tc = 2.868 * std::pow(m_eff * m_eff / (r_eff * law.e_star * law.e_star * v), 0.2);
  EXPECT_NEAR(c.contact_time, tc, 0.01 * tc);
}

TEST(Collisions, EnergyIsConservedWithoutDampingOrFriction) {
  WorldSettings s = quiet_box(0, 2e-7);
  s.gravity = 9.81;
  World w(s);
  // A loose cloud of grains falling onto the floor and onto each other.
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      for (int k = 0; k < 4; ++k)
        w.add_particle(Vec3(0.004 + 0.0075 * i + 0.0003 * k, 0.004 + 0.0075 * j, 0.0015 + 0.0024 * k),
                       (k % 2 ? 1.0e-3 : 1.15e-3));
  w.rebuild();
  auto total = [&] { return w.kinetic_energy() + w.potential_energy() + w.elastic_energy(); };
  const double e0 = total();
  StepError err;
  double max_drift = 0;
  for (int step = 0; step < 40000; ++step) {
    ASSERT_TRUE(w.step(err)) << err.message();
    if (step % 1000 == 0) max_drift = std::fmax(max_drift, std::fabs(total() - e0));
  }
  EXPECT_LT(max_drift, 1e-4 * e0);
  EXPECT_GT(w.kinetic_energy(), 0.0);
}

TEST(Collisions, TheBoxIsPeriodicInXAndY) {
  WorldSettings s = quiet_box(kDamping, 1e-7);
  World w(s);
  const double r = 1e-3;
  // Across the x boundary, overlapping by 0.1 mm through the wrap.
  w.add_particle(Vec3(0.0005, 0.025, 0.02), r);
  w.add_particle(Vec3(0.05 - 0.0014, 0.025, 0.02), r);
  // One moving out through +y.
  w.add_particle(Vec3(0.01, 0.05 - 5e-8, 0.03), r);
  w.rebuild();
  Particles& p = w.particles();
  for (std::size_t i = 0; i < 3; ++i)
    if (p.id[i] == 2) p.v[i] = Vec3(0, 1.0, 0);
  StepError err;
  ASSERT_TRUE(w.step(err)) << err.message();
  for (std::size_t i = 0; i < 3; ++i) {
    if (p.id[i] == 0) {
      EXPECT_GT(p.f[i].x(), 0.0);  // pushed away from its image neighbour, towards +x
    }
    if (p.id[i] == 1) {
      EXPECT_LT(p.f[i].x(), 0.0);
    }
    if (p.id[i] == 2) {
      EXPECT_GE(p.x[i].y(), 0.0);
      EXPECT_LT(p.x[i].y(), 0.001);  // wrapped to the start of the box
    }
  }
}

}  // namespace
