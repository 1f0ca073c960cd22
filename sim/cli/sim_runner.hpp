// Runs a scene (or resumes a checkpoint) to its end with everything a long
// job needs: a progress line with ETA, SIGINT/SIGTERM writing a checkpoint
// (and periodic checkpoints), outputs written atomically, live LCM.
#pragma once
#include <string>

#include "cli/exit_codes.hpp"

namespace malt::sim {

struct RunnerOptions {
  std::string scene_path;   ///< a scene file, or
  std::string resume_path;  ///< a checkpoint to continue from
  std::string bed_path;     ///< a prepared bed (malt-sim prepare) to penetrate
  bool prepare_only{false}; ///< stop once the bed is ready; write <out>/bed.bin
  std::string out_dir;      ///< overrides output.directory (and, resuming, the checkpoint's directory)
  bool out_given{false};    ///< --out was on the command line (an empty one is refused)
  std::string lcm_url;      ///< overrides output.lcm_url
  int threads{-1};          ///< overrides scene.threads
  bool quiet{false};
  bool force{false};         ///< write more than kMaxVtkFiles VTK files if the scene asks for them
  long stop_after_steps{0};  ///< tests: behave as if interrupted after this many steps (0: never)
};

/// Runs to the end (or, prepare_only, until the bed is ready). Gives
/// bad_input for a bad scene, checkpoint or bed and for a scene too big for
/// this machine, in_use when another process writes into the output
/// directory, failed for an engine or I/O error (any output that cannot be
/// written stops the run), interrupted once a checkpoint is written after
/// SIGINT/SIGTERM.
ExitCode run_scene(const RunnerOptions& options);

}  // namespace malt::sim
