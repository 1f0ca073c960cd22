// malt-sim study STUDY.toml: every selected condition of a study file as
// its own malt-sim process (this binary, /proc/self/exe), beds prepared
// once and shared, several at a time, resumable, with one progress line and
// one merged log. docs/simulator.md, "Studies: malt-sim study".
#pragma once
#include <string>
#include <vector>

#include "cli/exit_codes.hpp"

namespace malt::sim {

struct StudyOptions {
  std::string study_path;
  std::string out_dir;                ///< default: out/study/<study.name>
  std::vector<std::string> selects;   ///< --select key=v1,v2 (each replaces the file's [select] key)
  int jobs{0};                        ///< processes at a time (0: one per core / threads_per_job)
  int threads_per_job{1};             ///< each child's --threads
  std::string lcm_url;                ///< passed to every run: live publication
  bool quiet{false};
  bool dry_run{false};                ///< print the plan and its cost, run nothing, write nothing
  long stop_one_after_steps{0};       ///< tests: the first run started afresh gets --stop-after-steps N
};

/// done when every selected condition is complete; interrupted after
/// SIGINT/SIGTERM (children checkpointed; run it again to resume); failed
/// when some condition failed (the others ran; study.json names each log);
/// bad_input for a bad study file, base scene, selection or option.
ExitCode run_study(const StudyOptions& options);

}  // namespace malt::sim
