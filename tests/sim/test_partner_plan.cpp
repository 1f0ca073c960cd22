// The plan that lets threads share the half lists without atomics
// (engine/partner_plan.hpp): chunks cover every grain once with about the
// same work, exactly the partners fed by several chunks are shared, and
// their slots are numbered in entry order.
#include <gtest/gtest.h>

#include <set>

#include "engine/world.hpp"

namespace {
using namespace malt::sim;

// A loose cubic lattice: every grain has neighbours in the lists.
World lattice(int side) {
  WorldSettings s;
  s.domain.lx = s.domain.ly = side * 2.1e-3;
  World w(s);
  for (int z = 0; z < side; ++z)
    for (int y = 0; y < side; ++y)
      for (int x = 0; x < side; ++x) w.add_particle(Vec3((x + 0.5) * 2.1e-3, (y + 0.5) * 2.1e-3, (z + 0.6) * 2.1e-3), 1e-3);
  w.rebuild();
  return w;
}

TEST(PartnerPlan, OneThreadSharesNothing) {
  const World w = lattice(6);
  PartnerPlan plan;
  plan.prepare(w.neighbors(), w.particles().size(), 1);
  EXPECT_EQ(plan.chunk_begin(0), 0U);
  EXPECT_EQ(plan.chunk_end(0), w.particles().size());
  EXPECT_EQ(plan.shared_count(), 0U);
  EXPECT_EQ(plan.slot_count(), 0U);
}

TEST(PartnerPlan, ExactlyThePartnersOfSeveralChunksAreSharedWithSlotsInEntryOrder) {
  const World w = lattice(6);
  const NeighborList& list = w.neighbors();
  const std::size_t n = w.particles().size();
  ASSERT_GT(list.entry_count(), n);
  for (int threads : {2, 3, 5}) {
    PartnerPlan plan;
    plan.prepare(list, n, threads);
    // Chunks: contiguous, covering all grains, each with about entries/threads.
    EXPECT_EQ(plan.chunk_begin(0), 0U);
    EXPECT_EQ(plan.chunk_end(threads - 1), n);
    std::vector<int> chunk_of(n, -1);
    for (int t = 0; t < threads; ++t) {
      if (t > 0) {
        EXPECT_EQ(plan.chunk_begin(t), plan.chunk_end(t - 1));
      }
      for (std::uint32_t i = plan.chunk_begin(t); i < plan.chunk_end(t); ++i) chunk_of[i] = t;
      const double work = list.end(plan.chunk_end(t) - 1) - list.begin(plan.chunk_begin(t));
      EXPECT_NEAR(work, static_cast<double>(list.entry_count()) / threads, 0.2 * list.entry_count() / threads);
    }
    // Shared = fed by more than one chunk; slots follow entry order.
    std::vector<std::set<int>> feeders(n);
    std::vector<std::uint32_t> expected_slot(list.entry_count(), 0);
    std::uint32_t next = 0;
    for (std::uint32_t i = 0; i < n; ++i)
      for (std::uint32_t k = list.begin(i); k < list.end(i); ++k) feeders[list.partner(k)].insert(chunk_of[i]);
    for (int t = 0; t < threads; ++t) {
      EXPECT_EQ(plan.slot_begin(t), next);
      for (std::uint32_t i = plan.chunk_begin(t); i < plan.chunk_end(t); ++i)
        for (std::uint32_t k = list.begin(i); k < list.end(i); ++k)
          if (feeders[list.partner(k)].size() > 1) expected_slot[k] = next++;
    }
    EXPECT_EQ(plan.slot_count(), next);
    std::size_t s = 0;
    for (std::uint32_t j = 0; j < n; ++j) {
      EXPECT_EQ(plan.shared(j), feeders[j].size() > 1) << "grain " << j;
      if (!plan.shared(j)) continue;
      ASSERT_LT(s, plan.shared_count());
      EXPECT_EQ(plan.shared_grain(s), j);
      std::uint32_t q = plan.slots_begin(s);
      for (std::uint32_t in = list.incoming_begin(j); in < list.incoming_end(j); ++in, ++q)
        EXPECT_EQ(plan.slot(q), expected_slot[list.incoming(in)]);
      EXPECT_EQ(q, plan.slots_end(s));
      ++s;
    }
    EXPECT_EQ(s, plan.shared_count());
    EXPECT_GT(plan.shared_count(), 0U) << threads << " threads on a connected lattice";
  }
}

TEST(PartnerPlan, ARebuiltListKeepsTheBalancedChunksAndPlansItsSlotsAnew) {
  World w = lattice(6);
  const std::size_t n = w.particles().size();
  PartnerPlan plan;
  ASSERT_TRUE(plan.prepare(w.neighbors(), n, 2));
  const std::uint32_t even = plan.chunk_end(0);
  plan.rebalance(w.neighbors(), n, {1.0, 3.0});  // the second chunk took three times longer
  const std::uint32_t balanced = plan.chunk_end(0);
  EXPECT_GT(balanced, even);
  w.rebuild();
  EXPECT_TRUE(plan.prepare(w.neighbors(), n, 2));  // a new list: planned again
  EXPECT_EQ(plan.chunk_end(0), balanced);
  EXPECT_FALSE(plan.prepare(w.neighbors(), n, 2));  // the same list: nothing to do
  // The slots match the kept chunks: shared = fed from both sides.
  const NeighborList& list = w.neighbors();
  std::vector<std::set<int>> feeders(n);
  for (std::uint32_t i = 0; i < n; ++i)
    for (std::uint32_t k = list.begin(i); k < list.end(i); ++k) feeders[list.partner(k)].insert(i < balanced ? 0 : 1);
  for (std::uint32_t j = 0; j < n; ++j) EXPECT_EQ(plan.shared(j), feeders[j].size() > 1) << "grain " << j;
  // Another thread count starts again from chunks of equal entries.
  ASSERT_TRUE(plan.prepare(w.neighbors(), n, 3));
  EXPECT_EQ(plan.chunk_end(2), n);
}

}  // namespace
