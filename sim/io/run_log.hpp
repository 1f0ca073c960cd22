// A run's results as files: the LCM log the validator reads (header,
// samples, strain-rate windows, end), samples.csv and, with [strain_rate]
// on, strain_rate.json; phase_costs.json (what each phase cost this
// process); each written atomically.
#pragma once
#include <string>

#include "protocols/penetration_run.hpp"

namespace malt::sim {

/// status: one of run_end_status (io/run_messages.hpp); `engine`
/// goes into the header ("malt-sim", or "liggghts" for imported runs).
bool write_results(const PenetrationRun& run, const std::string& dir, int status, double wall,
                   const std::string& message, std::string& error, const std::string& engine = "malt-sim");

}  // namespace malt::sim
