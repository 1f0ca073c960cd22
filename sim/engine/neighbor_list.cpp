#include "engine/neighbor_list.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace malt::sim {

std::size_t NeighborList::bytes() const {
  std::size_t history_bytes = 0;
  HistoryParts::each([&](auto part) {
    using P = decltype(part);
    history_bytes += parts_.of<P>().v.capacity() * sizeof(Stored<P>);
  });
  return (offset_.capacity() + in_offset_.capacity() + in_entry_.capacity() + partner_.capacity()) *
             sizeof(std::uint32_t) +
         history_bytes;
}

PairHistory NeighborList::history(std::uint32_t k) const {
  PairHistory h;
  HistoryParts::each([&](auto part) {
    using P = decltype(part);
    P::in(h) = convert_value<typename P::Value>(parts_.of<P>().v[k]);
  });
  return h;
}

void NeighborList::set_history(std::uint32_t k, const PairHistory& h) {
  HistoryParts::each([&](auto part) {
    using P = decltype(part);
    parts_.of<P>().v[k] = convert_value<Stored<P>>(P::in(h));
  });
}

std::vector<NeighborEntry> NeighborList::entries() const {
  std::vector<NeighborEntry> all(partner_.size());
  for (std::uint32_t k = 0; k < all.size(); ++k) {
    all[k].j = partner_[k];
    all[k].h = history(k);
  }
  return all;
}

void NeighborList::clear_unused_parts(std::uint32_t mask) {
  HistoryParts::each([&](auto part) {
    using P = decltype(part);
    if (P::owner != kTheContact && !(mask & P::owner)) {
      auto& v = parts_.of<P>().v;
      std::fill(v.begin(), v.end(), Stored<P>{});
    }
  });
}

void NeighborList::replace_entries(const std::vector<NeighborEntry>& entries) {
  const std::size_t m = entries.size();
  // Fresh vectors of exact size: no slack from earlier, larger lists.
  std::vector<std::uint32_t> partner(m);
  for (std::size_t k = 0; k < m; ++k) partner[k] = entries[k].j;
  PerPart<PartArray> parts;
  HistoryParts::each([&](auto part) {
    using P = decltype(part);
    auto& v = parts.of<P>().v;
    v.resize(m);
    for (std::size_t k = 0; k < m; ++k) v[k] = convert_value<Stored<P>>(P::in(entries[k].h));
  });
  partner_.swap(partner);
  std::swap(parts_, parts);
}

void NeighborList::carry_entries(const std::vector<Carried>& entries) {
  const std::size_t m = entries.size();
  HistoryParts::each([&](auto part) {
    using P = decltype(part);
    auto& old = parts_.of<P>().v;
    std::remove_reference_t<decltype(old)> v(m);
    for (std::size_t k = 0; k < m; ++k)
      if (entries[k].from != Carried::kNew) v[k] = old[entries[k].from];
    old.swap(v);  // the old array goes here, before the next part's is made
  });
  std::vector<std::uint32_t> partner(m);
  for (std::size_t k = 0; k < m; ++k) partner[k] = entries[k].j;
  partner_.swap(partner);
}

void NeighborList::index_incoming() {
  ++generation_;
  const std::size_t n = offset_.size() - 1;
  in_offset_.assign(n + 1, 0);
  for (std::uint32_t j : partner_) ++in_offset_[j + 1];
  for (std::size_t j = 0; j < n; ++j) in_offset_[j + 1] += in_offset_[j];
  in_entry_.resize(partner_.size());
  std::vector<std::uint32_t> fill(in_offset_.begin(), in_offset_.end() - 1);
  for (std::uint32_t k = 0; k < partner_.size(); ++k) in_entry_[fill[partner_[k]]++] = k;  // increasing k
}

// ---- the steps of a rebuild ----------------------------------------------

namespace {

/// The lists before the rebuild, by stable id: grain `id`'s old entries are
/// [first[id], last[id]), whose partners are referred to by old indices
/// (id_of maps them). Empty when there were no lists of these grains.
struct OldLists {
  bool present{false};
  std::vector<std::uint32_t> first, last, id_of;
};

OldLists old_lists(const std::vector<std::uint32_t>& offset, const Particles& p) {
  const std::size_t n = p.size();
  OldLists old;
  old.first.assign(n + 1, 0);
  old.last.assign(n + 1, 0);
  old.id_of.assign(n, 0);
  old.present = offset.size() == n + 1;
  if (old.present) {
    for (std::size_t i = 0; i < n; ++i) {
      old.first[p.id[i]] = offset[i];
      old.last[p.id[i]] = offset[i + 1];
      old.id_of[i] = p.id[i];
    }
  }
  return old;
}

/// The cell grid: cells at least as large as the longest interaction + skin,
/// periodic in x and y. At most kMaxCellsPerGrain cells per grain (plus
/// kMinCells): a box far wider or a column far taller than its grains fill
/// (a sparse scene, a forged checkpoint) gets larger cells instead of more
/// of them, so that the grid never needs more memory than the grains. Larger
/// cells find the same pairs (the reach is tested pair by pair); only the
/// grains' sort order differs, and a real bed (about one grain per cell)
/// never reaches the bound.
struct CellGrid {
  static constexpr double kMaxCellsPerGrain = 8.0;
  static constexpr double kMinCells = 4096.0;
  int nx{1}, ny{1}, nz{1};
  double cx{0}, cy{0}, cz{0}, z_min{0};

  CellGrid(const Particles& p, const Domain& dom, double reach, double skin) {
    double r_max = 0, z_max = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      r_max = std::max(r_max, p.r[i]);
      z_min = std::min(z_min, p.x[i].z());
      z_max = std::max(z_max, p.x[i].z());
    }
    const double max_cells = kMaxCellsPerGrain * static_cast<double>(p.size()) + kMinCells;
    double edge = 2.0 * r_max * (1.0 + reach) + skin;
    if (!(edge > 0 && std::isfinite(edge))) edge = std::max(dom.lx, dom.ly);  // no grains: one cell
    // Counted in doubles: a forged height would overflow an int. An
    // infinite one is the force loop's to report (non-finite position).
    const double z_extent = std::isfinite(z_max - z_min) ? z_max - z_min : 0.0;
    auto count = [&](double e, double extent) { return std::max(1.0, std::floor(extent / e)); };
    auto height = [&](double e) { return std::floor(z_extent / e) + 1.0; };
    while (!(count(edge, dom.lx) * count(edge, dom.ly) * height(edge) <= max_cells)) edge *= 2.0;
    nx = static_cast<int>(count(edge, dom.lx));
    ny = static_cast<int>(count(edge, dom.ly));
    nz = static_cast<int>(height(edge));
    cx = dom.lx / nx;
    cy = dom.ly / ny;
    cz = edge;
  }
  std::size_t cells() const { return static_cast<std::size_t>(nx) * ny * nz; }
  int cell_of(const Vec3& x) const {
    const int ix = index(x.x() / cx, nx), iy = index(x.y() / cy, ny), iz = index((x.z() - z_min) / cz, nz);
    return (iz * ny + iy) * nx + ix;
  }
  /// Cell index along one axis, clamped to [0, n): a grain blown out of the
  /// box (or to NaN) by a failing step, rebuilt before the force loop
  /// reports it, lands in an end cell instead of overflowing an int.
  static int index(double at, int n) {
    if (at >= 0 && at < n) return static_cast<int>(at);
    return at >= n ? n - 1 : 0;
  }
  /// Cell c's neighbour cells (itself included) into `out`, their count
  /// returned. Periodic x and y with fewer than 3 cells would list a cell
  /// twice: only then are duplicates removed.
  int near_cells(int c, int* out) const {
    const bool may_repeat = nx < 3 || ny < 3;
    const int ix = c % nx, iy = (c / nx) % ny, iz = c / (nx * ny);
    int count = 0;
    for (int dz = -1; dz <= 1; ++dz) {
      const int z = iz + dz;
      if (z < 0 || z >= nz) continue;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int x = (ix + dx + nx) % nx, y = (iy + dy + ny) % ny;
          const int cc = (z * ny + y) * nx + x;
          if (!may_repeat || std::find(out, out + count, cc) == out + count) out[count++] = cc;
        }
    }
    return count;
  }
};

/// The particles after their sort by cell: cell c holds the indices
/// [start[c], start[c + 1]); new index k was old index order[k], whose cell
/// is cell_before[order[k]].
struct CellOrder {
  std::vector<std::uint32_t> start, order;
  std::vector<int> cell_before;
};

/// Counting sort of the particles (and their wall histories) by cell.
CellOrder sort_by_cell(Particles& p, ParticleHistories& hist, const CellGrid& grid) {
  const std::size_t n = p.size(), cells = grid.cells();
  CellOrder s;
  s.start.assign(cells + 1, 0);
  s.cell_before.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    s.cell_before[i] = grid.cell_of(p.x[i]);
    ++s.start[s.cell_before[i] + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) s.start[c + 1] += s.start[c];
  s.order.resize(n);
  std::vector<std::uint32_t> fill(s.start.begin(), s.start.end() - 1);
  for (std::size_t i = 0; i < n; ++i) s.order[fill[s.cell_before[i]]++] = static_cast<std::uint32_t>(i);
  p.permute(s.order);
  // Every per-grain wall history follows its grain. The floor's and the
  // intruder's always exist (one not sized yet is made, empty); the sand
  // pile's only while a scene has its walls (World::set_walls).
  for (std::vector<PairHistory>* walls : {&hist.floor, &hist.intruder, &hist.cylinder, &hist.saucer}) {
    if (walls->empty() && (walls == &hist.cylinder || walls == &hist.saucer)) continue;
    if (walls->size() != n) walls->assign(n, PairHistory{});
    std::vector<PairHistory> sorted(n);
    for (std::size_t k = 0; k < n; ++k) sorted[k] = (*walls)[s.order[k]];
    walls->swap(sorted);
  }
  hist.x_at_build = p.x;
  return s;
}

struct Pair {
  std::uint32_t i, j;
};

/// The pairs within reach, each found once: grain i looks at the grains
/// after it (in the sorted order) in its own and the neighbouring cells. A
/// cell is a run of indices, so that is one range per cell, with no test
/// per candidate. The grains are split into ranges, one per thread; each
/// thread's pairs are in grain order.
std::vector<std::vector<Pair>> pairs_within_reach(const Particles& p, const Domain& dom, const CellGrid& grid,
                                                  const CellOrder& cells, double reach, double skin, int threads,
                                                  std::size_t expected_pairs) {
  const std::size_t n = p.size();
  std::vector<std::vector<Pair>> found(static_cast<std::size_t>(threads));
#pragma omp parallel num_threads(threads) if (threads > 1)
  {
    const int t = omp_get_thread_num();
    const std::size_t first_grain = n * t / threads, last_grain = n * (t + 1) / threads;
    std::vector<Pair>& mine = found[t];
    mine.reserve(expected_pairs / threads + expected_pairs / (16 * threads) + 64);
    int near[27], near_count = 0, near_of = -1;  // the neighbour cells of cell near_of
    for (std::size_t i = first_grain; i < last_grain; ++i) {
      const int c = cells.cell_before[cells.order[i]];
      if (c != near_of) {  // the grains are sorted by cell: once per cell
        near_count = grid.near_cells(c, near);
        near_of = c;
      }
      const Vec3 xi = p.x[i];
      const double ri = p.r[i];
      const auto after = static_cast<std::uint32_t>(i) + 1;
      for (int q = 0; q < near_count; ++q) {
        const int cc = near[q];
        for (std::uint32_t j = std::max(cells.start[cc], after); j < cells.start[cc + 1]; ++j) {
          const double lim = (ri + p.r[j]) * (1.0 + reach) + skin;
          if (dom.image(xi - p.x[j]).squaredNorm() < lim * lim) mine.push_back(Pair{static_cast<std::uint32_t>(i), j});
        }
      }
    }
  }
  return found;
}

/// Drops the pairs of two pinned grains (their force moves nothing). A pass
/// of its own, so that the search above stays as it is when none is pinned.
void drop_pinned_pairs(std::vector<std::vector<Pair>>& found, const Particles& p,
                       const std::vector<std::uint8_t>& pinned_by_id) {
  const auto both_pinned = [&](const Pair& e) { return pinned_by_id[p.id[e.i]] != 0 && pinned_by_id[p.id[e.j]] != 0; };
  for (auto& part : found) part.erase(std::remove_if(part.begin(), part.end(), both_pinned), part.end());
}

using Carried = NeighborList::Carried;

/// Files each pair in the list of its grain with the smaller stable id (so
/// a history never changes owner or sign): the entries (partners only) and
/// the lists' offsets. Frees `found` as it goes.
std::vector<Carried> file_under_smaller_id(std::vector<std::vector<Pair>>& found, const Particles& p,
                                           std::vector<std::uint32_t>& offset) {
  const std::size_t n = p.size();
  std::vector<std::uint32_t> count(n, 0);
  auto owner = [&](const Pair& e) { return p.id[e.i] < p.id[e.j] ? e.i : e.j; };
  for (const auto& part : found)
    for (const Pair& e : part) ++count[owner(e)];
  offset.assign(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) offset[i + 1] = offset[i] + count[i];
  std::vector<Carried> fresh(offset[n]);
  std::vector<std::uint32_t> fill(offset.begin(), offset.end() - 1);
  for (auto& part : found) {
    for (const Pair& e : part) {
      const std::uint32_t o = owner(e);
      fresh[fill[o]++].j = o == e.i ? e.j : e.i;
    }
    std::vector<Pair>().swap(part);
  }
  return fresh;
}

/// Sorts each list by the partner's stable id (a deterministic order,
/// whatever the threads found first) and finds each entry's old history,
/// by the partner's id in the grain's old list (which refers to partners by
/// old index; in no particular order, and short). Then the pairs in contact
/// go first, each part still by id. The histories themselves move later,
/// one part at a time (NeighborList::carry_entries).
void order_and_carry_over(std::vector<Carried>& fresh, const std::vector<std::uint32_t>& offset,
                          const Particles& p, const OldLists& old, const NeighborList& old_list, int threads) {
  const std::size_t n = p.size();
  const auto touched = [&](const Carried& e) {
    return e.from != Carried::kNew && old_list.part<TouchedPart>(e.from) != 0;
  };
#pragma omp parallel for schedule(static) num_threads(threads) if (threads > 1)
  for (std::size_t i = 0; i < n; ++i) {
    const auto first = fresh.begin() + offset[i], last = fresh.begin() + offset[i + 1];
    std::sort(first, last, [&](const Carried& a, const Carried& b) { return p.id[a.j] < p.id[b.j]; });
    if (!old.present) continue;
    const std::uint32_t me = p.id[i];
    const std::uint32_t lo = old.first[me], hi = old.last[me];
    for (auto it = first; it != last; ++it) {
      const std::uint32_t want = p.id[it->j];
      for (std::uint32_t e = lo; e < hi; ++e)
        if (old.id_of[old_list.partner(e)] == want) {
          it->from = e;
          break;
        }
    }
    std::stable_partition(first, last, touched);
  }
}

}  // namespace

void NeighborList::build(Particles& p, ParticleHistories& hist, const Domain& dom, int threads,
                         const std::vector<std::uint8_t>& pinned_by_id) {
  ++builds_;
  if (threads < 1) threads = 1;
  using Clock = std::chrono::steady_clock;
  auto mark = Clock::now();
  auto lap = [&mark](double& into) {  // a few clock reads per rebuild, against thousands of pairs
    const auto now = Clock::now();
    into += std::chrono::duration<double>(now - mark).count();
    mark = now;
  };
  const OldLists old = old_lists(offset_, p);
  const CellGrid grid(p, dom, reach_, skin_);
  const CellOrder cells = sort_by_cell(p, hist, grid);
  lap(times_.sort);
  std::vector<std::vector<Pair>> found =
      pairs_within_reach(p, dom, grid, cells, reach_, skin_, threads, partner_.size());
  if (!pinned_by_id.empty()) drop_pinned_pairs(found, p, pinned_by_id);
  lap(times_.search);
  std::vector<std::uint32_t> offset;
  std::vector<Carried> fresh = file_under_smaller_id(found, p, offset);
  lap(times_.file);
  order_and_carry_over(fresh, offset, p, old, *this, threads);
  lap(times_.carry);
  offset_ = std::move(offset);
  carry_entries(fresh);
  index_incoming();
  lap(times_.store);
}

}  // namespace malt::sim
