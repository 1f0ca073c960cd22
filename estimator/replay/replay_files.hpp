// A replay's output logs streamed to a folder as they are made: bus.log
// (candump -l), estimates.lcm (force_estimate_t per answered DEPTH) and
// pairs.csv, the same bytes as replay_report.hpp's in-memory writers. Each
// goes to PATH.tmp while the replay runs and is renamed into place by
// commit() (common/atomic_file.hpp); destroyed without a commit, none of
// them replaces an older output and no .tmp stays behind.
#pragma once
#include <string>

#include "atomic_file.hpp"
#include "lcmlog/event_log.hpp"
#include "replay/replay_engine.hpp"

namespace malt::replay {

class ReplayFiles : public Sink {
 public:
  /// Opens the three files in `dir` (which must exist).
  bool open(const std::string& dir, std::string& error);
  bool bus(const can::LogFrame& frame) override;
  bool pair(const Pair& pair) override;
  /// Renames all three into place; false with `error` (path and reason) on
  /// the first that fails, or on a write that failed during the replay.
  bool commit(std::string& error);

 private:
  AtomicFile bus_, pairs_;
  lcmlog::EventLogWriter estimates_;
  std::string estimates_path_;
  std::string error_;  ///< the first write error of the replay
};

}  // namespace malt::replay
