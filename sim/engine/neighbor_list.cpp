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

void NeighborList::clear_unused_parts(std::uint32_t mask) {
  if (!(mask & kTangential)) std::fill(shear_.begin(), shear_.end(), Vec3::Zero());
  if (!(mask & kRolling)) std::fill(roll_.begin(), roll_.end(), Vec3::Zero());
  if (!(mask & kTwisting)) std::fill(twist_.begin(), twist_.end(), 0.0);
  if (!(mask & kCohesion)) std::fill(bonded_.begin(), bonded_.end(), std::uint16_t{0});
}

void NeighborList::store(const std::vector<NeighborEntry>& entries) {
  const std::size_t m = entries.size();
  // Fresh vectors of exact size: no slack from earlier, larger lists.
  std::vector<std::uint32_t> partner(m);
  std::vector<Vec3> shear(m), roll(m);
  std::vector<double> twist(m);
  std::vector<std::uint16_t> bonded(m), touched(m);
  for (std::size_t k = 0; k < m; ++k) {
    const NeighborEntry& e = entries[k];
    partner[k] = e.j;
    shear[k] = e.h.shear;
    roll[k] = e.h.roll;
    twist[k] = e.h.twist;
    bonded[k] = e.h.bonded;
    touched[k] = e.h.touched;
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
  // Old histories by stable id: [old_first[id], old_last[id]) in the old
  // entries, whose partners are referred to by the old indices (old_id maps
  // them).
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
  // A cell's neighbour cells (itself included). Periodic x and y with fewer
  // than 3 cells would list a cell twice: only then are duplicates removed.
  const bool may_repeat = nx < 3 || ny < 3;
  auto near_cells = [&](int c, int* out) {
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
  };

  // The pairs within reach, each found once: grain i looks at the grains
  // after it (in the sorted order) in its own and the neighbouring cells. A
  // cell is a run of indices, so that is one range per cell, with no test
  // per candidate. The grains are split into ranges, one per thread.
  if (threads < 1) threads = 1;
  struct Pair {
    std::uint32_t i, j;
  };
  std::vector<std::vector<Pair>> found(static_cast<std::size_t>(threads));
  const std::size_t old_total = partner_.size();
#pragma omp parallel num_threads(threads) if (threads > 1)
  {
    const int t = omp_get_thread_num();
    const std::size_t first_grain = n * t / threads, last_grain = n * (t + 1) / threads;
    std::vector<Pair>& mine = found[t];
    mine.reserve(old_total / threads + old_total / (16 * threads) + 64);
    int near[27], near_count = 0, near_of = -1;  // the neighbour cells of cell near_of
    for (std::size_t i = first_grain; i < last_grain; ++i) {
      const int c = cell[order[i]];  // cell[] is by the index before the sort
      if (c != near_of) {  // the grains are sorted by cell: once per cell
        near_count = near_cells(c, near);
        near_of = c;
      }
      const Vec3 xi = p.x[i];
      const double ri = p.r[i];
      const auto after = static_cast<std::uint32_t>(i) + 1;
      for (int q = 0; q < near_count; ++q) {
        const int cc = near[q];
        for (std::uint32_t j = std::max(cell_start[cc], after); j < cell_start[cc + 1]; ++j) {
          const double lim = (ri + p.r[j]) * (1.0 + reach_) + skin_;
          if (dom.image(xi - p.x[j]).squaredNorm() < lim * lim) mine.push_back(Pair{static_cast<std::uint32_t>(i), j});
        }
      }
    }
  }

  // Each pair goes to the list of its grain with the smaller stable id (so a
  // history never changes owner or sign).
  std::vector<std::uint32_t> count(n, 0);
  auto owner = [&](const Pair& e) { return p.id[e.i] < p.id[e.j] ? e.i : e.j; };
  for (const auto& part : found)
    for (const Pair& e : part) ++count[owner(e)];
  offset_.assign(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) offset_[i + 1] = offset_[i] + count[i];
  std::vector<NeighborEntry> fresh(offset_[n]);
  {
    std::vector<std::uint32_t> fill(offset_.begin(), offset_.end() - 1);
    for (auto& part : found) {
      for (const Pair& e : part) {
        const std::uint32_t o = owner(e);
        fresh[fill[o]++].j = o == e.i ? e.j : e.i;
      }
      std::vector<Pair>().swap(part);
    }
  }

  // Each list sorted by the partner's stable id (a deterministic order,
  // whatever the threads found first), with the old histories: found by the
  // partner's id in the grain's old list (which refers to partners by old
  // index; in no particular order, and short). Then the pairs in contact go
  // first, each part still by id.
#pragma omp parallel for schedule(static) num_threads(threads) if (threads > 1)
  for (std::size_t i = 0; i < n; ++i) {
    const auto first = fresh.begin() + offset_[i], last = fresh.begin() + offset_[i + 1];
    std::sort(first, last, [&](const NeighborEntry& a, const NeighborEntry& b) { return p.id[a.j] < p.id[b.j]; });
    if (!have_old) continue;
    const std::uint32_t me = p.id[i];
    const std::uint32_t lo = old_first[me], hi = old_last[me];
    for (auto it = first; it != last; ++it) {
      const std::uint32_t want = p.id[it->j];
      for (std::uint32_t e = lo; e < hi; ++e)
        if (old_id[partner_[e]] == want) {
          it->h = PairHistory{shear_[e], roll_[e], twist_[e], bonded_[e], touched_[e]};
          break;
        }
    }
    std::stable_partition(first, last, [](const NeighborEntry& e) { return e.h.touched != 0; });
  }
  store(fresh);
  index_incoming();
}

}  // namespace malt::sim
