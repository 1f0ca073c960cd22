// The strain-rate field of a penetration run, window by window (Sec. 3.1,
// Eq. 12-13, Fig. 5), and the failure mode classified from each window
// (analysis/failure_mode.hpp).
//
// The grid lies in the central xz plane (y = the intruder's axis), spans
// the box in x, centred on the axis, and reaches from the floor to well
// above the free surface. The tip's travel from depth 0 to target_depth is
// cut into windows of window_depth, the last one ending at target_depth
// (the paper's field is "at the final penetration state"); within a window
// the grains' velocities are sampled every every_steps steps and averaged.
// The run's measured failure mode is the last window's.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "analysis/failure_mode.hpp"
#include "analysis/strain_rate.hpp"
#include "scene/scene.hpp"

namespace malt::sim {

/// One finished window: the field's γ̇ (NaN where there was no fit), the
/// samples per cell and the verdict, kept for the run's results.
struct StrainRateWindow {
  int index{0};
  double depth_from{0}, depth_to{0};  ///< tip depth at the window's ends [m]
  double time{0};                     ///< simulated time at its end [s]
  std::size_t snapshots{0};
  StrainRateGrid grid;
  std::vector<double> gamma_dot;         ///< Eq. 12 per cell, row-major along x [1/s]
  std::vector<std::uint32_t> samples;    ///< grain samples per cell
  FailureRule rule;
  FailureVerdict verdict;
  /// The surface reach (FailureVerdict::surface_reach) with the threshold
  /// halved and doubled: how much the verdict hangs on the threshold.
  double reach_half_threshold{-1}, reach_double_threshold{-1};
};

/// The probe's progress, part of a run's state (and of its checkpoint).
struct StrainRateProgress {
  bool active{false};             ///< the scene asked for it and the penetration has begun
  int window{0};                  ///< the window now being summed
  double window_from{0};          ///< its first depth [m]
  double window_to{0};            ///< its last depth [m]
  StrainRateAccumulator sums;     ///< the current window's sums
  std::vector<StrainRateWindow> done;  ///< finished windows, in order
};

/// The grid of a run whose bed surface is at `surface_height`.
StrainRateGrid strain_rate_grid(const Scene& s, double surface_height);

/// The window boundaries: window k covers [window_start(k), window_start(k+1)).
int strain_rate_window_count(const Scene& s);
double strain_rate_window_start(const Scene& s, int k);

/// Starts the probe at the beginning of the penetration.
void start_strain_rate(const Scene& s, double surface_height, StrainRateProgress& p);

/// The rule of analysis/failure_mode.hpp for the tool at `tip` with its tip
/// `depth` below the surface: the tool's half width where it crosses the
/// surface, its axis, the threshold of the scene.
FailureRule strain_rate_rule(const Scene& s, const Vec3& tip, double depth);

/// Closes the current window into p.done and opens the next; returns the
/// closed window's full field (all of Eq. 13's components, for output).
StrainRateField close_strain_rate_window(const Scene& s, const Vec3& tip, double depth, double time,
                                         StrainRateProgress& p);

/// -1 when no window has a verdict, else the last window's: 0 general, 1 punching.
int measured_failure_mode(const StrainRateProgress& p);

}  // namespace malt::sim
