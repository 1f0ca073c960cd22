#include "engine/partner_plan.hpp"

namespace malt::sim {

std::size_t PartnerPlan::bytes() const {
  return (chunk_.capacity() + slot_begin_.capacity() + shared_grains_.capacity() + in_begin_.capacity() +
          in_slot_.capacity()) * sizeof(std::uint32_t) + shared_.capacity();
}

bool PartnerPlan::prepare(const NeighborList& list, std::size_t grains, int threads) {
  if (threads < 1) threads = 1;
  if (threads == threads_ && generation_ == list.generation() && shared_.size() == grains) return false;
  const auto n = static_cast<std::uint32_t>(grains);
  // After a rebuild with the same threads and grains, the chunks stay where
  // the balancing put them: the grains are re-sorted by cell, so an index
  // still stands for about the same place, and the bounds measured to
  // balance the work (the intruder's side costs more) stay good.
  const bool keep = threads == threads_ && chunk_.size() == static_cast<std::size_t>(threads) + 1 &&
                    chunk_.back() == n && threads > 1;
  threads_ = threads;
  generation_ = list.generation();
  if (keep) {
    plan_slots(list, grains);
    return true;
  }
  const std::uint64_t entries = list.entry_count();

  // Chunks of about entries/threads entries each (grains in order).
  chunk_.assign(static_cast<std::size_t>(threads) + 1, n);
  chunk_[0] = 0;
  std::uint32_t i = 0;
  for (int t = 1; t < threads; ++t) {
    const std::uint64_t target = entries * static_cast<std::uint64_t>(t) / static_cast<std::uint64_t>(threads);
    while (i < n && list.begin(i) < target) ++i;
    chunk_[t] = i;
  }
  plan_slots(list, grains);
  return true;
}

void PartnerPlan::rebalance(const NeighborList& list, std::size_t grains, const std::vector<double>& busy) {
  if (threads_ < 2 || busy.size() < static_cast<std::size_t>(threads_) || shared_.size() != grains) return;
  const auto n = static_cast<std::uint32_t>(grains);
  // Cumulative cost over the entry positions, piecewise linear per chunk.
  std::vector<double> pos(threads_ + 1), cost(threads_ + 1, 0.0);
  for (int t = 0; t <= threads_; ++t) pos[t] = chunk_[t] < n ? list.begin(chunk_[t]) : list.entry_count();
  for (int t = 0; t < threads_; ++t) cost[t + 1] = cost[t] + (busy[t] > 0 ? busy[t] : 0.0);
  if (!(cost[threads_] > 0)) return;
  std::vector<std::uint32_t> next(chunk_.size(), n);
  next[0] = 0;
  std::uint32_t i = 0;
  int c = 0;
  for (int t = 1; t < threads_; ++t) {
    const double want = cost[threads_] * t / threads_;
    while (c + 1 < threads_ && cost[c + 1] < want) ++c;
    const double span = cost[c + 1] - cost[c];
    const double at = pos[c] + (span > 0 ? (want - cost[c]) / span : 0.0) * (pos[c + 1] - pos[c]);
    while (i < n && list.begin(i) < at) ++i;
    next[t] = i;
  }
  if (next == chunk_) return;
  chunk_ = next;
  plan_slots(list, grains);
}

void PartnerPlan::plan_slots(const NeighborList& list, std::size_t grains) {
  const int threads = threads_;
  const std::uint64_t entries = list.entry_count();
  const auto n = static_cast<std::uint32_t>(grains);

  // Which chunks feed each grain.
  shared_.assign(grains, 0);
  std::vector<int> first_chunk(grains, -1);
  for (int t = 0; t < threads; ++t)
    for (std::uint32_t g = chunk_[t]; g < chunk_[t + 1]; ++g)
      for (std::uint32_t k = list.begin(g); k < list.end(g); ++k) {
        const std::uint32_t j = list.partner(k);
        if (first_chunk[j] < 0) {
          first_chunk[j] = t;
        } else if (first_chunk[j] != t) {
          shared_[j] = 1;
        }
      }

  // Slots in entry order: chunk t's shared entries take a contiguous run.
  std::vector<std::uint32_t> slot_of_entry(entries, 0);
  slot_begin_.assign(static_cast<std::size_t>(threads) + 1, 0);
  std::uint32_t slots = 0;
  for (int t = 0; t < threads; ++t) {
    slot_begin_[t] = slots;
    for (std::uint32_t g = chunk_[t]; g < chunk_[t + 1]; ++g)
      for (std::uint32_t k = list.begin(g); k < list.end(g); ++k)
        if (shared_[list.partner(k)]) slot_of_entry[k] = slots++;
  }
  slot_begin_[threads] = slots;
  slot_count_ = slots;

  // Each shared grain's slots, in increasing entry order (the serial order).
  shared_grains_.clear();
  in_begin_.assign(1, 0);
  in_slot_.clear();
  for (std::uint32_t j = 0; j < n; ++j) {
    if (!shared_[j]) continue;
    shared_grains_.push_back(j);
    for (std::uint32_t q = list.incoming_begin(j); q < list.incoming_end(j); ++q)
      in_slot_.push_back(slot_of_entry[list.incoming(q)]);
    in_begin_.push_back(static_cast<std::uint32_t>(in_slot_.size()));
  }
  shared_grains_.shrink_to_fit();
  in_slot_.shrink_to_fit();
}

}  // namespace malt::sim
