// Where the validator's messages come from: an LCM log file (our reader,
// which diagnoses damage) or a live LCM URL (udpm://, memq://).
#pragma once
#include <string>

#include "validate/run_collector.hpp"

namespace malt::validate {

/// Feeds every event of the log into `collector`; log damage is noted in its
/// diagnostics. False only if the file cannot be opened (error set).
bool read_log(const std::string& path, RunCollector& collector, std::string* error);

struct LiveOptions {
  std::string url;
  int expected_runs{0};        ///< stop once this many runs have ended (0: idle timeout only)
  double idle_timeout_s{5.0};  ///< stop after this long without a message
  double max_time_s{600.0};    ///< hard stop
};
/// Subscribes to all channels of `url` until the options say stop.
bool listen_live(const LiveOptions& options, RunCollector& collector, std::string* error);

}  // namespace malt::validate
