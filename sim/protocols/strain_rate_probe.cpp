#include "protocols/strain_rate_probe.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace malt::sim {

StrainRateGrid strain_rate_grid(const Scene& s, double surface_height) {
  const StrainRateSpec& sr = s.strain_rate;
  StrainRateGrid g;
  g.cell = sr.cell;
  const double lx = s.bed.size_x;
  g.nx = std::max(3, static_cast<int>(std::floor(lx / sr.cell)));
  g.x_min = 0.5 * lx - 0.5 * g.nx * sr.cell;  // centred on the axis (the box's middle)
  g.z_min = 0;
  // The surface heaves in general failure: room for a third of the bed's
  // height above it, and three cells more.
  g.nz = std::max(3, static_cast<int>(std::ceil(1.33 * std::fmax(surface_height, 0.0) / sr.cell)) + 3);
  g.y_plane = 0.5 * s.bed.size_y;
  g.half_thickness = sr.half_thickness;
  g.min_samples = 1;
  return g;
}

int strain_rate_window_count(const Scene& s) {
  const double n = std::ceil(s.penetration.target_depth / s.strain_rate.window_depth - 1e-9);
  return static_cast<int>(std::clamp(n, 1.0, static_cast<double>(kMaxStrainWindows)));
}

double strain_rate_window_start(const Scene& s, int k) {
  const int n = strain_rate_window_count(s);
  return std::fmax(0.0, s.penetration.target_depth - (n - k) * s.strain_rate.window_depth);
}

void start_strain_rate(const Scene& s, double surface_height, StrainRateProgress& p) {
  p = StrainRateProgress{};
  if (!s.strain_rate.enabled) return;
  p.active = true;
  p.window = 0;
  p.window_from = strain_rate_window_start(s, 0);
  p.window_to = strain_rate_window_start(s, 1);
  p.sums = StrainRateAccumulator(strain_rate_grid(s, surface_height));
}

FailureRule strain_rate_rule(const Scene& s, const Vec3& tip, double depth) {
  const IntruderGeometry& tool = s.penetration.intruder;
  const double l = tool.base_half_width;
  FailureRule rule;
  rule.threshold = s.strain_rate.threshold_factor * s.penetration.velocity / (2 * l);
  rule.axis_x = tip.x();
  // In the xz plane every shape's tip is a wedge of half-angle Θ (the
  // prism's ridge runs along y), then the body of half width l.
  rule.half_width = std::fmax(std::fmin(l, std::fmax(depth, 0.0) * std::tan(tool.tip_half_angle)),
                              0.5 * s.strain_rate.cell);
  rule.tip_z = tip.z();
  rule.reach = s.strain_rate.reach;
  return rule;
}

StrainRateField close_strain_rate_window(const Scene& s, const Vec3& tip, double depth, double time,
                                         StrainRateProgress& p) {
  StrainRateField field = p.sums.field();
  StrainRateWindow w;
  w.index = p.window;
  w.depth_from = p.window_from;
  w.depth_to = depth;
  w.time = time;
  w.snapshots = field.snapshots;
  w.grid = field.grid;
  w.gamma_dot = field.gamma_dot;
  w.samples = field.samples;
  w.rule = strain_rate_rule(s, tip, depth);
  w.verdict = classify_failure(field, w.rule);
  FailureRule half = w.rule, twice = w.rule;
  half.threshold *= 0.5;
  twice.threshold *= 2.0;
  w.reach_half_threshold = classify_failure(field, half).surface_reach;
  w.reach_double_threshold = classify_failure(field, twice).surface_reach;
  p.done.push_back(std::move(w));
  p.sums.clear();
  ++p.window;
  p.window_from = strain_rate_window_start(s, p.window);
  p.window_to = strain_rate_window_start(s, p.window + 1);  // the last one ends at target_depth
  if (p.window >= strain_rate_window_count(s)) p.active = false;
  return field;
}

int measured_failure_mode(const StrainRateProgress& p) {
  for (auto w = p.done.rbegin(); w != p.done.rend(); ++w)
    if (w->verdict.ok) return w->verdict.general ? 0 : 1;
  return -1;
}

}  // namespace malt::sim
