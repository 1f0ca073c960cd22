#include "engine/neighbor_list.hpp"

#include <algorithm>
#include <cmath>

namespace malt::sim {

std::size_t NeighborList::bytes() const {
  return (offset_.capacity() + in_offset_.capacity() + in_entry_.capacity()) * sizeof(std::uint32_t) +
         entries_.capacity() * sizeof(NeighborEntry);
}

void NeighborList::index_incoming() {
  ++generation_;
  const std::size_t n = offset_.size() - 1;
  in_offset_.assign(n + 1, 0);
  for (const NeighborEntry& e : entries_) ++in_offset_[e.j + 1];
  for (std::size_t j = 0; j < n; ++j) in_offset_[j + 1] += in_offset_[j];
  in_entry_.resize(entries_.size());
  std::vector<std::uint32_t> fill(in_offset_.begin(), in_offset_.end() - 1);
  for (std::uint32_t k = 0; k < entries_.size(); ++k) in_entry_[fill[entries_[k].j]++] = k;  // increasing k
}

void NeighborList::build(Particles& p, ParticleHistories& hist, const Domain& dom) {
  const std::size_t n = p.size();
  ++builds_;
  // Old histories by stable id: old_of[id] = [first, last) in the old entries,
  // whose partners are referred to by the old indices (old_id maps them).
  std::vector<std::uint32_t> old_first(n + 1, 0), old_last(n + 1, 0), old_id(n, 0);
  const bool have_old = offset_.size() == n + 1;
  if (have_old) {
    for (std::size_t i = 0; i < n; ++i) {
      old_first[p.id[i]] = offset_[i];
      old_last[p.id[i]] = offset_[i + 1];
      old_id[i] = p.id[i];
    }
  }
  std::vector<NeighborEntry> old_entries;
  old_entries.swap(entries_);

  // Cell grid: cells at least as large as the longest interaction + skin.
  double r_max = 0, z_min = 0, z_max = 0;
  for (std::size_t i = 0; i < n; ++i) {
    r_max = std::max(r_max, p.r[i]);
    z_min = std::min(z_min, p.x[i].z());
    z_max = std::max(z_max, p.x[i].z());
  }
  const double cutoff = 2.0 * r_max * (1.0 + reach_) + skin_;
  const int nx = std::max(1, static_cast<int>(dom.lx / cutoff));
  const int ny = std::max(1, static_cast<int>(dom.ly / cutoff));
  const int nz = std::max(1, static_cast<int>((z_max - z_min) / cutoff) + 1);
  const double cx = dom.lx / nx, cy = dom.ly / ny;
  auto cell_of = [&](const Vec3& x) {
    const int ix = std::min(nx - 1, static_cast<int>(x.x() / cx));
    const int iy = std::min(ny - 1, static_cast<int>(x.y() / cy));
    const int iz = std::min(nz - 1, static_cast<int>((x.z() - z_min) / cutoff));
    return (iz * ny + iy) * nx + ix;
  };
  const std::size_t cells = static_cast<std::size_t>(nx) * ny * nz;

  // Counting sort of the particles by cell.
  std::vector<std::uint32_t> cell_start(cells + 1, 0);
  std::vector<int> cell(n);
  for (std::size_t i = 0; i < n; ++i) {
    cell[i] = cell_of(p.x[i]);
    ++cell_start[cell[i] + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) cell_start[c + 1] += cell_start[c];
  std::vector<std::uint32_t> order(n), fill(cell_start.begin(), cell_start.end() - 1);
  for (std::size_t i = 0; i < n; ++i) order[fill[cell[i]]++] = static_cast<std::uint32_t>(i);
  p.permute(order);
  {
    std::vector<PairHistory> fl(n), in(n);
    for (std::size_t k = 0; k < n; ++k) {
      fl[k] = hist.floor[order[k]];
      in[k] = hist.intruder[order[k]];
    }
    hist.floor.swap(fl);
    hist.intruder.swap(in);
  }
  hist.x_at_build = p.x;
  // Old partner index -> stable id, for the old entries.
  auto old_partner_id = [&](std::uint32_t old_j) { return old_id[old_j]; };

  // Neighbour cells, without duplicates when a dimension has fewer than 3 cells.
  offset_.assign(n + 1, 0);
  entries_.clear();
  entries_.reserve(old_entries.size() + old_entries.size() / 16 + 64);  // little slack: memory per grain counts
  std::vector<int> near;
  for (std::size_t i = 0; i < n; ++i) {
    const int c = cell_of(p.x[i]);
    const int ix = c % nx, iy = (c / nx) % ny, iz = c / (nx * ny);
    near.clear();
    for (int dz = -1; dz <= 1; ++dz) {
      const int z = iz + dz;
      if (z < 0 || z >= nz) continue;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int x = (ix + dx + nx) % nx, y = (iy + dy + ny) % ny;
          const int cc = (z * ny + y) * nx + x;
          if (std::find(near.begin(), near.end(), cc) == near.end()) near.push_back(cc);
        }
    }
    const std::size_t first = entries_.size();
    for (int cc : near)
      for (std::uint32_t j = cell_start[cc]; j < cell_start[cc + 1]; ++j) {
        if (p.id[j] <= p.id[i]) continue;  // each pair once, under the smaller stable id (histories never flip)
        const double rsum = p.r[i] + p.r[j];
        const double lim = rsum * (1.0 + reach_) + skin_;
        if (dom.image(p.x[i] - p.x[j]).squaredNorm() < lim * lim) entries_.push_back(NeighborEntry{j, PairHistory{}});
      }
    // Sorted by the partner's stable id: deterministic order, and the old
    // history is found by binary search.
    std::sort(entries_.begin() + static_cast<std::ptrdiff_t>(first), entries_.end(),
              [&](const NeighborEntry& a, const NeighborEntry& b) { return p.id[a.j] < p.id[b.j]; });
    if (have_old) {
      const std::uint32_t me = p.id[i];
      auto lo = old_entries.begin() + old_first[me], hi = old_entries.begin() + old_last[me];
      for (std::size_t k = first; k < entries_.size(); ++k) {
        const std::uint32_t want = p.id[entries_[k].j];
        auto it = std::lower_bound(lo, hi, want, [&](const NeighborEntry& e, std::uint32_t id) {
          return old_partner_id(e.j) < id;
        });
        if (it != hi && old_partner_id(it->j) == want) {
          entries_[k].h = it->h;
          lo = it + 1;
        }
      }
    }
    offset_[i + 1] = static_cast<std::uint32_t>(entries_.size());
  }
  // A list that grew past its reservation doubled its capacity: give the
  // slack back (memory per grain is a goal; this happens at rebuilds only).
  if (entries_.capacity() > entries_.size() + entries_.size() / 8 + 64) entries_.shrink_to_fit();
  index_incoming();
}

}  // namespace malt::sim
