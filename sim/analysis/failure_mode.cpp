#include "analysis/failure_mode.hpp"

#include <cmath>
#include <vector>

namespace malt::sim {

bool valid_failure_rule(const FailureRule& r) {
  return std::isfinite(r.threshold) && r.threshold > 0 && std::isfinite(r.axis_x) && std::isfinite(r.half_width) &&
         r.half_width > 0 && std::isfinite(r.tip_z) && std::isfinite(r.reach) && r.reach >= 0;
}

FailureVerdict classify_failure(const StrainRateField& f, const FailureRule& rule) {
  FailureVerdict out;
  const int nx = f.grid.nx, nz = f.grid.nz;
  const std::size_t cells = static_cast<std::size_t>(nx > 0 ? nx : 0) * static_cast<std::size_t>(nz > 0 ? nz : 0);
  if (!valid_failure_rule(rule) || cells == 0 || f.gamma_dot.size() != cells || f.samples.size() != cells) return out;
  out.ok = true;
  const double cell = f.grid.cell;
  auto high = [&](int i, int k) { return f.gamma_dot[f.index(i, k)] >= rule.threshold; };  // NaN: false
  // Rule 2: seeds next to the intruder, then an 8-connected flood fill.
  std::vector<char> in_region(cells, 0);
  std::vector<int> stack;
  for (int k = 0; k < nz; ++k) {
    for (int i = 0; i < nx; ++i) {
      const bool near = std::abs(f.x_centre(i) - rule.axis_x) <= rule.half_width + 2 * cell &&
                        f.z_centre(k) >= rule.tip_z - 2 * cell;
      if (near && high(i, k)) {
        in_region[f.index(i, k)] = 1;
        stack.push_back(static_cast<int>(f.index(i, k)));
      }
    }
  }
  while (!stack.empty()) {
    const int c = stack.back();
    stack.pop_back();
    const int i = c % nx, k = c / nx;
    for (int dk = -1; dk <= 1; ++dk) {
      for (int di = -1; di <= 1; ++di) {
        const int ii = i + di, kk = k + dk;
        if (ii < 0 || ii >= nx || kk < 0 || kk >= nz) continue;
        const std::size_t n = f.index(ii, kk);
        if (in_region[n] || !high(ii, kk)) continue;
        in_region[n] = 1;
        stack.push_back(static_cast<int>(n));
      }
    }
  }
  for (char c : in_region) out.region_cells += static_cast<std::size_t>(c);
  // Rules 3 and 4: where the region meets each column's free surface.
  const double width = 2 * rule.half_width;
  for (int i = 0; i < nx; ++i) {
    int top = -1;
    for (int k = nz - 1; k >= 0 && top < 0; --k) {
      if (f.samples[f.index(i, k)] > 0) top = k;
    }
    if (top < 0) continue;
    const bool reaches = in_region[f.index(i, top)] || (top > 0 && in_region[f.index(i, top - 1)]);
    if (!reaches) continue;
    const double beyond = (std::abs(f.x_centre(i) - rule.axis_x) - rule.half_width) / width;
    if (beyond > out.surface_reach) out.surface_reach = beyond;
  }
  out.general = out.surface_reach >= rule.reach;
  return out;
}

}  // namespace malt::sim
