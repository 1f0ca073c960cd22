// malt-sim study STUDY.toml: every selected condition of a study file as
// its own malt-sim process (this binary, /proc/self/exe), beds prepared
// once and shared, several at a time, resumable, with one progress line and
// one merged log; some or all conditions on LIGGGHTS (run --engine
// liggghts), or, with --batch, a cluster's batch scripts instead of running.
// docs/simulator.md, "Studies: malt-sim study"; docs/study-cluster.md.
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

  // LIGGGHTS (docs/study-cluster.md): which conditions, and what their runs get.
  std::string engine;                        ///< "" (ours; liggghts with --batch), "malt-sim" or "liggghts"
  std::vector<std::string> liggghts_selects; ///< --liggghts-select key=v1,v2: only these go to LIGGGHTS
  int ranks{1};                              ///< each LIGGGHTS condition's --ranks
  std::string hostfile;                      ///< passed to each LIGGGHTS condition
  std::vector<std::string> mpirun_args;      ///< passed to each LIGGGHTS condition, one --mpirun-arg each
  bool allow_substitutes{false};             ///< passed to each LIGGGHTS condition

  // --batch: write a scheduler's scripts instead of running (cli/study_batch.hpp).
  std::string batch;                  ///< "" (run here) or "slurm"
  int cpus_per_bed{1};                ///< each bed task's --cpus-per-task (its --threads)
  std::string time_limit;             ///< [D-]HH:MM:SS of every job, "" for the partition's default
  std::string partition;              ///< "" for the cluster's default
};

/// done when every selected condition is complete (with --batch: when the
/// scenes and scripts are written); interrupted after SIGINT/SIGTERM
/// (children checkpointed; run it again to resume); failed when some
/// condition failed (the others ran; study.json names each log); bad_input
/// for a bad study file, base scene, selection or option.
ExitCode run_study(const StudyOptions& options);

/// The options a LIGGGHTS condition's `malt-sim run` gets besides the scene,
/// bed, folder and --ranks: --engine liggghts, --hostfile (absolute),
/// one --mpirun-arg=ARG each, --allow-substitutes, --lcm-url.
std::vector<std::string> liggghts_run_arguments(const StudyOptions& options);

}  // namespace malt::sim
