// Grain pairs in contact, evaluated a block at a time: the force loop's host
// of the contact law.
//
// The force loop first finds which neighbour entries touch (a branch per
// entry) and collects those into a block; the block is then evaluated in one
// loop without branches, pair after pair independent of each other, so the
// processor overlaps the square roots and divisions of many contacts (and
// the compiler may use vector instructions). Each pass of that loop loads
// one pair's lanes into locals, runs contact_law() (contact_kernel.hpp), the
// same composition of the same effects as grain_contact(), with its choices
// made per lane (Eval::kLanes), and stores the results back. With cohesion,
// the pairs of Eq. 3's tail (apart, within reach: a force along n and
// nothing else) take their places in the block too, each evaluated by
// grain_contact() as it is added, so that every pair is handed out in entry
// order wherever a block ends (the same bits for any number of threads).
#pragma once
#include <cmath>
#include <cstdint>
#include <type_traits>

#include "engine/contact_kernel.hpp"
#include "engine/contact_law.hpp"
#include "engine/effects.hpp"
#include "engine/history.hpp"
#include "engine/lane_math.hpp"
#include "engine/particles.hpp"

namespace malt::sim {

/// No slot: the partner's share is added to it directly (partner_plan.hpp).
constexpr std::uint32_t kNoSlot = 0xffffffffU;

/// Whether a block of E holds tail pairs of Eq. 3 (apart, within reach):
/// each one's result is made by grain_contact() when it is added, and the
/// block only hands it out, in its place among the touching pairs.
template <class E>
constexpr bool kBlockHasTails = E::cohesion;

/// The number type of a block's lanes and of the law it runs (the build's
/// MALT_SIM_BLOCK_REAL, sim/CMakeLists.txt): double, or float to measure
/// what single precision buys (docs/sim-performance.md). Positions stay
/// double either way: the force loop forms d = x_i - x_j and v_i - v_j in
/// double and the block rounds them.
#ifndef MALT_SIM_BLOCK_REAL
#define MALT_SIM_BLOCK_REAL double
#endif
using BlockReal = MALT_SIM_BLOCK_REAL;

/// One lane per pair of a block, for a value of type V (a number or a flag).
template <class V, std::uint32_t N>
struct Lanes {
  V v[N];
  MALT_SIM_INLINE V get(std::uint32_t q) const { return v[q]; }
  MALT_SIM_INLINE void set(std::uint32_t q, V a) { v[q] = a; }
};
template <class S, std::uint32_t N>
struct Lanes<V3<S>, N> {
  S x[N], y[N], z[N];
  MALT_SIM_INLINE V3<S> get(std::uint32_t q) const { return {x[q], y[q], z[q]}; }
  MALT_SIM_INLINE void set(std::uint32_t q, const V3<S>& a) {
    x[q] = a.x;
    y[q] = a.y;
    z[q] = a.z;
  }
  MALT_SIM_INLINE void set(std::uint32_t q, const Vec3& a) {
    x[q] = static_cast<S>(a.x());
    y[q] = static_cast<S>(a.y());
    z[q] = static_cast<S>(a.z());
  }
};

/// Part P's value as a block holds it.
template <class P>
using InBlockValue = typename ValueIn<typename P::Value, BlockReal>::type;
/// A contact's history as the block's law reads and writes it.
using BlockHistory = PairHistoryOf<BlockReal>;

/// The history parts a block holds: those of every effect but cohesion's
/// bond flag (every touching pair bonds: the force loop sets it) and the
/// contact's own flag (the force loop keeps it).
template <class P>
struct InBlock : std::bool_constant<(P::owner & ~std::uint32_t{kCohesion}) != 0> {};
using BlockParts = FilterParts<InBlock, HistoryParts>::type;

/// Calls f(P{}) for each part that the effects E use and the block holds.
template <class E, class F>
MALT_SIM_INLINE void each_block_part_of(F&& f) {
  each_part_of<E>([&](auto part) {
    if constexpr (InBlock<decltype(part)>::value) f(part);
  });
}

struct PairBlock {
  static constexpr std::uint32_t kCapacity = 64;  ///< small enough to stay in the L1 cache
  template <class V>
  using Lane = Lanes<V, kCapacity>;
  template <class Part>
  struct PartLanes : Lane<InBlockValue<Part>> {};

  std::uint32_t count{0};
  // Inputs, copied in when a pair is added so that the evaluation reads
  // contiguous arrays only (no gathers: vectorisable on any x86-64): entry,
  // grain, partner, the partner's slot (or kNoSlot), d = x_i - x_j (minimum
  // image) and |d|², v_i - v_j, ω_i, ω_j, radii, masses, and the history
  // parts (updated in place by evaluate_block, handed back by the caller).
  // Each array is a whole number of cache lines and the first starts one,
  // so every array does (vector loads never straddle two lines).
  alignas(64) std::uint32_t k[kCapacity];
  std::uint32_t i[kCapacity], j[kCapacity], slot[kCapacity];
  Lane<V3<BlockReal>> d;
  Lane<BlockReal> dist2;
  Lane<V3<BlockReal>> dv, wi, wj;
  Lane<BlockReal> ri, rj, mi, mj;
  PerPart<PartLanes, BlockParts> history;
  // Results: force on i (the partner gets -force), torques on i and on the partner, overlap δ.
  Lane<V3<BlockReal>> force, torque, torque_partner;
  Lane<BlockReal> overlap;
  // Tail pairs of Eq. 3 (kBlockHasTails): 1 where pair q is one, and its
  // force (a tail pair has no torques: contact_law returns before them).
  // The law still runs on its lanes, and its result is not used.
  Lane<std::uint16_t> tail;
  Lane<V3<BlockReal>> tail_force;
  static_assert(kCapacity * sizeof(std::uint16_t) % 64 == 0, "arrays of whole cache lines");

  bool full() const { return count == kCapacity; }

  /// Appends pair (i, j) of entry k: d = x_i - x_j (minimum image), d2 =
  /// |d|²; its history goes in with load_history() or set_history(). Returns
  /// the pair's place q.
  MALT_SIM_INLINE std::uint32_t add(std::uint32_t entry, std::uint32_t grain, std::uint32_t partner,
                                    std::uint32_t partner_slot, const Vec3& dx, double d2, const Vec3& vi,
                                    const Vec3& vj, const Vec3& w_i, const Vec3& w_j, double r_i, double r_j,
                                    double m_i, double m_j) {
    const std::uint32_t q = count++;
    k[q] = entry;
    i[q] = grain;
    j[q] = partner;
    slot[q] = partner_slot;
    d.set(q, dx);
    dist2.set(q, static_cast<BlockReal>(d2));
    dv.set(q, Vec3(vi - vj));
    wi.set(q, w_i);
    wj.set(q, w_j);
    ri.set(q, static_cast<BlockReal>(r_i));
    rj.set(q, static_cast<BlockReal>(r_j));
    mi.set(q, static_cast<BlockReal>(m_i));
    mj.set(q, static_cast<BlockReal>(m_j));
    tail.set(q, 0);
    return q;
  }
  /// Marks pair q a tail pair whose force on i is `f` (kBlockHasTails).
  MALT_SIM_INLINE void set_tail(std::uint32_t q, const Vec3& f) {
    tail.set(q, 1);
    tail_force.set(q, f);
  }
  /// Pair q's history from entry k of `list` (a NeighborList: part<P>(k)),
  /// the parts E uses, copied straight from its arrays; and back.
  template <class E, class List>
  MALT_SIM_INLINE void load_history(std::uint32_t q, const List& list, std::uint32_t k) {
    each_block_part_of<E>([&](auto p) {
      using P = decltype(p);
      history.of<P>().set(q, convert_value<InBlockValue<P>>(list.template part<P>(k)));
    });
  }
  template <class E, class List>
  MALT_SIM_INLINE void store_history(std::uint32_t q, List& list, std::uint32_t k) const {
    each_block_part_of<E>([&](auto p) {
      using P = decltype(p);
      list.template part<P>(k) = convert_value<Stored<P>>(history.of<P>().get(q));
    });
  }
  /// Pair q's history: the parts E uses that the block holds (the others zero).
  template <class E>
  MALT_SIM_INLINE BlockHistory history_of(std::uint32_t q) const {
    BlockHistory h;
    each_block_part_of<E>([&](auto part) { decltype(part)::in(h) = history.of<decltype(part)>().get(q); });
    return h;
  }
  template <class E>
  MALT_SIM_INLINE void set_history(std::uint32_t q, BlockHistory& h) {
    each_block_part_of<E>([&](auto part) { history.of<decltype(part)>().set(q, decltype(part)::in(h)); });
  }
  /// Lanes with a defined history of nothing (a tail pair's, whose result is not used).
  template <class E>
  MALT_SIM_INLINE void clear_history(std::uint32_t q) {
    BlockHistory h;
    set_history<E>(q, h);
  }
};

// A generic x86-64 build still runs this loop with the widest vectors the
// machine has: GCC compiles it for AVX-512 and AVX2 as well and picks one
// when the program starts (target_clones). The engine has no fused
// multiply-adds (-ffp-contract=off), so every version gives the same bits.
#if defined(__x86_64__) && !defined(__AVX2__) && !defined(MALT_SIM_NO_CLONES)
#define MALT_SIM_WIDEST_VECTORS __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define MALT_SIM_WIDEST_VECTORS
#endif

/// Pair q of the block: its lanes into locals, the law, the results back.
template <class E>
MALT_SIM_INLINE void evaluate_pair(PairBlock& b, std::uint32_t q, const LawConstants& law, const GrainInteraction& g,
                                   double dt) {
  using S = BlockReal;
  const S ri = b.ri.get(q), rj = b.rj.get(q);
  ContactGeometry<S> c = grain_geometry(b.d.get(q), b.dist2.get(q), ri, rj);
  auto motion = [&] {
    return grain_motion(c, b.dv.get(q), b.wi.get(q), b.wj.get(q), ri, rj, b.mi.get(q), b.mj.get(q),
                        g.rolling_radius);
  };
  BlockHistory h = b.history_of<E>(q);
  ContactForces<S> f =
      contact_law<E, Eval::kLanes>(law, g, c, motion, static_cast<S>(g.friction), static_cast<S>(dt), h);
  b.set_history<E>(q, h);
  b.force.set(q, f.force);
  b.torque.set(q, f.torque);
  b.torque_partner.set(q, f.torque_partner);
  b.overlap.set(q, c.overlap);
}

/// Evaluates every pair of the block (all touch, δ > 0, but its tail pairs).
template <class E>
MALT_SIM_WIDEST_VECTORS void evaluate_block(PairBlock& b, const LawConstants& law, const GrainInteraction& g,
                                            double dt) {
  const std::uint32_t count = b.count;
  // The body is one call on purpose: GCC gives each struct declared in an
  // `omp simd` body one copy per lane, which it then fails to vectorise;
  // the structs of the inlined call are plain numbers by then.
#pragma omp simd
  for (std::uint32_t q = 0; q < count; ++q) evaluate_pair<E>(b, q, law, g, dt);
}

}  // namespace malt::sim
