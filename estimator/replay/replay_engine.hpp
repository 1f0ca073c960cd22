// Runs recorded frames through the node's pure core on a virtual clock:
// ticks every 5 ms of recorded time, parameter sets configured at once, no
// wall clock anywhere, so the same input gives byte-identical outputs.
// Pacing (as fast as possible, recorded speed, a factor) only sleeps between
// frames; it cannot change what is produced.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "can/candump.hpp"
#include "node/node_core.hpp"
#include "replay/latency.hpp"

namespace malt::replay {

/// One predicted force next to what was recorded at that moment.
struct Pair {
  can::Micros time{0};
  double depth{0};
  double predicted{0};     ///< FORCE as sent on the bus [N] (0.5 N resolution)
  double recorded{-1};     ///< last MEASURED_FORCE before the DEPTH [N], -1 if none
  std::uint8_t status{0};  ///< ForceStatus bits
};

struct Result {
  std::vector<can::LogFrame> bus;  ///< inputs (their own interface) and the node's outputs, in order
  std::vector<Pair> pairs;         ///< one per FORCE answering a DEPTH
  long depth_frames{0}, answered{0}, stale_forces{0}, flagged_forces{0};
  node::Counters counters;
  /// A log recorded on a live node's bus carries its FORCE answers: their latency.
  LatencyStats recorded_latency;
};

struct EngineOptions {
  node::NodeConfig node;
  can::Micros tick_period{5000};
  double speed{0};  ///< 0: as fast as possible; 1: recorded timing; k: k times faster
  std::string interface{"replay"};  ///< interface name of the node's answers in the output log
};

Result run_replay(const std::vector<can::LogFrame>& input, const Modeld& initial_model, std::uint16_t set_id,
                  const EngineOptions& options);

}  // namespace malt::replay
