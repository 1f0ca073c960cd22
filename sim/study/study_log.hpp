// What a study reads back from its runs' logs, and the one log it makes of
// them: OUT/study.lcm holds every finished run's run.lcm, event for event,
// on the same channels and types, so the validator reads a study as it
// reads one run (malt validate OUT/study.lcm).
#pragma once
#include <string>
#include <vector>

namespace malt::sim {

/// A run's ending as its run.lcm records it.
struct RunOutcome {
  bool found{false};      ///< run.lcm exists and holds an end message
  int status{-1};         ///< run_end_status: 0 complete, 1 interrupted, 2 failed
  long particles{0};      ///< from the header
  double wall_time{0};    ///< of the process that ended the run (a resumed run: since the resume) [s]
  int samples{0};
  std::string message;
};

/// Reads `path` (a run's run.lcm); found = false when it is missing or has no end.
RunOutcome read_run_outcome(const std::string& path);

/// Writes `out` (atomically, rebuilt each time) from the events of `logs`
/// in that order; a damaged input log is an error naming it.
bool merge_run_logs(const std::vector<std::string>& logs, const std::string& out, std::string& error);

}  // namespace malt::sim
