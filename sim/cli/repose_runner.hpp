// malt-sim repose: one sand pile (protocols/repose_run.hpp) run to its end
// the way `run` runs a penetration: the output directory locked, a progress
// line, SIGINT/SIGTERM and periodic checkpoints (checkpoint.bin, a
// sand-pile checkpoint), every output written atomically, the result on
// LCM; --resume CHECKPOINT continues it bit for bit.
// malt-sim calibrate: χ at the scene's μ_gg for a target φ, by bisection
// over such runs (each one resumable, the study too: a run whose
// result.json exists is not run again).
#pragma once
#include <string>
#include <vector>

#include "cli/exit_codes.hpp"
#include "cli/sim_runner.hpp"

namespace malt::sim {

/// The options of `run` that apply (scene or resume, out, lcm-url,
/// threads, quiet, stop_after_steps). `phi_deg` gets φ of a finished run
/// (NaN when none was fitted).
ExitCode run_repose(const RunnerOptions& options, double* phi_deg = nullptr);

struct CalibrateOptions {
  std::string scene_path;
  std::string out_dir;        ///< default: the scene's output.directory + "-calibrate"
  double target_phi_deg{0};
  double chi_min{0.0};        ///< the bracket is [chi_min, chi_max]: a χ_min whose pile stands (one with
                              ///< no surface grains has no φ, and the study stops there) [-]
  double chi_max{1.5};        ///< [-]
  int iterations{6};          ///< bisection steps after the two ends [-]
  double tolerance_deg{0.25}; ///< stop early when the midpoint's φ is this close to the target [deg]
  std::vector<unsigned> seeds;  ///< each χ is run once per seed (default: the scene's seed)
  int threads{-1};
  bool quiet{false};
};

ExitCode calibrate(const CalibrateOptions& options);

}  // namespace malt::sim
