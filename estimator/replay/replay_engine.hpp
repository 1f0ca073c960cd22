// Runs recorded frames through the node's pure core on a virtual clock:
// ticks every 5 ms of recorded time (never more than max_gap of them before
// a frame), parameter sets configured at once, no wall clock anywhere, so
// the same input gives byte-identical outputs.
// Pacing (as fast as possible, recorded speed, a factor) only sleeps between
// frames; it cannot change what is produced.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "can/candump.hpp"
#include "can/codec.hpp"
#include "node/node_core.hpp"
#include "replay/latency.hpp"
#include "replay/timeline.hpp"

namespace malt::replay {

/// One predicted force next to what was recorded at that moment.
struct Pair {
  can::Micros time{0};
  double depth{0};
  double predicted{0};     ///< FORCE as sent on the bus [N] (0.5 N resolution)
  double recorded{-1};     ///< last MEASURED_FORCE before the DEPTH [N], -1 if none
  std::uint8_t status{0};  ///< ForceStatus bits
};

/// Where a replay's outputs go as they are made: to files as they come
/// (replay/replay_files.hpp), so that a long replay never holds them whole
/// in memory, or into the Result (the overload without a sink).
class Sink {
 public:
  virtual ~Sink() = default;
  /// Each bus frame in order: the inputs (their own interface) and the
  /// node's outputs. False stops the replay (e.g. a full disk).
  virtual bool bus(const can::LogFrame& frame) = 0;
  /// Each FORCE answering a DEPTH. False stops the replay.
  virtual bool pair(const Pair& pair) = 0;
};

/// The SOIL_ESTIMATE frames one side of the replay carried: how many, and
/// the last one decoded (what a reader of the bus ends with).
struct SoilEstimates {
  long frames{0};
  long undecodable{0};
  can::Micros last_time{0};
  can::SoilEstimateMsg last{};
};

struct Result {
  /// Filled by the overload without a sink only (small replays, tests).
  std::vector<can::LogFrame> bus;  ///< inputs (their own interface) and the node's outputs, in order
  std::vector<Pair> pairs;         ///< one per FORCE answering a DEPTH
  long bus_frames{0}, pair_count{0};  ///< what went to the sink
  /// The pairs that have a recorded force, as two numbers each (the report's
  /// comparison and Eq. 10 fit need them all at once).
  std::vector<double> compared_recorded, compared_predicted;
  long depth_frames{0}, answered{0}, stale_forces{0}, flagged_forces{0};
  node::Counters counters;
  /// A log recorded on a live node's bus carries its FORCE answers: their latency.
  LatencyStats recorded_latency;
  /// Gaps between frames longer than EngineOptions::max_gap that the clock
  /// jumped instead of ticking through (the readers resynchronise such
  /// jumps already: this counts what reached the engine anyway).
  long clock_jumps{0};
  bool stopped{false};  ///< the sink refused an output: the replay ended early
  /// The soil identifier (docs/identifier.md): whether the replayed node ran
  /// it (node.identifier.enabled, configured like malt-can-node), what it
  /// sent, and the SOIL_ESTIMATE frames recorded in the input (a live node's).
  bool identifier_on{false};
  IdentifierConfigResult identifier_config{};
  SoilEstimates replayed_soil, recorded_soil;
  Soil configured_soil{};              ///< EngineOptions::soil: the soil the replay started from
  double configured_bulk_cohesion{0};  ///< its C' (Table 7), from the initial model [Pa]
};

struct EngineOptions {
  node::NodeConfig node;
  can::Micros tick_period{5000};
  double speed{0};  ///< 0: as fast as possible; 1: recorded timing; k: k times faster
  std::string interface{"replay"};  ///< interface name of the node's answers in the output log
  /// The longest silence the node is ticked through before a frame [us]
  /// (replay/timeline.hpp).
  can::Micros max_gap{kDefaultMaxGap};
  /// The inputs of the initial model, for the node's soil identifier when
  /// node.identifier.enabled (malt-can-node configures it from the same).
  Soil soil{};
  Intruder intruder{};
  Options model_options{};
};

/// The replay, its outputs streamed to `sink`.
Result run_replay(const std::vector<can::LogFrame>& input, const Modeld& initial_model, std::uint16_t set_id,
                  const EngineOptions& options, Sink& sink);
/// The same, its outputs kept in Result::bus and Result::pairs.
Result run_replay(const std::vector<can::LogFrame>& input, const Modeld& initial_model, std::uint16_t set_id,
                  const EngineOptions& options);

}  // namespace malt::replay
