// Eq. 10: k is the least-squares slope of F_model against F_DEM. Both forces
// vanish at the surface, so the line goes through the origin:
//   F_model ≈ k F_DEM,  k = Σ F_DEM F_model / Σ F_DEM².
// R² = 1 - Σ (F_model - k F_DEM)² / Σ (F_model - mean F_model)².
#pragma once
#include <cstddef>
#include <vector>

namespace malt::validate {

struct Fit {
  double k{0};
  double r_squared{0};
  std::size_t samples{0};
  bool ok{false};  ///< false when there are fewer than 2 samples or no signal
};

Fit fit_through_origin(const std::vector<double>& f_dem, const std::vector<double>& f_model);

}  // namespace malt::validate
