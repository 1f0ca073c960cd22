#include "io/saved_run.hpp"

#include <cmath>
#include <cstdio>

namespace malt::sim {
namespace {

// No length of a scene reaches this (its keys stop at 100 m), so a saved
// depth, height or position beyond it was not made by a run [m].
constexpr double kMaxLength = 1e3;
// Nor a speed of the intruder beyond the scene's largest (penetration.velocity) [m/s].
constexpr double kMaxIntruderSpeed = 100.0;
// Nor a grain's speed beyond 100 times that: a grain so fast has blown up,
// and one step would throw it far out of the box [m/s].
constexpr double kMaxGrainSpeed = 1e4;

std::string fmt(const char* format, double a, double b = 0, double c = 0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, format, a, b, c);
  return buf;
}

bool finite(const Vec3& v) { return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z()); }
bool finite(const V3<double>& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool finite(const PairHistory& h) { return finite(h.shear) && finite(h.roll) && std::isfinite(h.twist); }
bool length(double x) { return std::isfinite(x) && std::fabs(x) <= kMaxLength; }

std::string check_state(const SavedRun& s) {
  const RunState& st = s.state;
  if (!(std::isfinite(s.time) && s.time >= 0) || s.steps < 0)
    return fmt("clock: time %g s, step %g (both must be finite and >= 0)", s.time, static_cast<double>(s.steps));
  if (!(std::isfinite(st.phase_start) && st.phase_start >= 0 && st.phase_start <= s.time))
    return fmt("phase start %g s is not in [0, %g] (the clock)", st.phase_start, s.time);
  if (!(std::isfinite(st.settle_min_time) && st.settle_min_time >= 0))
    return fmt("settle time %g s must be finite and >= 0", st.settle_min_time);
  const BedMeasure& b = st.bed;
  if (!(b.packing_fraction >= 0 && b.packing_fraction <= 1) || !(length(b.surface_height) && b.surface_height >= 0) ||
      !(std::isfinite(b.max_speed) && b.max_speed >= 0))
    return fmt("bed measure (packing %g, surface %g m, max speed %g m/s) is not physical", b.packing_fraction,
               b.surface_height, b.max_speed);
  if (!length(st.next_sample_depth) || !(length(st.next_snapshot_depth) && st.next_snapshot_depth >= 0))
    return fmt("next sample depth %g m or next snapshot depth %g m is out of range", st.next_sample_depth,
               st.next_snapshot_depth);
  if (!finite(st.force_sum) || st.force_steps < 0)
    return "the force sum of the current sample is not finite, or its step count is negative";
  for (std::size_t k = 0; k < st.samples.size(); ++k) {
    const Sample& x = st.samples[k];
    if (!std::isfinite(x.time) || !length(x.depth) || !finite(x.force))
      return fmt("sample %g: time, depth or force is not finite", static_cast<double>(k));
  }
  const IntruderState& in = s.intruder;
  const bool penetrating = st.phase == Phase::penetrate || st.phase == Phase::done;
  if (in.present != penetrating)
    return std::string("the intruder is ") + (in.present ? "present" : "absent") + " in phase " + phase_name(st.phase);
  if (!(length(in.apex.x()) && length(in.apex.y()) && length(in.apex.z())) || !finite(in.velocity) ||
      in.velocity.norm() > kMaxIntruderSpeed || !finite(in.force))
    return "the intruder's position, velocity or force is not finite or out of range";
  return "";
}

std::string check_grains(const SavedRun& s, const Scene& scene) {
  const std::size_t n = s.x.size();
  if (static_cast<long>(n) != scene.bed.particles)
    return fmt("%g grains, the scene's bed has %g", static_cast<double>(n), static_cast<double>(scene.bed.particles));
  // The radii the scene can draw (the same products as grain_radii()).
  double r_min = INFINITY, r_max = 0;
  for (double d : scene.bed.diameters) {
    r_min = std::fmin(r_min, 0.5 * d * scene.bed.diameter_scale);
    r_max = std::fmax(r_max, 0.5 * d * scene.bed.diameter_scale);
  }
  const Domain& box = scene.world.domain;
  std::vector<bool> seen(n, false);
  for (std::size_t i = 0; i < n; ++i) {
    const std::string who = "grain " + std::to_string(i) + " (id " + std::to_string(s.id[i]) + "): ";
    if (s.id[i] >= n || seen[s.id[i]])
      return who + (s.id[i] >= n ? "id out of range" : "id used twice") + " (ids are 0.." + std::to_string(n - 1) + ")";
    seen[s.id[i]] = true;
    if (!(s.r[i] >= r_min && s.r[i] <= r_max))
      return who + fmt("radius %g m is outside the scene's radii [%g, %g] m", s.r[i], r_min, r_max);
    const Vec3& x = s.x[i];
    // The engine keeps every centre wrapped into the periodic box, above the floor.
    if (!(x.x() >= 0 && x.x() < box.lx && x.y() >= 0 && x.y() < box.ly && x.z() >= 0 && x.z() <= kMaxLength))
      return who + fmt("centre (%g, %g, %g) m is outside the box", x.x(), x.y(), x.z());
    if (!finite(s.v[i]) || !finite(s.w[i]) || !finite(s.f[i]) || !finite(s.t[i]) || !finite(s.x_at_build[i]))
      return who + "velocity, spin, force, torque or last-rebuild position is not finite";
    if (!(s.v[i].norm() <= kMaxGrainSpeed))
      return who + fmt("speed %g m/s is beyond %g m/s", s.v[i].norm(), kMaxGrainSpeed);
    if (!finite(s.floor[i]) || !finite(s.intruder_contact[i])) return who + "a wall contact's history is not finite";
  }
  return "";
}

std::string check_lists(const SavedRun& s) {
  const std::size_t n = s.x.size();
  const std::vector<std::uint32_t>& off = s.offsets;
  if (off.size() != n + 1 || off.front() != 0 || off.back() != s.entries.size())
    return "neighbour lists: " + std::to_string(off.size()) + " offsets for " + std::to_string(n) + " grains, from " +
           std::to_string(off.empty() ? 0 : off.front()) + " to " + std::to_string(off.empty() ? 0 : off.back()) +
           " (must be " + std::to_string(n + 1) + ", from 0 to the " + std::to_string(s.entries.size()) + " entries)";
  // Every offset in order and within the entries before any entry is read.
  for (std::size_t i = 0; i < n; ++i) {
    if (off[i + 1] > s.entries.size())
      return "neighbour lists: offset " + std::to_string(i + 1) + " (" + std::to_string(off[i + 1]) +
             ") is beyond the " + std::to_string(s.entries.size()) + " entries";
    if (off[i + 1] < off[i])
      return "neighbour lists: offset " + std::to_string(i + 1) + " (" + std::to_string(off[i + 1]) +
             ") is below the one before it (" + std::to_string(off[i]) + ")";
  }
  for (std::size_t i = 0; i < n; ++i) {
    for (std::uint32_t k = off[i]; k < off[i + 1]; ++k) {
      const NeighborEntry& e = s.entries[k];
      // Half lists: each pair once, in the list of the grain with the smaller
      // stable id (neighbor_list.hpp); this also rules out a grain paired with itself.
      if (e.j >= n || !(s.id[i] < s.id[e.j]))
        return "neighbour entry " + std::to_string(k) + " of grain " + std::to_string(i) + ": partner " +
               std::to_string(e.j) + (e.j >= n ? " is out of range" : " is not a grain of larger id");
      if (!finite(e.h)) return "neighbour entry " + std::to_string(k) + ": its history is not finite";
    }
  }
  for (std::size_t k = 0; k < s.pinned.size(); ++k)
    if (s.pinned[k] >= n || (k > 0 && s.pinned[k] <= s.pinned[k - 1]))
      return "pinned grain " + std::to_string(s.pinned[k]) + " is not a grain id (0.." + std::to_string(n - 1) +
             ") in ascending order";
  return "";
}

bool same_grid(const StrainRateGrid& a, const StrainRateGrid& b) {
  return a.x_min == b.x_min && a.z_min == b.z_min && a.cell == b.cell && a.nx == b.nx && a.nz == b.nz &&
         a.y_plane == b.y_plane && a.half_thickness == b.half_thickness && a.min_samples == b.min_samples;
}

/// The strain-rate probe's progress: on the grid this scene and this bed
/// give, a window the scene has, finite sums and fields of the grid's size.
std::string check_strain_rate(const SavedRun& s, const Scene& scene) {
  const StrainRateProgress& p = s.state.strain;
  const bool begun = s.state.phase == Phase::penetrate || s.state.phase == Phase::done;
  if (!scene.strain_rate.enabled || !begun) {
    if (p.active || !p.done.empty()) return "strain-rate windows in a run whose scene has none yet";
    return "";
  }
  const StrainRateGrid grid = strain_rate_grid(scene, s.state.bed.surface_height);
  const int windows = strain_rate_window_count(scene);
  if (p.active && (!same_grid(p.sums.grid(), grid) || p.window < 0 || p.window >= windows ||
                   !length(p.window_from) || !length(p.window_to)))
    return "the strain-rate window in progress does not match the scene's grid or windows";
  for (const StrainRateAccumulator::CellSums& c : p.sums.cell_sums())
    if (!std::isfinite(c.x) || !std::isfinite(c.z) || !std::isfinite(c.ux) || !std::isfinite(c.uz))
      return "a strain-rate sum is not finite";
  if (p.done.size() > static_cast<std::size_t>(windows))
    return fmt("%g strain-rate windows, the scene has %g", static_cast<double>(p.done.size()), windows);
  const std::size_t cells = static_cast<std::size_t>(grid.nx) * static_cast<std::size_t>(grid.nz);
  for (std::size_t k = 0; k < p.done.size(); ++k) {
    const StrainRateWindow& w = p.done[k];
    if (w.index != static_cast<int>(k) || !same_grid(w.grid, grid) || w.gamma_dot.size() != cells ||
        w.samples.size() != cells || !length(w.depth_from) || !length(w.depth_to) || !std::isfinite(w.time))
      return fmt("strain-rate window %g does not match the scene's grid", static_cast<double>(k));
    for (double g : w.gamma_dot)
      if (!(std::isnan(g) || (std::isfinite(g) && g >= 0)))
        return fmt("strain-rate window %g: a strain rate is infinite or negative", static_cast<double>(k));
  }
  return "";
}

}  // namespace

std::string check_saved_run(const SavedRun& saved, const Scene& scene) {
  std::string why = check_state(saved);
  if (why.empty()) why = check_strain_rate(saved, scene);
  if (why.empty()) why = check_grains(saved, scene);
  if (why.empty()) why = check_lists(saved);
  return why;
}

}  // namespace malt::sim
