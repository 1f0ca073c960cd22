#include "engine/neighbor_list.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>

namespace malt::sim {

std::size_t NeighborList::bytes() const {
  return (offset_.capacity() + in_offset_.capacity() + in_entry_.capacity() + partner_.capacity()) *
             sizeof(std::uint32_t) +
         (shear_.capacity() + roll_.capacity()) * sizeof(Vec3) + twist_.capacity() * sizeof(double) +
         (bonded_.capacity() + touched_.capacity()) * sizeof(std::uint16_t);
}

std::vector<NeighborEntry> NeighborList::entries() const {
  std::vector<NeighborEntry> all(partner_.size());
  for (std::size_t k = 0; k < all.size(); ++k) {
    all[k].j = partner_[k];
    all[k].h = PairHistory{shear_[k], roll_[k], twist_[k], bonded_[k], touched_[k]};
  }
  return all;
}

void NeighborList::store(const std::vector<NeighborEntry>& entries) {
  const std::vector<NeighborEntry>* one = &entries;
  store_parts(&one, 1);
}

void NeighborList::store_parts(const std::vector<NeighborEntry>* const* parts, std::size_t part_count) {
  std::size_t m = 0;
  for (std::size_t q = 0; q < part_count; ++q) m += parts[q]->size();
  // Fresh vectors of exact size: no slack from earlier, larger lists.
  std::vector<std::uint32_t> partner(m);
  std::vector<Vec3> shear(m), roll(m);
  std::vector<double> twist(m);
  std::vector<std::uint16_t> bonded(m), touched(m);
  std::size_t k = 0;
  for (std::size_t q = 0; q < part_count; ++q)
    for (const NeighborEntry& e : *parts[q]) {
      partner[k] = e.j;
      shear[k] = e.h.shear;
      roll[k] = e.h.roll;
      twist[k] = e.h.twist;
      bonded[k] = e.h.bonded;
      touched[k] = e.h.touched;
      ++k;
    }
  partner_.swap(partner);
  shear_.swap(shear);
  roll_.swap(roll);
  twist_.swap(twist);
  bonded_.swap(bonded);
  touched_.swap(touched);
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

void NeighborList::build(Particles& p, ParticleHistories& hist, const Domain& dom, int threads) {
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
  // Each cell's neighbour cells (itself included), without duplicates when
  // a dimension has fewer than 3 cells: found once per cell, not per grain.
  std::vector<std::uint32_t> near_begin(cells + 1, 0);
  std::vector<int> near;
  near.reserve(cells * 27);
  for (std::size_t c = 0; c < cells; ++c) {
    const int ix = static_cast<int>(c % nx), iy = static_cast<int>((c / nx) % ny), iz = static_cast<int>(c / (nx * ny));
    const std::size_t mine = near.size();
    for (int dz = -1; dz <= 1; ++dz) {
      const int z = iz + dz;
      if (z < 0 || z >= nz) continue;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int x = (ix + dx + nx) % nx, y = (iy + dy + ny) % ny;
          const int cc = (z * ny + y) * nx + x;
          if (std::find(near.begin() + static_cast<std::ptrdiff_t>(mine), near.end(), cc) == near.end())
            near.push_back(cc);
        }
    }
    near_begin[c + 1] = static_cast<std::uint32_t>(near.size());
  }

  // The lists: the grains split into contiguous ranges, one per thread, each
  // appending its grains' entries in grain order; the ranges are then joined
  // in order, so the lists are the same for any number of threads. The old
  // lists are only read (they are replaced at the end).
  if (threads < 1) threads = 1;
  std::vector<std::vector<NeighborEntry>> parts(static_cast<std::size_t>(threads));
  std::vector<std::uint32_t> count(n, 0);
  const std::size_t old_total = partner_.size();
#pragma omp parallel num_threads(threads) if (threads > 1)
  {
    const int t = omp_get_thread_num();
    const std::size_t first_grain = n * t / threads, last_grain = n * (t + 1) / threads;
    std::vector<NeighborEntry>& fresh = parts[t];
    fresh.reserve(old_total / threads + old_total / (16 * threads) + 64);
    for (std::size_t i = first_grain; i < last_grain; ++i) {
      const int c = cell[order[i]];  // cell[] is by the index before the sort
      const std::size_t first = fresh.size();
      for (std::uint32_t q = near_begin[c]; q < near_begin[c + 1]; ++q) {
        const int cc = near[q];
        for (std::uint32_t j = cell_start[cc]; j < cell_start[cc + 1]; ++j) {
          if (p.id[j] <= p.id[i]) continue;  // each pair once, under the smaller stable id (histories never flip)
          const double rsum = p.r[i] + p.r[j];
          const double lim = rsum * (1.0 + reach_) + skin_;
          if (dom.image(p.x[i] - p.x[j]).squaredNorm() < lim * lim) fresh.push_back(NeighborEntry{j, PairHistory{}});
        }
      }
      // Sorted by the partner's stable id: deterministic order, and the old
      // history is found by binary search.
      std::sort(fresh.begin() + static_cast<std::ptrdiff_t>(first), fresh.end(),
                [&](const NeighborEntry& a, const NeighborEntry& b) { return p.id[a.j] < p.id[b.j]; });
      if (have_old) {
        const std::uint32_t me = p.id[i];
        std::uint32_t lo = old_first[me];
        const std::uint32_t hi = old_last[me];
        for (std::size_t k = first; k < fresh.size(); ++k) {
          const std::uint32_t want = p.id[fresh[k].j];
          // The old entries refer to their partners by the old indices.
          const std::uint32_t* at = std::lower_bound(partner_.data() + lo, partner_.data() + hi, want,
                                                     [&](std::uint32_t old_j, std::uint32_t id) { return old_id[old_j] < id; });
          const auto e = static_cast<std::uint32_t>(at - partner_.data());
          if (e != hi && old_id[*at] == want) {
            fresh[k].h = PairHistory{shear_[e], roll_[e], twist_[e], bonded_[e], touched_[e]};
            lo = e + 1;
          }
        }
      }
      count[i] = static_cast<std::uint32_t>(fresh.size() - first);
    }
  }
  offset_.assign(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) offset_[i + 1] = offset_[i] + count[i];
  std::vector<const std::vector<NeighborEntry>*> in_order;
  for (const auto& part : parts) in_order.push_back(&part);
  store_parts(in_order.data(), in_order.size());
  index_incoming();
}

}  // namespace malt::sim
