// How the threads of one force pass share out the half lists without atomics
// and without changing a bit of the result with the thread count.
//
// Each pair is evaluated once, by the thread that owns the list's grain i;
// the partner j receives -force and torque_partner. Every grain's incoming
// sum is defined as the sum in increasing entry order, starting from zero.
// One thread adds its entries in exactly that order, so a partner whose
// incoming entries all belong to one thread's chunk is added to directly
// ("scatter"). A partner fed by two or more chunks is "shared": its entries
// write to a slot instead, and after the pass the slots of each shared
// partner are summed in entry order. Both give the serial sum bit for bit.
//
// Chunks are contiguous runs of grains holding about the same number of
// entries (the work), fixed per thread count and list generation.
#pragma once
#include <cstdint>
#include <vector>

#include "engine/neighbor_list.hpp"

namespace malt::sim {

class PartnerPlan {
 public:
  /// Makes the plan for `threads` chunks of `list`, unless it is already
  /// (then false). New chunks hold about the same number of entries; for a
  /// rebuilt list of the same grains and threads the chunks stay as they
  /// were (as balanced by rebalance()) and only the slots are planned anew.
  bool prepare(const NeighborList& list, std::size_t grains, int threads);
  /// Moves the chunk bounds so that each chunk would have taken the same
  /// time, from the time each took (any unit) since the last plan, taking a
  /// chunk's cost as spread evenly over its entries. The chunking never
  /// changes the results, only how long the threads wait for each other.
  void rebalance(const NeighborList& list, std::size_t grains, const std::vector<double>& busy);

  /// Whether the plan has chunks for `threads` threads over `grains` grains
  /// (it may be from before the last rebuild: any chunking is valid then).
  bool has_chunks(int threads, std::size_t grains) const {
    return threads == threads_ && chunk_.size() == static_cast<std::size_t>(threads) + 1 && chunk_.back() == grains;
  }
  std::uint32_t chunk_begin(int t) const { return chunk_[t]; }
  std::uint32_t chunk_end(int t) const { return chunk_[t + 1]; }
  /// Whether grain j is fed by more than one chunk.
  bool shared(std::uint32_t j) const { return shared_[j] != 0; }
  /// The first slot of chunk t: its shared entries take the next slots in order.
  std::uint32_t slot_begin(int t) const { return slot_begin_[t]; }
  std::size_t slot_count() const { return slot_count_; }
  /// The shared grains, and the slots of each in entry order.
  std::size_t shared_count() const { return shared_grains_.size(); }
  std::uint32_t shared_grain(std::size_t s) const { return shared_grains_[s]; }
  std::uint32_t slots_begin(std::size_t s) const { return in_begin_[s]; }
  std::uint32_t slots_end(std::size_t s) const { return in_begin_[s + 1]; }
  std::uint32_t slot(std::uint32_t q) const { return in_slot_[q]; }
  std::size_t bytes() const;

 private:
  void plan_slots(const NeighborList& list, std::size_t grains);

  int threads_{0};
  long generation_{-1};
  std::size_t slot_count_{0};
  std::vector<std::uint32_t> chunk_, slot_begin_;
  std::vector<std::uint8_t> shared_;
  std::vector<std::uint32_t> shared_grains_, in_begin_, in_slot_;
};

}  // namespace malt::sim
