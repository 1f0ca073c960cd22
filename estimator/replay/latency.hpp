// Depth-in to force-out latency as a bus log shows it: for each DEPTH frame,
// the time until the next FORCE frame (if one comes before the next DEPTH).
// Used on recorded logs of a live node and on hardware-in-the-loop captures.
#pragma once
#include <vector>

#include "can/candump.hpp"
#include "can/ids.hpp"

namespace malt::replay {

struct LatencyStats {
  long depth_frames{0};
  long answered{0};   ///< DEPTH frames followed by a FORCE before the next DEPTH
  double p50_us{0}, p99_us{0}, max_us{0};
};

LatencyStats depth_to_force_latency(const std::vector<can::LogFrame>& bus, const can::IdConfig& ids);

}  // namespace malt::replay
