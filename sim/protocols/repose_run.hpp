// The sand pile of Sec. 2.1.2 as one resumable run (`malt-sim repose`):
//   prepare:   grains rained into the cylinder standing on the saucer with
//              μ_gg = 0.3, χ = 0 and settled (PenetrationRun's rain and
//              settle phases, into a RainColumn);
//   relax:     the type's μ_gg and χ switched on (PenetrationRun's relax
//              settings), relaxed for repose.relax_time (paper: 1 s);
//              With repose.saucer_surface "glued", the grains touching the
//              saucer at its end are pinned for the rest of the run
//              (World::pin): a rough base that cannot roll or slide.
//   lift:      the cylinder rises at repose.lift_speed until its lower rim
//              is a cylinder height above the saucer, then it is taken out;
//   discharge: until every grain on the saucer (centre above the saucer's
//              plane and within its radius) has been slower than
//              repose.stop_speed for repose.stop_hold of simulated time,
//              checked every 200 steps; or until repose.discharge_time_max
//              after the lift began (the result then says "not stopped");
//   done:      φ fitted with fit_pile_slope (analysis/pile_slope.hpp).
// Grains that roll off the saucer's edge fall to the floor far below and
// stay in the world: they are excluded by height (a grain whose top is
// below the saucer is not the pile). Removing them would change the grain
// count that checkpoints and prepared beds are checked against.
#pragma once
#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "analysis/pile_slope.hpp"
#include "protocols/penetration_run.hpp"

namespace malt::sim {

enum class ReposePhase : int { prepare = 0, relax = 1, lift = 2, discharge = 3, done = 4 };
const char* repose_phase_name(ReposePhase p);

struct ReposeState {
  ReposePhase phase{ReposePhase::prepare};
  double phase_start{0};    ///< simulated time the phase began [s]
  double lift_start{0};     ///< simulated time the lift began [s]
  double calm_since{-1};    ///< since when the saucer's grains are all slower than stop_speed (-1: not calm) [s]
  bool stopped{false};      ///< the discharge stopped (false: discharge_time_max reached first)
  double max_speed{0};      ///< fastest grain on the saucer at the stop criterion's last check [m/s]
  double next_frame{0};     ///< next VTK frame while discharging (simulated time) [s]
  long frames{0};           ///< VTK frames written so far
};

struct ReposeHooks {
  std::function<void(const World&, const ReposeState&)> on_progress;  ///< about every 1000 steps
  /// A VTK frame is due: at the end of the rain, of the relaxation, of the
  /// lift, every repose.vtk_every_s while discharging, and at the end.
  std::function<void(const World&, const ReposeState&, const char* label)> on_frame;
};

class ReposeRun {
 public:
  /// `scene` has a [repose] section (scene.repose.present).
  explicit ReposeRun(const Scene& scene);
  /// A fresh run: walls in place, grains rained into the cylinder.
  void start();
  RunStatus run(const std::atomic<bool>& stop, const ReposeHooks& hooks, std::string& error);

  World& world() { return prep_.world(); }
  const World& world() const { return prep_.world(); }
  PenetrationRun& preparation() { return prep_; }
  const PenetrationRun& preparation() const { return prep_; }
  ReposeState& state() { return state_; }
  const ReposeState& state() const { return state_; }
  const Scene& scene() const { return scene_; }

  /// The walls as the scene puts them at the start (cylinder on the saucer,
  /// standing), centred in the box.
  Walls initial_walls() const;
  /// The surface-grain rule's settings from [repose] (axis, bins, range;
  /// grains whose top is below the saucer are excluded).
  PileSurfaceSettings surface_settings() const;
  PileSlope fit() const { return fit_pile_slope(world().particles(), surface_settings()); }
  /// Grains whose centre is above the saucer's plane and within its radius
  /// (pinned grains included).
  long grains_on_saucer() const;
  /// The fastest of those now, pinned grains left out (they do not move)
  /// [m/s] (state().max_speed is the value the stop criterion last saw,
  /// updated only while discharging).
  double fastest_on_saucer() const;
  /// Stable ids of the grains touching the saucer now: centre less than its
  /// radius above the saucer's plane, within the saucer's radius (what a
  /// glued saucer pins at the end of the relaxation).
  std::vector<std::uint32_t> grains_touching_saucer() const;
  /// Grains pinned by a glued saucer (0 before the lift or on a smooth one).
  long pinned() const { return static_cast<long>(world().pinned().size()); }

 private:
  void begin(ReposePhase p, const ReposeHooks& hooks, const char* frame_label);
  void check_discharge(const ReposeHooks& hooks);

  Scene scene_;
  PenetrationRun prep_;
  ReposeState state_;
};

}  // namespace malt::sim
