#include "validate/regression.hpp"

#include <Eigen/Dense>
#include <cmath>

namespace malt::validate {

Fit fit_through_origin(const std::vector<double>& f_dem, const std::vector<double>& f_model) {
  Fit fit;
  const std::size_t n = f_dem.size();
  if (n != f_model.size() || n < 2) return fit;
  const Eigen::Map<const Eigen::VectorXd> x(f_dem.data(), static_cast<Eigen::Index>(n));
  const Eigen::Map<const Eigen::VectorXd> y(f_model.data(), static_cast<Eigen::Index>(n));
  if (!(x.squaredNorm() > 0)) return fit;
  // One-column least squares, solved by QR (well-conditioned even when the
  // forces span many decades).
  const Eigen::VectorXd k = x.colPivHouseholderQr().solve(y);
  fit.k = k(0);
  const double ss_res = (y - fit.k * x).squaredNorm();
  const double ss_tot = (y.array() - y.mean()).matrix().squaredNorm();
  fit.r_squared = ss_tot > 0 ? 1.0 - ss_res / ss_tot : 0.0;
  fit.samples = n;
  fit.ok = std::isfinite(fit.k) && std::isfinite(fit.r_squared);
  return fit;
}

}  // namespace malt::validate
