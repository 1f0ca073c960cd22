// Pinned grains (World::pin, the sand pile's glued saucer): a pinned grain
// stays where it was pinned, at rest, under gravity and under a grain
// pressing on it, through list rebuilds; the grains it touches meet it as a
// fixed obstacle.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "engine/world.hpp"

namespace {
using namespace malt::sim;

WorldSettings soft() {
  WorldSettings s;
  s.material.youngs_modulus = 1e6;
  s.material.restitution = 0.5;
  s.timestep = 5e-5;
  return s;
}

/// The index of the grain with this stable id now (rebuilds re-sort them).
std::size_t index_of(const World& w, std::uint32_t id) {
  const Particles& p = w.particles();
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.id[i] == id) return i;
  return p.size();
}

TEST(PinnedGrains, APinnedGrainStaysPutUnderGravity) {
  World w(soft());
  w.add_particle(Vec3(0.02, 0.02, 0.03), 1e-3);  // id 0: pinned in mid-air
  w.add_particle(Vec3(0.01, 0.01, 0.03), 1e-3);  // id 1: free, falls
  w.rebuild();
  w.pin({0});
  ASSERT_EQ(w.pinned(), std::vector<std::uint32_t>{0});
  EXPECT_TRUE(w.is_pinned(0));
  EXPECT_FALSE(w.is_pinned(1));
  const Vec3 at = w.particles().x[index_of(w, 0)];
  StepError err;
  for (int k = 0; k < 1000; ++k) ASSERT_TRUE(w.step(err)) << err.message();
  const Particles& p = w.particles();
  const std::size_t a = index_of(w, 0), b = index_of(w, 1);
  EXPECT_EQ(p.x[a], at);  // bit for bit
  EXPECT_EQ(p.v[a], Vec3::Zero());
  EXPECT_EQ(p.w[a], Vec3::Zero());
  EXPECT_LT(p.x[b].z(), 0.03 - 0.01);  // the free one fell (0.05 s: 12 mm)
}

TEST(PinnedGrains, APinnedGrainHoldsAGrainPressingOnItAndStaysPut) {
  // A grain dropped onto a pinned one, and one pushed into it sideways:
  // the pinned grain does not move; the dropped one comes to rest on top.
  World w(soft());
  w.add_particle(Vec3(0.02, 0.02, 0.01), 1e-3);     // id 0: pinned
  w.add_particle(Vec3(0.02, 0.02, 0.0125), 1e-3);   // id 1: 0.5 mm above it, falls onto it
  w.add_particle(Vec3(0.0175, 0.02, 0.01), 1e-3);   // id 2: beside it, pushed into it
  w.rebuild();
  w.particles().v[index_of(w, 2)] = Vec3(0.2, 0, 0);
  w.pin({0});
  const Vec3 at = w.particles().x[index_of(w, 0)];
  StepError err;
  double pressed = 0;  // largest force the pinned grain felt
  for (int k = 0; k < 4000; ++k) {
    ASSERT_TRUE(w.step(err)) << err.message();
    const std::size_t a = index_of(w, 0);
    ASSERT_EQ(w.particles().x[a], at) << "step " << k;
    pressed = std::fmax(pressed, w.particles().f[a].norm());
  }
  const Particles& p = w.particles();
  const std::size_t a = index_of(w, 0), top = index_of(w, 1);
  EXPECT_EQ(p.v[a], Vec3::Zero());
  EXPECT_EQ(p.w[a], Vec3::Zero());
  EXPECT_GT(pressed, 2 * p.m[a] * 9.81);  // it was pushed (more than its own weight)
  // The dropped grain rests on the pinned one (centres two radii apart,
  // less the small Hertz overlap), not on the floor 10 mm below.
  EXPECT_GT(p.x[top].z(), 0.01 + 1.9e-3);
  EXPECT_LT(p.v[top].norm(), 1e-3);
}

TEST(PinnedGrains, AnEmptySetPinsNothingAndUnpins) {
  World w(soft());
  w.add_particle(Vec3(0.02, 0.02, 0.03), 1e-3);
  w.rebuild();
  w.pin({0});
  w.pin({});
  EXPECT_TRUE(w.pinned().empty());
  EXPECT_FALSE(w.is_pinned(0));
  StepError err;
  for (int k = 0; k < 100; ++k) ASSERT_TRUE(w.step(err)) << err.message();
  EXPECT_LT(w.particles().x[0].z(), 0.03);
}

// Two pinned grains' pair moves nothing: it leaves the lists at the next
// rebuild (what freezing a far field saves); a grain let go has its pairs
// back at once.
TEST(PinnedGrains, APairOfTwoPinnedGrainsLeavesTheListsAndComesBackWhenReleased) {
  WorldSettings s = soft();
  s.gravity = 0;
  World w(s);
  w.add_particle(Vec3(0.02, 0.02, 0.02), 1e-3);
  w.add_particle(Vec3(0.02199, 0.02, 0.02), 1e-3);  // touching
  w.rebuild();
  ASSERT_EQ(w.neighbors().entry_count(), 1U);
  w.pin({0, 1});
  EXPECT_EQ(w.neighbors().entry_count(), 1U);  // until the next rebuild
  w.rebuild();
  EXPECT_EQ(w.neighbors().entry_count(), 0U);
  w.pin({0});  // grain 1 let go
  EXPECT_EQ(w.neighbors().entry_count(), 1U);
  StepError err;
  for (int k = 0; k < 10; ++k) ASSERT_TRUE(w.step(err)) << err.message();
  EXPECT_GT(w.particles().x[index_of(w, 1)].x(), 0.02199);  // pushed off the pinned one
  EXPECT_EQ(w.particles().x[index_of(w, 0)].x(), 0.02);
}

}  // namespace
