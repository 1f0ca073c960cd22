// The paper's protocol as one resumable run (Sec. 2.1):
//   settle:    grains rained from a loose lattice settle with μ_gg = 0.3,
//              χ = 0 and no cohesion until the fastest is slower than
//              settle_speed;
//   relax:     the type's μ_gg, χ, C and effects switched on, relaxed;
//   penetrate: the intruder is driven down at constant velocity from just
//              above the surface; the mean force over each Δz of travel is a
//              sample; with [strain_rate] on, the strain-rate field is summed
//              window by window (strain_rate_probe.hpp);
//   done.
// Every step can be interrupted; the state (world + this run's progress) is
// what a checkpoint stores, so a resumed run continues bit for bit.
#pragma once
#include <array>
#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "engine/world.hpp"
#include "protocols/bed_analysis.hpp"
#include "protocols/strain_rate_probe.hpp"
#include "scene/scene.hpp"

namespace malt::sim {

enum class Phase : int { settle = 0, relax = 1, penetrate = 2, done = 3 };
const char* phase_name(Phase p);

struct Sample {
  double time{0};    ///< simulated time at the end of the window [s]
  double depth{0};   ///< tip depth below the surface [m]
  Vec3 force{Vec3::Zero()};  ///< mean force of the grains on the intruder over the window [N]
};

struct RunState {
  Phase phase{Phase::settle};
  double phase_start{0};          ///< simulated time the phase began [s]
  double settle_min_time{0};      ///< a settle phase lasts at least the fall time [s]
  BedMeasure bed;                 ///< measured when settling ended, then after relaxing
  double next_sample_depth{0};    ///< [m]
  Vec3 force_sum{Vec3::Zero()};   ///< over the current sample window [N]
  long force_steps{0};
  std::vector<Sample> samples;
  double next_snapshot_depth{0};  ///< next VTK snapshot [m]
  bool settled{false};            ///< false: settle_time_max reached first
  StrainRateProgress strain;      ///< the strain-rate windows, when the scene asks for them
};

enum class RunStatus { done, interrupted, failed };

/// What one phase cost this process: a measurement, not state (not in
/// checkpoints; a resumed run counts from its resumption).
struct PhaseCost {
  long steps{0};
  long rebuilds{0};           ///< of the neighbour lists
  double seconds{0};          ///< wall time of its steps, rebuilds and the protocol's work included [s]
  BuildTimes rebuild;         ///< of which the rebuilds, by stage [s]
  double output_seconds{0};   ///< the progress hook (checkpoints, the last good state, the progress line) [s]
  std::size_t grains{0};      ///< at its last step
};
using PhaseCosts = std::array<PhaseCost, 3>;  ///< settle (the rain included), relax, penetrate

/// Where the rain falls when not over the whole box: the lattice sites of a
/// vertical column (the sand pile's cylinder), from a base height up.
struct RainColumn {
  double axis_x{0}, axis_y{0};  ///< [m]
  double radius{0};             ///< grain centres stay this close to the axis, less a grain [m]
  double base{0};               ///< the surface the grains fall onto (the saucer) [m]
};

struct RunHooks {
  std::function<void(const Sample&)> on_sample;             ///< each new sample (live publication)
  std::function<void(const World&, const RunState&)> on_progress;  ///< called about every 1000 steps
  std::function<void(const World&, const RunState&)> on_depth_snapshot;  ///< every vtk_every_depth
  /// Each finished strain-rate window, with its full field (Eq. 13's components).
  std::function<void(const StrainRateWindow&, const StrainRateField&)> on_strain_window;
};

class PenetrationRun {
 public:
  explicit PenetrationRun(const Scene& scene);
  /// A fresh run: rains the grains (over the whole box, or into `column`).
  void start(const RainColumn* column = nullptr);
  /// Runs until done (or until the phase `until` begins), `stop` becomes
  /// true (interrupted) or the engine fails.
  RunStatus run(const std::atomic<bool>& stop, const RunHooks& hooks, std::string& error,
                Phase until = Phase::done);

  World& world() { return world_; }
  const World& world() const { return world_; }
  RunState& state() { return state_; }
  const RunState& state() const { return state_; }
  const Scene& scene() const { return scene_; }
  const PhaseCosts& phase_costs() const { return costs_; }
  /// Effects and grain parameters the engine uses in the current phase.
  void apply_phase_settings();
  /// After a prepared bed was loaded (phase penetrate, no samples): puts this
  /// run's intruder above it and starts the penetration afresh.
  void restart_penetration();
  double depth() const;

 private:
  bool step_settle();
  bool step_relax();
  bool step_penetrate(const RunHooks& hooks);
  void step_strain_rate(const RunHooks& hooks, double z);
  void begin_penetration();

  Scene scene_;
  World world_;
  RunState state_;
  PhaseCosts costs_;
};

}  // namespace malt::sim
