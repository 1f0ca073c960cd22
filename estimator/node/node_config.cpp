#include "node/node_config.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <toml++/toml.h>

#include "can/socketcan.hpp"
#include "toml_reader.hpp"

namespace malt::node {
namespace {

struct Reader : config::TomlReader {
  bool millis(const std::string& key, can::Micros& out) {
    double ms = static_cast<double>(out) / 1000.0;
    if (!number(key, ms, 0.001, 3.6e6)) return false;
    out = static_cast<can::Micros>(std::llround(ms * 1000.0));
    return true;
  }
};

/// Keys the file may hold; anything else is a typo worth reporting.
bool known_keys(Reader& r) {
  return r.known_keys({
      "can.interface", "can.id_format", "can.max_counter_delta", "can.depth_id", "can.force_id", "can.status_id", "can.param_id",
      "j1939.priority", "j1939.source_address", "j1939.peer_address", "j1939.depth_pgn", "j1939.force_pgn",
      "j1939.status_pgn", "j1939.param_pgn", "timing.depth_timeout_ms", "timing.status_period_ms",
      "timing.stale_force_period_ms", "timing.stale_policy", "process.lock_memory", "process.realtime_priority",
      "process.lcm_url", "process.reconnect_min_s", "process.reconnect_max_s", "soil.friction_angle_deg",
      "soil.grain_density", "soil.packing_fraction", "soil.gravity", "soil.cohesion", "soil.grain_friction",
      "intruder.shape", "intruder.tip_half_angle_deg", "intruder.base_half_width", "intruder.prism_length",
      "intruder.body_length", "intruder.interface_friction", "intruder.tooth_count", "model.failure_mode",
      "model.cohesion_rule", "model.interface_friction", "model.accuracy", "model.param_set_id"});
}

/// A Linux interface name has at most IFNAMSIZ - 1 characters: a longer
/// one would be cut (to a different interface's name, perhaps) on its way
/// into the kernel.
bool interface_name_fits(Reader& r, const std::string& name) {
  if (!name.empty() && name.size() <= can::kMaxInterfaceName) return true;
  return r.fail(r.at("can.interface"), "can.interface",
                "must be 1 to " + std::to_string(can::kMaxInterfaceName) + " characters (IFNAMSIZ - 1), got " +
                    std::to_string(name.size()));
}

/// Every message of the node needs its own id (11-bit) or PGN (J1939), the
/// load cell's MEASURED_FORCE (fixed: 0x304, PGN 0xFF14) included: two
/// messages on one id would be taken for each other.
bool ids_are_distinct(Reader& r, const can::IdConfig& ids) {
  struct Use {
    const char* key;
    std::uint32_t value;
  };
  const Use standard[] = {{"can.depth_id", ids.depth_id},
                          {"can.force_id", ids.force_id},
                          {"can.status_id", ids.status_id},
                          {"can.param_id", ids.param_id},
                          {"MEASURED_FORCE (fixed)", ids.measured_force_id}};
  const Use j1939[] = {{"j1939.depth_pgn", ids.depth_pgn},
                       {"j1939.force_pgn", ids.force_pgn},
                       {"j1939.status_pgn", ids.status_pgn},
                       {"j1939.param_pgn", ids.param_pgn},
                       {"MEASURED_FORCE (fixed)", ids.measured_force_pgn}};
  const Use* uses = ids.j1939 ? j1939 : standard;
  for (int a = 0; a < 5; ++a)
    for (int b = a + 1; b < 5; ++b)
      if (uses[a].value == uses[b].value) {
        // Named by the key the file sets (the later one if it sets both;
        // never the fixed MEASURED_FORCE, which is last), at its line.
        const bool b_named = b != 4 && (r.at(uses[b].key) != nullptr || r.at(uses[a].key) == nullptr);
        const Use& key = b_named ? uses[b] : uses[a];
        const Use& other = b_named ? uses[a] : uses[b];
        char what[160];
        std::snprintf(what, sizeof what, "= 0x%X is also %s: each message needs its own %s", key.value, other.key,
                      ids.j1939 ? "PGN" : "id");
        const toml::node* n = r.at(key.key);
        return r.fail(n != nullptr ? n : r.at(other.key), key.key, what);
      }
  return true;
}

}  // namespace

bool parse_node_config(const std::string& text, const std::string& source_name, FileConfig& out, std::string& error) {
  toml::table root;
  if (!config::TomlReader::parse(text, source_name, root, error)) return false;
  Reader r{{root, source_name, {}}};
  FileConfig c;
  can::IdConfig& ids = c.node.ids;
  bool ok = known_keys(r) && r.text("can.interface", c.process.interface) &&
            r.choice<bool>("can.id_format", ids.j1939, {{"standard", false}, {"j1939", true}}) &&
            r.integer("can.depth_id", ids.depth_id, 0, 0x7FF) && r.integer("can.force_id", ids.force_id, 0, 0x7FF) &&
            r.integer("can.status_id", ids.status_id, 0, 0x7FF) && r.integer("can.param_id", ids.param_id, 0, 0x7FF) &&
            r.integer("can.max_counter_delta", c.node.max_counter_delta, 1, kLargestMaxCounterDelta) &&
            r.integer("j1939.priority", ids.priority, 0, 7) &&
            r.integer("j1939.source_address", ids.source_address, 0, 253) &&
            r.integer("j1939.peer_address", ids.peer_address, -1, 253) &&
            r.integer("j1939.depth_pgn", ids.depth_pgn, 0xFF00, 0xFFFF) &&
            r.integer("j1939.force_pgn", ids.force_pgn, 0xFF00, 0xFFFF) &&
            r.integer("j1939.status_pgn", ids.status_pgn, 0xFF00, 0xFFFF) &&
            r.integer("j1939.param_pgn", ids.param_pgn, 0xFF00, 0xFFFF) &&
            r.millis("timing.depth_timeout_ms", c.node.depth_timeout) &&
            r.millis("timing.status_period_ms", c.node.status_period) &&
            r.millis("timing.stale_force_period_ms", c.node.stale_force_period) &&
            r.choice<StalePolicy>("timing.stale_policy", c.node.stale_policy,
                                  {{"flag", StalePolicy::flag}, {"stop", StalePolicy::stop}}) &&
            r.boolean("process.lock_memory", c.process.lock_memory) &&
            r.integer("process.realtime_priority", c.process.realtime_priority, 0, 99) &&
            r.text("process.lcm_url", c.process.lcm_url) &&
            r.number("process.reconnect_min_s", c.process.reconnect_min_s, 0.001, 60) &&
            r.number("process.reconnect_max_s", c.process.reconnect_max_s, 0.001, 600) &&
            r.degrees("soil.friction_angle_deg", c.soil.friction_angle, 0, 60) &&
            r.number("soil.grain_density", c.soil.grain_density, 0, 3e4) &&
            r.number("soil.packing_fraction", c.soil.packing_fraction, 0, limits::packing_fraction_max) &&
            r.number("soil.gravity", c.soil.gravity, 0, 2000) && r.number("soil.cohesion", c.soil.cohesion, 0, 1e9) &&
            r.number("soil.grain_friction", c.soil.grain_friction, 0, 10) &&
            r.choice("intruder.shape", c.intruder.shape, kShapes, &ShapeInfo::name, &ShapeInfo::shape) &&
            r.degrees("intruder.tip_half_angle_deg", c.intruder.tip_half_angle, 0.5, 89) &&
            r.number("intruder.base_half_width", c.intruder.base_half_width, 0, 100) &&
            r.number("intruder.prism_length", c.intruder.prism_length, 0, 1000) &&
            r.number("intruder.body_length", c.intruder.body_length, 0, 1e9) &&
            r.number("intruder.interface_friction", c.intruder.interface_friction, 0, 10) &&
            r.integer("intruder.tooth_count", c.intruder.tooth_count, 1, 1024) &&
            r.choice<FailureMode>("model.failure_mode", c.options.failure_mode,
                                  {{"general", FailureMode::general}, {"punching", FailureMode::punching}}) &&
            r.choice<CohesionRule>("model.cohesion_rule", c.options.cohesion_rule,
                                   {{"as_given", CohesionRule::as_given}, {"table7", CohesionRule::table7}}) &&
            r.boolean("model.interface_friction", c.options.interface_friction) &&
            r.choice<Accuracy>("model.accuracy", c.options.accuracy,
                               {{"fast", Accuracy::fast}, {"low", Accuracy::low}, {"standard", Accuracy::standard},
                                {"high", Accuracy::high}}) &&
            r.integer("model.param_set_id", c.param_set_id, 0, 4095);
  if (ok) ok = interface_name_fits(r, c.process.interface) && ids_are_distinct(r, ids);
  if (ok && c.process.reconnect_max_s < c.process.reconnect_min_s)
    ok = r.fail(r.at("process.reconnect_max_s"), "process.reconnect_max_s", "must be >= process.reconnect_min_s");
  if (ok) {  // the model has the final word on combinations
    const ConfigResult v = Modeld::validate(c.soil, c.intruder, c.options);
    if (!v.ok()) {
      error = source_name + ": the model rejects " + field_name(v.field) + " (" + status_name(v.status) + ")";
      return false;
    }
  }
  if (!ok) {
    error = r.error;
    return false;
  }
  out = c;
  return true;
}

bool load_node_config(const std::string& path, FileConfig& out, std::string& error) {
  std::ifstream in(path);
  if (!in) {
    error = path + ": cannot open";
    return false;
  }
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_node_config(ss.str(), path, out, error);
}

}  // namespace malt::node
