// Verlet neighbour lists built from a cell grid, with periodic wrap in x and
// y, and the contact history carried across rebuilds. Half lists: each pair
// once, in the list of the grain with the smaller stable id (so a history
// never changes owner or sign when grains are re-sorted). Each list holds
// first the pairs that were in contact at the rebuild, then the others, each
// part by the partner's stable id: a deterministic order whatever the thread
// count, in which the force loop's touch test mostly goes the way it went
// for the entry before (a branch it predicts). A rebuild finds an old
// history by its partner's id in the grain's old list (a few entries). A
// rebuild also sorts the particles by cell, which keeps neighbours
// close in memory. The entries are stored as one array per part (partner,
// then each part of the history, engine/history.hpp): the force loop streams
// only the arrays its effects use.
#pragma once
#include <cstdint>
#include <vector>

#include "engine/domain.hpp"
#include "engine/history.hpp"
#include "engine/particles.hpp"

namespace malt::sim {

/// One entry as a whole (for rebuilds and checkpoints).
struct NeighborEntry {
  std::uint32_t j{0};  ///< current index of the partner
  PairHistory h;
};

/// Where this process's rebuilds spent their wall time [s], by stage (a
/// measurement, not state: not in checkpoints).
struct BuildTimes {
  double sort{0};    ///< the old lists by id, the cell grid, the grains sorted by cell
  double search{0};  ///< the pairs within reach (and pinned pairs dropped)
  double file{0};    ///< each pair filed under its smaller id
  double carry{0};   ///< each list sorted, the old histories carried over
  double store{0};   ///< the arrays of the new lists, the incoming index
  double total() const { return sort + search + file + carry + store; }
};

/// Per-particle state that must follow a particle when the order changes.
struct ParticleHistories {
  std::vector<PairHistory> floor;     ///< contact with the floor
  std::vector<PairHistory> intruder;  ///< contact with the intruder
  std::vector<PairHistory> cylinder;  ///< contact with the sand pile's cylinder (engine/walls.hpp)
  std::vector<PairHistory> saucer;    ///< contact with the sand pile's saucer
  std::vector<Vec3> x_at_build;       ///< position at the last rebuild (skin check)
};

class NeighborList {
 public:
  /// `reach` = how far past r_i + r_j a pair interacts, as a fraction of
  /// r_i + r_j (Eq. 3 tail Δx, or 0); `skin` [m] is the extra margin.
  void configure(double reach_fraction, double skin) {
    reach_ = reach_fraction;
    skin_ = skin;
  }
  /// Sorts `p` (and `hist`) by cell and rebuilds the lists, on `threads`
  /// threads (the lists are the same for any number).
  /// `pinned_by_id` (empty: none) flags grains by stable id that never
  /// move (World::pin): a pair of two of them is left out, as its force
  /// moves nothing.
  void build(Particles& p, ParticleHistories& hist, const Domain& dom, int threads = 1,
             const std::vector<std::uint8_t>& pinned_by_id = {});
  /// True when, from the largest squared displacement of a grain since the
  /// last build, some grain moved more than skin/2.
  bool moved_too_far(double max_displacement2) const { return max_displacement2 > 0.25 * skin_ * skin_; }

  std::uint32_t begin(std::size_t i) const { return offset_[i]; }
  std::uint32_t end(std::size_t i) const { return offset_[i + 1]; }
  /// The entries (of other grains' lists) in which grain j is the partner,
  /// in increasing entry order: how j collects what its pairs give it.
  std::uint32_t incoming_begin(std::size_t j) const { return in_offset_[j]; }
  std::uint32_t incoming_end(std::size_t j) const { return in_offset_[j + 1]; }
  std::uint32_t incoming(std::uint32_t k) const { return in_entry_[k]; }
  /// Current index of entry k's partner.
  std::uint32_t partner(std::uint32_t k) const { return partner_[k]; }
  /// Entry k's "holds state" flag (the force loop tests it per entry).
  std::uint16_t& touched(std::uint32_t k) { return parts_.of<TouchedPart>().v[k]; }
  /// Part P of entry k's history, in place (the block kernel copies parts
  /// straight between these arrays and its lanes).
  template <class P>
  MALT_SIM_INLINE Stored<P>& part(std::uint32_t k) {
    return parts_.of<P>().v[k];
  }
  template <class P>
  MALT_SIM_INLINE const Stored<P>& part(std::uint32_t k) const {
    return parts_.of<P>().v[k];
  }
  /// The parts of entry k's history that the effects E use (the others zero).
  template <class E>
  MALT_SIM_INLINE PairHistory load(std::uint32_t k) const {
    PairHistory h;
    each_part_of<E>([&](auto p) {
      using P = decltype(p);
      P::in(h) = convert_value<typename P::Value>(part<P>(k));
    });
    return h;
  }
  /// Puts back the parts of entry k's history that the effects E use.
  template <class E>
  MALT_SIM_INLINE void store(std::uint32_t k, const PairHistory& h) {
    each_part_of<E>([&](auto p) {
      using P = decltype(p);
      part<P>(k) = convert_value<Stored<P>>(P::in(h));
    });
  }
  /// Forgets entry k's contact (its flag is set): clears the parts E uses
  /// and the flag (see forget<E>(PairHistory&)).
  template <class E>
  MALT_SIM_INLINE void forget(std::uint32_t k) {
    each_part_of<E>([&](auto p) { part<decltype(p)>(k) = {}; });
    touched(k) = 0;
  }
  /// Entry k's whole history, and replacing it (rebuilds, checkpoints, tests).
  PairHistory history(std::uint32_t k) const;
  void set_history(std::uint32_t k, const PairHistory& h);
  std::size_t entry_count() const { return partner_.size(); }
  /// Clears the history parts that the effects of `mask` do not use. The
  /// force loop forgets an ended contact by clearing only the parts its
  /// effects use (forget<E>), so the others must hold zero: World calls this
  /// when effects are switched off.
  void clear_unused_parts(std::uint32_t mask);
  std::size_t bytes() const;
  long builds() const { return builds_; }
  const BuildTimes& build_times() const { return times_; }
  /// Changes whenever the lists change (build or restore): plans made from
  /// them (World's partner plan) are stale when it differs.
  long generation() const { return generation_; }

  // For checkpoints: the lists with histories, by stable ids.
  const std::vector<std::uint32_t>& offsets() const { return offset_; }
  /// A copy of all entries, in order.
  std::vector<NeighborEntry> entries() const;
  /// A rebuilt entry before its history is in place: its partner and the
  /// entry of the old lists whose history it takes (kNew: none).
  struct Carried {
    static constexpr std::uint32_t kNew = 0xffffffffU;
    std::uint32_t j{0};
    std::uint32_t from{kNew};
  };
  void restore(std::vector<std::uint32_t> offsets, const std::vector<NeighborEntry>& entries) {
    offset_ = std::move(offsets);
    replace_entries(entries);
    index_incoming();
  }

 private:
  double reach_{0}, skin_{1e-4};
  std::vector<std::uint32_t> offset_{0};
  std::vector<std::uint32_t> partner_;
  template <class Part>
  struct PartArray {
    std::vector<Stored<Part>> v;
  };
  PerPart<PartArray> parts_;  ///< entry k's history is element k of each
  std::vector<std::uint32_t> in_offset_{0}, in_entry_;
  long builds_{0};
  BuildTimes times_;
  long generation_{0};
  void index_incoming();
  void replace_entries(const std::vector<NeighborEntry>& entries);  ///< replaces the arrays, exact sizes
  /// The same from the rebuilt entries, each part gathered from the old
  /// arrays in turn (one new array at a time beside the old ones).
  void carry_entries(const std::vector<Carried>& entries);
};

}  // namespace malt::sim
