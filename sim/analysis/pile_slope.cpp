#include "analysis/pile_slope.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <limits>

namespace malt::sim {

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Line {
  bool ok = false;
  double intercept = 0, slope = 0, rms = 0;
};

// Least squares z = a + b ρ (Eigen's QR, well posed for >= 2 distinct ρ).
Line fit_line(const std::vector<double>& rho, const std::vector<double>& z) {
  Line out;
  const Eigen::Index n = static_cast<Eigen::Index>(rho.size());
  if (n < 3) return out;
  Eigen::MatrixXd a(n, 2);
  Eigen::VectorXd b(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    a(k, 0) = 1.0;
    a(k, 1) = rho[static_cast<std::size_t>(k)];
    b(k) = z[static_cast<std::size_t>(k)];
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(a);
  if (qr.rank() < 2) return out;
  const Eigen::Vector2d c = qr.solve(b);
  out.ok = true;
  out.intercept = c[0];
  out.slope = c[1];
  out.rms = std::sqrt((a * c - b).squaredNorm() / static_cast<double>(n));
  return out;
}

}  // namespace

bool valid_pile_settings(const PileSurfaceSettings& s) {
  return std::isfinite(s.axis_x) && std::isfinite(s.axis_y) && std::isfinite(s.bin_width) && s.bin_width > 0 &&
         s.sectors >= 1 && std::isfinite(s.fit_from) && std::isfinite(s.fit_to) && s.fit_from >= 0 &&
         s.fit_to > s.fit_from && !std::isnan(s.z_floor);
}

PileSlope fit_pile_slope(const Particles& grains, const PileSurfaceSettings& s) {
  PileSlope out;
  if (!valid_pile_settings(s)) return out;
  const auto bins = static_cast<std::size_t>(std::ceil(s.fit_to / s.bin_width));
  const auto sectors = static_cast<std::size_t>(s.sectors);
  const std::size_t none = std::numeric_limits<std::size_t>::max();
  std::vector<std::size_t> top(bins * sectors, none);  // the highest grain of each cell
  for (std::size_t p = 0; p < grains.size(); ++p) {
    const double dx = grains.x[p].x() - s.axis_x, dy = grains.x[p].y() - s.axis_y;
    const double rho = std::hypot(dx, dy);
    const double z_top = grains.x[p].z() + grains.r[p];
    if (!(rho < s.fit_to) || !(z_top >= s.z_floor)) continue;  // also drops NaN
    const auto bin = static_cast<std::size_t>(rho / s.bin_width);
    double turn = std::atan2(dy, dx) / (2 * kPi);  // (-1/2, 1/2]
    if (turn < 0) turn += 1;
    const auto sector = std::min(sectors - 1, static_cast<std::size_t>(turn * static_cast<double>(sectors)));
    std::size_t& best = top[sector * bins + bin];
    if (best == none || z_top > grains.x[best].z() + grains.r[best]) best = p;
  }
  std::vector<double> all_rho, all_z;
  out.sector_phi_deg.assign(sectors, std::numeric_limits<double>::quiet_NaN());
  for (std::size_t sector = 0; sector < sectors; ++sector) {
    std::vector<double> rho, z;
    for (std::size_t bin = 0; bin < bins; ++bin) {
      const std::size_t p = top[sector * bins + bin];
      if (p == none) continue;
      const double r = std::hypot(grains.x[p].x() - s.axis_x, grains.x[p].y() - s.axis_y);
      if (r < s.fit_from) continue;
      rho.push_back(r);
      z.push_back(grains.x[p].z() + grains.r[p]);
    }
    const Line line = fit_line(rho, z);
    if (line.ok) out.sector_phi_deg[sector] = std::atan(-line.slope) * 180 / kPi;
    all_rho.insert(all_rho.end(), rho.begin(), rho.end());
    all_z.insert(all_z.end(), z.begin(), z.end());
  }
  const Line line = fit_line(all_rho, all_z);
  if (!line.ok) return out;
  out.ok = true;
  out.phi_deg = std::atan(-line.slope) * 180 / kPi;
  out.intercept = line.intercept;
  out.rms_residual = line.rms;
  out.points = all_rho.size();
  out.surface_rho = std::move(all_rho);
  out.surface_z = std::move(all_z);
  return out;
}

}  // namespace malt::sim
