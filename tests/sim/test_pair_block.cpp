// The block kernel (engine/pair_block.hpp) runs the contact law of
// grain_contact() lane by lane, its choices made without branches: for every
// effect combination it must give the same bits on random touching
// pairs, sliding and sticking, limited and not, with either r* of Eq. 2
// (RollingRadius), including the histories it hands back.
#include <gtest/gtest.h>

#include <random>
#include <utility>

#include "engine/contact_kernel.hpp"
#include "engine/pair_block.hpp"

namespace {
using namespace malt::sim;

struct RandomPair {
  Vec3 d, vi, vj, wi, wj;
  double ri, rj, mi, mj;
  PairHistory h;
};

RandomPair random_pair(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), radius(0.85e-3, 1.15e-3), overlap(1e-8, 2e-5);
  RandomPair p;
  p.ri = radius(rng);
  p.rj = radius(rng);
  p.mi = 2500 * 4.18879 * p.ri * p.ri * p.ri;
  p.mj = 2500 * 4.18879 * p.rj * p.rj * p.rj;
  const Vec3 dir = Vec3(u(rng), u(rng), u(rng)).normalized();
  p.d = dir * (p.ri + p.rj - overlap(rng));
  p.vi = 0.05 * Vec3(u(rng), u(rng), u(rng));
  p.vj = 0.05 * Vec3(u(rng), u(rng), u(rng));
  p.wi = 50 * Vec3(u(rng), u(rng), u(rng));
  p.wj = 50 * Vec3(u(rng), u(rng), u(rng));
  // Histories from nothing to well past the limits (sliding and limited cases).
  const double scale = std::pow(10.0, -9 + 4 * (u(rng) + 1) / 2);
  p.h.shear = v3(scale * Vec3(u(rng), u(rng), u(rng)));
  p.h.roll = v3(1e3 * scale * Vec3(u(rng), u(rng), u(rng)));
  p.h.twist = 1e3 * scale * u(rng);
  p.h.touched = 1;
  return p;
}

template <std::uint32_t Mask>
void same_bits_as_grain_contact() {
  using E = Effects<Mask>;
  std::mt19937_64 rng(Mask + 1);
  Material mat;
  LawConstants law = LawConstants::of(mat);
  if (!E::damping) law.set_damping(0.0);
  GrainInteraction g;
  g.friction = 0.5;
  g.rolling_shape = 0.6;
  g.cohesion = 300.0;  // Eq. 3 (read by the cohesive combinations only)
  const double dt = 4e-6;
  int sliding = 0;
  for (int round = 0; round < 20; ++round) {
    // Both choices of r* of Eq. 2 between grains ([grains] rolling_radius).
    g.rolling_radius = round % 2 == 0 ? RollingRadius::reduced : RollingRadius::grain;
    std::vector<RandomPair> pairs;
    PairBlock b;
    b.count = 0;
    for (std::uint32_t q = 0; q < PairBlock::kCapacity - (round % 7); ++q) {  // full and partial blocks
      RandomPair p = random_pair(rng);
      b.set_history<E>(b.add(q, 0, 1, kNoSlot, p.d, p.d.squaredNorm(), p.vi, p.vj, p.wi, p.wj, p.ri, p.rj, p.mi, p.mj),
                       p.h);
      pairs.push_back(p);
    }
    evaluate_block<E>(b, law, g, dt);
    for (std::uint32_t q = 0; q < b.count; ++q) {
      RandomPair& p = pairs[q];
      const Vec3 before = vec3(p.h.shear);
      const ContactResult c =
          grain_contact<E>(law, g, p.d, p.ri, p.rj, p.mi, p.mj, p.vi, p.vj, p.wi, p.wj, dt, p.h);
      ASSERT_TRUE(c.active);
      // Bit for bit (a signed zero may differ: 0 + (-0) is +0 in the kernel's sums).
      EXPECT_EQ(b.force.x[q] + 0.0, c.force.x() + 0.0) << "mask " << Mask << " pair " << q;
      EXPECT_EQ(b.force.y[q] + 0.0, c.force.y() + 0.0);
      EXPECT_EQ(b.force.z[q] + 0.0, c.force.z() + 0.0);
      EXPECT_EQ(b.torque.x[q] + 0.0, c.torque.x() + 0.0);
      EXPECT_EQ(b.torque.y[q] + 0.0, c.torque.y() + 0.0);
      EXPECT_EQ(b.torque.z[q] + 0.0, c.torque.z() + 0.0);
      EXPECT_EQ(b.torque_partner.x[q] + 0.0, c.torque_partner.x() + 0.0);
      EXPECT_EQ(b.torque_partner.y[q] + 0.0, c.torque_partner.y() + 0.0);
      EXPECT_EQ(b.torque_partner.z[q] + 0.0, c.torque_partner.z() + 0.0);
      EXPECT_EQ(b.overlap.v[q], c.overlap);
      const PairHistory out = b.history_of<E>(q);  // the parts E uses
      if constexpr (E::tangential) {
        EXPECT_EQ(out.shear, p.h.shear) << "mask " << Mask << " pair " << q;
        const Vec3 after = vec3(p.h.shear);
        if ((after - before).norm() > 0 && after.norm() < before.norm()) ++sliding;
      }
      if constexpr (E::rolling) {
        EXPECT_EQ(out.roll, p.h.roll);
      }
      if constexpr (E::twisting) {
        EXPECT_EQ(out.twist, p.h.twist);
      }
    }
  }
  if constexpr (E::tangential) {
    EXPECT_GT(sliding, 0) << "the random pairs must include sliding contacts";
  }
}

template <std::size_t... M>
void all_masks(std::index_sequence<M...>) {
  (same_bits_as_grain_contact<static_cast<std::uint32_t>(M)>(), ...);
}

// Every combination, cohesion's too: the block holds the touching pairs of
// a cohesive bed (its tail pairs are evaluated by grain_contact() itself).
TEST(PairBlock, GivesTheSameBitsAsGrainContactForEveryEffectCombination) {
  all_masks(std::make_index_sequence<std::size_t{kAllEffects} + 1>{});
}

}  // namespace
