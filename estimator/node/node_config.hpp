// The node's configuration file (TOML). Every error names the key and the
// line, e.g. "node.toml:12: timing.depth_timeout_ms must be > 0".
#pragma once
#include <string>

#include "malt/malt.hpp"
#include "node/node_core.hpp"

namespace malt::node {

struct ProcessConfig {
  std::string interface{"vcan0"};
  bool lock_memory{false};         ///< mlockall(MCL_CURRENT | MCL_FUTURE)
  int realtime_priority{0};        ///< SCHED_FIFO priority, 0: normal scheduling
  std::string lcm_url;             ///< publish force_estimate_t here ("" = off)
  double reconnect_min_s{0.1};     ///< backoff after interface down / bus-off
  double reconnect_max_s{5.0};
};

struct FileConfig {
  NodeConfig node;
  ProcessConfig process;
  Soil soil;
  Intruder intruder;
  Options options;
  std::uint16_t param_set_id{0};
};

/// Parses TOML text; on failure returns false and `error` names file:line and key.
bool parse_node_config(const std::string& text, const std::string& source_name, FileConfig& out, std::string& error);
bool load_node_config(const std::string& path, FileConfig& out, std::string& error);

}  // namespace malt::node
