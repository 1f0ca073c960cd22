// The shear strain rate of the paper's failure-mode analysis (Sec. 3.1,
// Eq. 12-13) on a square grid in a vertical xz plane of the bed.
//
// Grains whose centres lie in a thin slab around the plane are binned by
// cell; each snapshot adds their positions and velocities to the cell sums,
// so a window of snapshots gives each cell a mean position and a mean
// velocity. The velocity gradient at a cell is the least-squares plane
// u = a + b (x - x_c) + c (z - z_c) through the means of the occupied cells
// of its 3 x 3 block (Eigen), and Eq. 13 and Eq. 12 follow from it. Using
// the cells' mean positions, not their centres, makes the gradient exact
// for any linear velocity field, however the grains sit in the cells.
#pragma once
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "engine/particles.hpp"

namespace malt::sim {

/// Where the field is sampled. The paper's grid is 2 mm for 2 mm grains.
struct StrainRateGrid {
  double x_min = 0;           ///< left edge of the first column [m]
  double z_min = 0;           ///< bottom edge of the first row [m]
  double cell = 2e-3;         ///< edge of a square cell [m]
  int nx = 0;                 ///< columns (along x)
  int nz = 0;                 ///< rows (along z)
  double y_plane = 0;         ///< the plane's y [m]
  double half_thickness = 0;  ///< grains with |y - y_plane| <= this are used [m]
  /// Least grain samples (grains x snapshots) for a cell to enter a fit.
  std::uint32_t min_samples = 1;
};

/// Eq. 12-13 per cell, row-major (k * nx + i, k along z). A cell whose
/// 3 x 3 block has no well-posed fit (fewer than three occupied cells, or
/// all on one line) holds NaN in every rate: no grains, no strain rate.
struct StrainRateField {
  StrainRateGrid grid;
  std::vector<double> e_xx;        ///< ∂u_x/∂x [1/s]
  std::vector<double> e_zz;        ///< ∂u_z/∂z [1/s]
  std::vector<double> e_xz;        ///< (∂u_x/∂z + ∂u_z/∂x)/2 [1/s]
  std::vector<double> gamma_dot;   ///< Eq. 12 [1/s]
  std::vector<std::uint32_t> samples;  ///< grain samples binned in the cell
  std::size_t snapshots = 0;       ///< snapshots in the window

  std::size_t index(int i, int k) const { return static_cast<std::size_t>(k) * grid.nx + i; }
  /// Centre of cell (i, k) [m].
  double x_centre(int i) const { return grid.x_min + (i + 0.5) * grid.cell; }
  double z_centre(int k) const { return grid.z_min + (k + 0.5) * grid.cell; }
};

/// Sums over a window of snapshots; field() evaluates Eq. 12-13.
class StrainRateAccumulator {
 public:
  /// The grid must have nx, nz >= 1, cell > 0 and half_thickness >= 0
  /// (see valid_grid); an invalid one accumulates nothing and its field()
  /// has no cells.
  explicit StrainRateAccumulator(const StrainRateGrid& grid);
  StrainRateAccumulator() : StrainRateAccumulator(StrainRateGrid{}) {}  ///< no cells
  static bool valid_grid(const StrainRateGrid& grid);

  /// Adds one snapshot of the grains (positions and velocities).
  void add(const Particles& grains);
  void clear();
  std::size_t snapshots() const { return snapshots_; }
  StrainRateField field() const;
  const StrainRateGrid& grid() const { return grid_; }

  /// A cell's sums over the window: grain samples, and the sums of their
  /// x, z, u_x and u_z. A checkpoint stores them so that a resumed window
  /// ends with the same field bit for bit.
  struct CellSums {
    std::uint32_t n = 0;
    double x = 0, z = 0, ux = 0, uz = 0;
  };
  const std::vector<CellSums>& cell_sums() const { return cells_; }
  /// Puts saved sums back; false (and nothing changed) when their count is
  /// not this grid's.
  bool restore(std::vector<CellSums> sums, std::size_t snapshots);

 private:
  StrainRateGrid grid_;
  bool valid_;
  std::vector<CellSums> cells_;
  std::size_t snapshots_ = 0;
};

/// Eq. 12 from the components of Eq. 13.
inline double shear_strain_rate(double e_xx, double e_zz, double e_xz) {
  const double half_difference = 0.5 * (e_xx - e_zz);
  return std::sqrt(half_difference * half_difference + e_xz * e_xz);
}

}  // namespace malt::sim
