// A scene file (TOML) names everything a run needs: the bed, the grains and
// their effects, the intruder, the protocol and the output. See
// sim/scenes/*.toml for examples and docs/simulator.md for every key.
#pragma once
#include <string>
#include <vector>

#include "engine/world.hpp"
#include "geometry/intruder_surface.hpp"

namespace malt::sim {

/// The rain lattice's pitch in largest grain radii: grains start this far
/// apart (protocols/penetration_run.cpp).
constexpr double kRainLatticePitch = 2.2;
/// A box side must hold this many of the largest grains side by side
/// (scene files are checked against it; see scene.cpp for why).
constexpr double kMinGrainsAcross = 2.0;

struct BedSpec {
  double size_x{0.04}, size_y{0.04};  ///< periodic extent [m]
  long particles{2000};               ///< grains rained in [-]
  std::vector<double> diameters{1.7e-3, 2.0e-3, 2.3e-3};  ///< before scaling [m]
  std::vector<double> number_ratio{1, 2, 1};               ///< [-]
  double diameter_scale{1.0};         ///< multiplies every diameter [-]
};

struct PreparationSpec {
  /// While raining and settling, the paper uses μ_gg = 0.3 and χ = 0 (then
  /// switches to the type's values and relaxes).
  double rain_friction{0.3};
  double rain_rolling_shape{0.0};
  double settle_time_max{1.0};        ///< give up settling after this much simulated time [s]
  double settle_speed{0.005};         ///< settled when the fastest grain is slower than this [m/s]
  double relax_time{0.05};            ///< after switching to the type's parameters [s]
};

struct PenetrationSpec {
  IntruderGeometry intruder;
  double velocity{0.05};       ///< downwards [m/s] (the paper: 50 mm/s)
  double start_gap{0.002};     ///< tip above the free surface at the start [m]
  double target_depth{0.02};   ///< stop when the tip is this deep [m]
  double sample_dz{0.0005};    ///< a sample every Δz of travel [m]
  /// A cost saver: grains farther than this many intruder widths (2 l)
  /// from the intruder's axis when the penetration starts are frozen
  /// (World::pin) for all of it. 0: none. Its error and saving are
  /// measured in docs/sim-accuracy.md [-]
  double freeze_beyond{0};
};

/// The shear strain-rate field of Sec. 3.1 (Eq. 12-13) during penetration,
/// and the failure mode classified from it (analysis/failure_mode.hpp).
/// Off unless the scene asks: it then costs nothing.
struct StrainRateSpec {
  bool enabled{false};
  double cell{0};            ///< grid cell [m]; 0: the paper's 2 mm times bed.diameter_scale
  double half_thickness{0};  ///< grains within this of the central xz plane are used [m]; 0: one cell
  double window_depth{0};    ///< a field per this much tip travel, the last ending at target_depth [m]; 0: two cells
  int every_steps{20};       ///< a velocity snapshot every this many steps [-]
  /// A cell is "high" when γ̇ >= threshold_factor × v / (2 l): the tool's
  /// speed over its width, the strain rate a grain beside it sees [-].
  double threshold_factor{1.0};
  double reach{0.5};         ///< general failure: the high region meets the surface this many widths beyond the edge [-]
};

/// A run writes at most this many strain-rate windows (one VTK file each).
constexpr long kMaxStrainWindows = 500;

struct OutputSpec {
  std::string directory{"out/sim"};  ///< results, checkpoints, VTK; never empty, relative to the working directory
  std::string lcm_url;               ///< also publish live (e.g. udpm://...?ttl=0), empty: log file only
  double vtk_every_depth{0};         ///< a VTK snapshot every this much depth [m] (0: none)
  double checkpoint_every_s{60};     ///< wall-clock seconds between checkpoints [s] (0: every ~1000 steps)
  std::string vtk_every_depth_where; ///< "file:line: " of that key, for the runner's bound on VTK files
};

/// The sand pile of `malt-sim repose` (Sec. 2.1.2): [repose]. Lengths in
/// metres; a key left out takes the default named in docs/simulator.md,
/// scaled with the mean grain diameter d (parse_scene fills them in).
struct Scene;
/// The saucer the pile stands on: "smooth" (the flat disk alone) or
/// "glued" (the grains touching it at the end of the relaxation are pinned
/// for the rest of the run, a rough fixed layer; the paper does not say
/// which its saucer is, Sec. 2.1.2).
enum class SaucerSurface { smooth, glued };
struct SaucerSurfaceName {
  const char* name;
  SaucerSurface value;
};
constexpr SaucerSurfaceName kSaucerSurfaces[] = {{"smooth", SaucerSurface::smooth}, {"glued", SaucerSurface::glued}};
inline const char* saucer_surface_name(SaucerSurface s) {
  for (const SaucerSurfaceName& n : kSaucerSurfaces)
    if (n.value == s) return n.name;
  return "?";
}
struct ReposeSpec {
  bool present{false};         ///< the scene has a [repose] section
  double cylinder_radius{0};   ///< default 10 d (20 grains across; the paper's is 100) [m]
  double cylinder_height{0};   ///< default the diameter (the paper's 200 x 200 mm) [m]
  double lift_speed{0};        ///< default 0.5 sqrt(g d) [m/s]
  double saucer_radius{0};     ///< default the cylinder's radius; never smaller [m]
  double saucer_height{0};     ///< height of the saucer above the floor; default: room below for every grain [m]
  double fill_height{0};       ///< grains rained to fill this height at packing 0.6 (default 0.9 x height) [m]
  double wall_friction{0.3};   ///< grain-wall friction of the cylinder (and of the saucer unless saucer_friction) [-]
  double saucer_friction{0.3}; ///< grain-saucer friction; default wall_friction [-]
  SaucerSurface saucer_surface{SaucerSurface::smooth};  ///< glued: a pinned layer of grains from the lift on
  double relax_time{1.0};      ///< after switching to the type's mu_gg and chi (paper: 1 s) [s]
  double stop_speed{0};        ///< discharge stopped: every grain on the saucer slower (default 0.035 sqrt(g d)) [m/s]
  double stop_hold{0.1};       ///< ... for this long [s]
  double discharge_time_max{5};  ///< give up waiting after this long from the start of the lift [s]
  double bin_width{0};         ///< surface grains: radial bin (default d) [m]
  int sectors{8};              ///< surface grains: azimuth sectors [-]
  double fit_from{0};          ///< fit range from the axis (default 0.2 R_saucer) [m]
  double fit_to{0};            ///< ... to (default 0.85 R_saucer) [m]
  double vtk_every_s{0};       ///< VTK frames while discharging every this much simulated time (0: phase ends only) [s]
};

/// The grains of a [repose] scene's cylinder when [bed] particles is not
/// given: fill_height of the cylinder at packing 0.6.
long repose_grain_count(const Scene& s);

struct Scene {
  std::string name{"scene"};
  std::string source;       ///< file it came from
  unsigned seed{1};
  std::string bed_type{"custom"};  ///< "A".."D" (paper types) or "custom", for the run header
  double repose_angle{0.0};        ///< φ to tell the validator [rad] (0: unknown)
  /// 0 general, 1 punching, -1 as measured from the strain-rate field when
  /// [strain_rate] is on, else the validator's rule (docs/validation.md)
  int failure_mode{-1};
  WorldSettings world;
  BedSpec bed;
  PreparationSpec preparation;
  PenetrationSpec penetration;
  StrainRateSpec strain_rate;
  OutputSpec output;
  ReposeSpec repose;
  int threads{0};                  ///< OpenMP threads (0: all cores)
  /// "file:line: " of the [effects] keys LIGGGHTS cannot do as the paper
  /// ("file: " for one left at its default), for the liggghts engine's refusal.
  struct EffectKeyLines {
    std::string rolling, twisting, cohesion;
  } effect_lines;
};

/// A run writes at most this many VTK files (two per snapshot: grains and
/// intruder) unless told --force: 1e-9 m snapshots of a 2 mm penetration
/// once wrote 10,005 files (177 MB).
constexpr long kMaxVtkFiles = 2000;

/// The VTK files a whole penetration of `s` writes: a snapshot at depth 0
/// and one every vtk_every_depth to penetration.target_depth, at most one
/// per time step (0 without snapshots).
double planned_vtk_files(const Scene& s);

/// Parses a scene; errors name the file, line and key.
bool parse_scene(const std::string& text, const std::string& source, Scene& out, std::string& error);
bool load_scene(const std::string& path, Scene& out, std::string& error);
/// The file's text (checkpoints keep the scene text itself).
bool read_scene_text(const std::string& path, std::string& text, std::string& error);

/// The number-weighted mean volume of one grain of the bed (diameters
/// times diameter_scale, weighted by number_ratio) [m³].
double mean_grain_volume(const BedSpec& bed);

/// The grain radii of the bed in rain order (deterministic from the seed).
std::vector<double> grain_radii(const Scene& s);

}  // namespace malt::sim
