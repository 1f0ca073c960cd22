#include "engine/neighbor_list.hpp"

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
  const std::vector<NeighborEntry> old_entries = entries();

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
  std::vector<NeighborEntry> fresh;  // AoS while building, stored by part at the end
  fresh.reserve(old_entries.size() + old_entries.size() / 16 + 64);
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
    const std::size_t first = fresh.size();
    for (int cc : near)
      for (std::uint32_t j = cell_start[cc]; j < cell_start[cc + 1]; ++j) {
        if (p.id[j] <= p.id[i]) continue;  // each pair once, under the smaller stable id (histories never flip)
        const double rsum = p.r[i] + p.r[j];
        const double lim = rsum * (1.0 + reach_) + skin_;
        if (dom.image(p.x[i] - p.x[j]).squaredNorm() < lim * lim) fresh.push_back(NeighborEntry{j, PairHistory{}});
      }
    // Sorted by the partner's stable id: deterministic order, and the old
    // history is found by binary search.
    std::sort(fresh.begin() + static_cast<std::ptrdiff_t>(first), fresh.end(),
              [&](const NeighborEntry& a, const NeighborEntry& b) { return p.id[a.j] < p.id[b.j]; });
    if (have_old) {
      const std::uint32_t me = p.id[i];
      auto lo = old_entries.begin() + old_first[me], hi = old_entries.begin() + old_last[me];
      for (std::size_t k = first; k < fresh.size(); ++k) {
        const std::uint32_t want = p.id[fresh[k].j];
        auto it = std::lower_bound(lo, hi, want, [&](const NeighborEntry& e, std::uint32_t id) {
          return old_partner_id(e.j) < id;
        });
        if (it != hi && old_partner_id(it->j) == want) {
          fresh[k].h = it->h;
          lo = it + 1;
        }
      }
    }
    offset_[i + 1] = static_cast<std::uint32_t>(fresh.size());
  }
  store(fresh);
  index_incoming();
}

}  // namespace malt::sim
