#include "analysis/strain_rate.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <utility>

namespace malt::sim {

bool StrainRateAccumulator::valid_grid(const StrainRateGrid& g) {
  return g.nx >= 1 && g.nz >= 1 && std::isfinite(g.cell) && g.cell > 0 && std::isfinite(g.x_min) &&
         std::isfinite(g.z_min) && std::isfinite(g.y_plane) && std::isfinite(g.half_thickness) &&
         g.half_thickness >= 0;
}

StrainRateAccumulator::StrainRateAccumulator(const StrainRateGrid& grid)
    : grid_(grid), valid_(valid_grid(grid)) {
  if (valid_) cells_.resize(static_cast<std::size_t>(grid.nx) * static_cast<std::size_t>(grid.nz));
}

void StrainRateAccumulator::clear() {
  for (CellSums& c : cells_) c = CellSums{};
  snapshots_ = 0;
}

bool StrainRateAccumulator::restore(std::vector<CellSums> sums, std::size_t snapshots) {
  if (sums.size() != cells_.size()) return false;
  cells_ = std::move(sums);
  snapshots_ = snapshots;
  return true;
}

void StrainRateAccumulator::add(const Particles& grains) {
  if (!valid_) return;
  for (std::size_t p = 0; p < grains.size(); ++p) {
    const Vec3& x = grains.x[p];
    if (!(std::abs(x.y() - grid_.y_plane) <= grid_.half_thickness)) continue;
    const double fi = std::floor((x.x() - grid_.x_min) / grid_.cell);
    const double fk = std::floor((x.z() - grid_.z_min) / grid_.cell);
    if (!(fi >= 0 && fi < grid_.nx && fk >= 0 && fk < grid_.nz)) continue;  // also drops NaN
    CellSums& c = cells_[static_cast<std::size_t>(fk) * grid_.nx + static_cast<std::size_t>(fi)];
    const Vec3& u = grains.v[p];
    ++c.n;
    c.x += x.x();
    c.z += x.z();
    c.ux += u.x();
    c.uz += u.z();
  }
  ++snapshots_;
}

StrainRateField StrainRateAccumulator::field() const {
  StrainRateField out;
  out.grid = grid_;
  out.snapshots = snapshots_;
  if (!valid_) return out;  // no cells, no rates
  const std::size_t n = cells_.size();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  out.e_xx.assign(n, nan);
  out.e_zz.assign(n, nan);
  out.e_xz.assign(n, nan);
  out.gamma_dot.assign(n, nan);
  out.samples.assign(n, 0);
  for (std::size_t c = 0; c < n; ++c) out.samples[c] = cells_[c].n;
  auto used = [&](const CellSums& c) { return c.n > 0 && c.n >= grid_.min_samples; };
  for (int k = 0; k < grid_.nz; ++k) {
    for (int i = 0; i < grid_.nx; ++i) {
      const CellSums& centre = cells_[out.index(i, k)];
      if (!used(centre)) continue;
      const double xc = centre.x / centre.n, zc = centre.z / centre.n;
      // Normal equations of u = a + b (x - xc)/cell + c (z - zc)/cell, one
      // row per cell: offsets in cells keep the matrix well scaled.
      Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
      Eigen::Vector3d rhs_x = Eigen::Vector3d::Zero(), rhs_z = Eigen::Vector3d::Zero();
      int rows = 0;
      for (int dk = -1; dk <= 1; ++dk) {
        for (int di = -1; di <= 1; ++di) {
          const int ii = i + di, kk = k + dk;
          if (ii < 0 || ii >= grid_.nx || kk < 0 || kk >= grid_.nz) continue;
          const CellSums& c = cells_[out.index(ii, kk)];
          if (!used(c)) continue;
          const Eigen::Vector3d row(1.0, (c.x / c.n - xc) / grid_.cell, (c.z / c.n - zc) / grid_.cell);
          normal += row * row.transpose();
          rhs_x += row * (c.ux / c.n);
          rhs_z += row * (c.uz / c.n);
          ++rows;
        }
      }
      if (rows < 3) continue;
      // Collinear means (a single row or column of occupied cells) leave the
      // gradient across them unknown: the normal matrix is then singular.
      Eigen::FullPivLU<Eigen::Matrix3d> lu(normal);
      lu.setThreshold(1e-6);
      if (lu.rank() < 3) continue;
      const Eigen::Vector3d gx = lu.solve(rhs_x), gz = lu.solve(rhs_z);
      const double dux_dx = gx[1] / grid_.cell, dux_dz = gx[2] / grid_.cell;
      const double duz_dx = gz[1] / grid_.cell, duz_dz = gz[2] / grid_.cell;
      const std::size_t at = out.index(i, k);
      out.e_xx[at] = dux_dx;                       // Eq. 13
      out.e_zz[at] = duz_dz;
      out.e_xz[at] = 0.5 * (dux_dz + duz_dx);
      out.gamma_dot[at] = shear_strain_rate(out.e_xx[at], out.e_zz[at], out.e_xz[at]);  // Eq. 12
    }
  }
  return out;
}

}  // namespace malt::sim
