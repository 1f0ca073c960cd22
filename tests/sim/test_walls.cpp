// The sand pile's walls (engine/walls.hpp): a grain pressed against the
// cylinder or the saucer feels the Hertz force of a wall contact (Eq. 1's
// law with R* = r, engine/contact_law.hpp) along the wall's normal, and a
// grain beyond the saucer's edge falls past it while one on it stays.
#include <gtest/gtest.h>

#include <cmath>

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
