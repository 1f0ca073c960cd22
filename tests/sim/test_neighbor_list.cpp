// The Verlet lists (engine/neighbor_list.hpp): every pair within reach once,
// under the smaller stable id, histories carried across a rebuild, and the
// same lists whatever the number of threads that build them.
#include <gtest/gtest.h>

#include <random>

#include "engine/neighbor_list.hpp"

namespace {
using namespace malt::sim;

constexpr double kSkin = 0.3e-3;

// Grains of three sizes at random in a periodic 12 mm x 12 mm box, sparse
// enough to place without overlap checks (the lists do not care).
Particles random_grains(std::size_t n, unsigned seed, double side = 12e-3) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> at(0.0, side), up(0.0, 20e-3);
  const double radii[] = {0.85e-3, 1.0e-3, 1.15e-3};
  Particles p;
  for (std::size_t i = 0; i < n; ++i) p.add(Vec3(at(rng), at(rng), up(rng)), radii[i % 3], 2500);
  return p;
}

Domain box(double side = 12e-3) {
  Domain d;
  d.lx = d.ly = side;
  return d;
}

ParticleHistories histories_for(std::size_t n) {
  ParticleHistories h;
  h.floor.assign(n, PairHistory{});
  h.intruder.assign(n, PairHistory{});
  return h;
}

// Lists over p, built once (no reach beyond contact, the test's skin).
NeighborList built_list(Particles& p, ParticleHistories& h) {
  NeighborList list;
  list.configure(0.0, kSkin);
  list.build(p, h, box());
  return list;
}

// Boxes of 4 cells across, and of 2 and 1 (where a periodic neighbour cell
// would be met twice).
TEST(NeighborList, HoldsEveryPairWithinReachOnceUnderTheSmallerId) {
  for (const double side : {12e-3, 6e-3, 3e-3}) {
    Particles p = random_grains(static_cast<std::size_t>(600 * side * side / 144e-6), 3, side);
    ParticleHistories h = histories_for(p.size());
    NeighborList list;
    list.configure(0.0, kSkin);
    const Domain d = box(side);
    list.build(p, h, d, 2);
    std::size_t expected = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
      for (std::size_t j = 0; j < p.size(); ++j) {
        if (p.id[j] <= p.id[i]) continue;
        const double lim = p.r[i] + p.r[j] + kSkin;
        if (d.image(p.x[i] - p.x[j]).squaredNorm() >= lim * lim) continue;
        ++expected;
        bool found = false;
        for (std::uint32_t k = list.begin(i); k < list.end(i); ++k) found = found || list.partner(k) == j;
        EXPECT_TRUE(found) << "box " << side << ": pair of ids " << p.id[i] << " and " << p.id[j];
      }
    EXPECT_GT(expected, p.size() / 4) << "box " << side;  // dense enough to mean something
    EXPECT_EQ(list.entry_count(), expected) << "box " << side;
  }
}

TEST(NeighborList, AnyNumberOfThreadsBuildsTheSameListsAndCarriesTheHistories) {
  Particles p = random_grains(900, 5);
  ParticleHistories h = histories_for(p.size());
  NeighborList first;
  first.configure(0.0, kSkin);
  first.build(p, h, box());
  // A history per entry that names its pair, then a small drift.
  for (std::uint32_t i = 0; i < p.size(); ++i)
    for (std::uint32_t k = first.begin(i); k < first.end(i); ++k) {
      PairHistory h = first.history(k);
      h.shear = {double(p.id[i]), double(p.id[first.partner(k)]), 1.0};
      h.touched = 1;
      first.set_history(k, h);
    }
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> jiggle(-0.05e-3, 0.05e-3);
  for (Vec3& x : p.x) {
    x += Vec3(jiggle(rng), jiggle(rng), jiggle(rng));
    box().wrap(x);
  }

  std::vector<NeighborList> lists;
  std::vector<Particles> sorted;
  for (int threads : {1, 2, 3}) {
    Particles q = p;
    ParticleHistories hq = histories_for(q.size());
    NeighborList list = first;
    list.build(q, hq, box(), threads);
    lists.push_back(list);
    sorted.push_back(q);
  }
  const NeighborList& one = lists[0];
  std::size_t carried = 0;
  for (std::size_t t = 1; t < lists.size(); ++t) {
    ASSERT_EQ(lists[t].offsets(), one.offsets()) << "threads " << t + 1;
    ASSERT_EQ(sorted[t].id, sorted[0].id);
    for (std::uint32_t k = 0; k < one.entry_count(); ++k) {
      ASSERT_EQ(lists[t].partner(k), one.partner(k)) << "entry " << k;
      EXPECT_EQ(lists[t].history(k).shear, lists[0].history(k).shear) << "entry " << k;
    }
  }
  // The histories followed their pairs (by stable ids) through the re-sort.
  for (std::uint32_t i = 0; i < sorted[0].size(); ++i)
    for (std::uint32_t k = one.begin(i); k < one.end(i); ++k) {
      const V3<double> s = lists[0].history(k).shear;
      if (s.z == 0.0) continue;  // a pair new since the first build
      ++carried;
      EXPECT_EQ(s.x, sorted[0].id[i]);
      EXPECT_EQ(s.y, sorted[0].id[one.partner(k)]);
    }
  EXPECT_GT(carried, one.entry_count() / 2);
}


// After a rebuild each list holds the pairs in contact first, then the
// others, each part by the partner's id, and the contact flags followed
// their pairs.
TEST(NeighborList, PutsThePairsInContactFirstEachPartByPartnerId) {
  Particles p = random_grains(900, 11);
  ParticleHistories h = histories_for(p.size());
  NeighborList list = built_list(p, h);
  auto in_contact = [&](std::uint32_t a, std::uint32_t b) { return (p.id[a] + p.id[b]) % 3 == 0; };
  std::size_t marked = 0;
  for (std::uint32_t i = 0; i < p.size(); ++i)
    for (std::uint32_t k = list.begin(i); k < list.end(i); ++k)
      if (in_contact(i, list.partner(k))) {
        list.touched(k) = 1;
        ++marked;
      }
  ASSERT_GT(marked, list.entry_count() / 5);
  // Every grain moves the same (the pairs stay the same), then a rebuild.
  for (Vec3& x : p.x) {
    x += Vec3(0.01e-3, -0.02e-3, 0.0);
    box().wrap(x);
  }
  list.build(p, h, box());
  for (std::uint32_t i = 0; i < p.size(); ++i) {
    bool seen_free = false;
    for (std::uint32_t k = list.begin(i); k < list.end(i); ++k) {
      const bool touched = list.history(k).touched != 0;
      EXPECT_EQ(touched, in_contact(i, list.partner(k))) << "the flag did not follow its pair";
      EXPECT_FALSE(touched && seen_free) << "grain id " << p.id[i] << ": a pair in contact after a free one";
      const bool same_part = k > list.begin(i) && touched == (list.history(k - 1).touched != 0);
      if (same_part) {
        EXPECT_LT(p.id[list.partner(k - 1)], p.id[list.partner(k)]) << "grain id " << p.id[i];
      }
      seen_free = seen_free || !touched;
    }
  }
}


// The force loop forgets an ended contact by clearing only the parts its
// effects use, so switching an effect off must clear that part everywhere.
TEST(NeighborList, ClearsTheHistoryPartsOfEffectsSwitchedOff) {
  Particles p = random_grains(300, 7);
  ParticleHistories h = histories_for(p.size());
  NeighborList list = built_list(p, h);
  ASSERT_GT(list.entry_count(), 0u);
  for (std::uint32_t k = 0; k < list.entry_count(); ++k) {
    PairHistory r;
    r.shear = {1, 2, 3};
    r.roll = {4, 5, 6};
    r.twist = 7;
    r.bonded = 1;
    r.touched = 1;
    list.set_history(k, r);
  }
  list.clear_unused_parts(kDamping | kTangential | kTwisting);
  for (std::uint32_t k = 0; k < list.entry_count(); ++k) {
    const PairHistory r = list.history(k);
    EXPECT_EQ(r.shear, (V3<double>{1, 2, 3})) << "entry " << k;
    EXPECT_EQ(r.roll, V3<double>{}) << "entry " << k;
    EXPECT_EQ(r.twist, 7.0) << "entry " << k;
    EXPECT_EQ(r.bonded, 0) << "entry " << k;
    EXPECT_EQ(r.touched, 1) << "entry " << k;
  }
}

}  // namespace
