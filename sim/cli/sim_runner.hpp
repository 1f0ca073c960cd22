// Runs a scene (or resumes a checkpoint) to its end with everything a long
// job needs: a progress line with ETA, SIGINT/SIGTERM writing a checkpoint
// (and periodic checkpoints), outputs written atomically, live LCM.
#pragma once
#include <string>

namespace malt::sim {

struct RunnerOptions {
  std::string scene_path;   ///< a scene file, or
  std::string resume_path;  ///< a checkpoint to continue from
  std::string bed_path;     ///< a prepared bed (malt-sim prepare) to penetrate
  bool prepare_only{false}; ///< stop once the bed is ready; write <out>/bed.bin
  std::string out_dir;      ///< overrides output.directory
  std::string lcm_url;      ///< overrides output.lcm_url
  int threads{-1};          ///< overrides scene.threads
  bool quiet{false};
  long stop_after_steps{0};  ///< tests: behave as if interrupted after this many steps (0: never)
};

/// Exit status: 0 done, 1 failed (engine or I/O error), 2 bad scene or
/// checkpoint, 3 interrupted (checkpoint written; resume with --resume).
int run_scene(const RunnerOptions& options);

}  // namespace malt::sim
