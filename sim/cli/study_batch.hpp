// malt-sim study --batch slurm: a study as a cluster's batch jobs instead of
// child processes here. The study runner writes the scenes (the same files
// as when it runs them); this writes OUT/batch/: a SLURM array job for the
// beds, one for the LIGGGHTS conditions, a merge job that is the study
// command again, the index files they read, and submit.sh, which chains
// them. docs/study-cluster.md.
#pragma once
#include <string>
#include <vector>

#include "cli/study_runner.hpp"

namespace malt::sim {

/// One condition as the scripts see it.
struct BatchCondition {
  std::string label;  ///< its folder OUT/runs/<label>/
  std::string bed;    ///< its bed's folder OUT/beds/<bed>/
  bool liggghts{false};
  bool complete{false};  ///< its run.lcm ends complete already (whatever engine ran it)
};

struct StudyBatch {
  std::string study_name;
  std::string out_dir;                  ///< absolute
  std::vector<std::string> beds;        ///< every bed's label, in the plan's order
  std::vector<BatchCondition> runs;     ///< every selected condition, in the plan's order
};

/// --batch and its options (--cpus-per-bed, --time-limit, --partition) out
/// of range or unknown; "" when fine.
std::string batch_option_error(const StudyOptions& options);

/// Writes OUT/batch/{beds,runs,merge}.sbatch, beds.txt, runs.txt and
/// submit.sh (and the logs/ folder SLURM writes each task's output into).
/// runs.txt holds the LIGGGHTS conditions not complete yet; an error when
/// there is none (runs.sbatch would be an empty array).
bool write_study_batch(const StudyOptions& options, const StudyBatch& batch, std::string& error);

}  // namespace malt::sim
