#include "node/node_config.hpp"

#include <cmath>
#include <cstdio>
#include <toml++/toml.h>

#include "can/socketcan.hpp"
#include "fields/input_fields.hpp"
#include "input_file.hpp"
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

  /// A model input, read as written (NaN and Inf too): its range is the
  /// model's (model_verdict), never a second copy here.
  bool model_field(const fields::InputField& f, Soil& soil, Intruder& tool, Options& options) {
    const toml::node* n = at(f.key);
    if (n == nullptr) return true;  // optional: keep the default
    switch (f.kind) {
      case fields::Kind::real: {
        if (!(n->is_floating_point() || n->is_integer())) return fail(n, f.key, "must be a number");
        fields::set_user_value(f.field, *n->value<double>(), soil, tool);
        return true;
      }
      case fields::Kind::count: {
        if (!n->is_integer()) return fail(n, f.key, "must be an integer");
        const long long v = *n->value<long long>();
        if (v < 0 || v > 65535) {  // does not fit the field: refuse it as the model would
          if (error.empty())
            error = where(n) + fields::rejection({Status::out_of_range, f.field}, soil, tool, options, f.key,
                                                 std::to_string(v));
          return false;
        }
        tool.tooth_count = static_cast<std::uint16_t>(v);
        return true;
      }
      case fields::Kind::choice: {
        std::string name;
        if (!text(f.key, name)) return false;
        if (fields::set_choice(f.field, name, tool, options)) return true;
        return fail(n, f.key, fields::allowed(f.field, soil, tool, options) + " (got \"" + name + "\")");
      }
      case fields::Kind::flag: return boolean(f.key, options.interface_friction);
    }
    return true;
  }

  /// The model has the final word on every value and combination; its
  /// refusal names the key, its line and the allowed range.
  bool model_verdict(const Soil& soil, const Intruder& tool, const Options& options) {
    const ConfigResult v = Modeld::validate(soil, tool, options);
    if (v.ok()) return true;
    const fields::InputField* f = fields::find_field(v.field);
    const toml::node* n = f != nullptr ? at(f->key) : nullptr;
    if (error.empty())
      error = (n != nullptr ? where(n) : source + ": ") + fields::rejection(v, soil, tool, options) +
              (n != nullptr ? "" : " (the default)");
    return false;
  }
};

/// Keys the file may hold; anything else is a typo worth reporting.
bool known_keys(Reader& r) {
  return r.known_keys({
      "can.interface", "can.id_format", "can.max_counter_delta", "can.depth_id", "can.force_id", "can.status_id", "can.param_id",
      "can.soil_estimate_id", "j1939.soil_estimate_pgn", "identifier.enabled", "identifier.forgetting_factor",
      "identifier.offset_half_range_m", "identifier.estimate_period_ms",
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
/// load cell's MEASURED_FORCE (fixed: 0x304, PGN 0xFF14) and SOIL_ESTIMATE
/// (sent only with the identifier, but its id is kept free always) included:
/// two messages on one id would be taken for each other.
bool ids_are_distinct(Reader& r, const can::IdConfig& ids) {
  struct Use {
    const char* key;
    std::uint32_t value;
  };
  const Use standard[] = {{"can.depth_id", ids.depth_id},
                          {"can.force_id", ids.force_id},
                          {"can.status_id", ids.status_id},
                          {"can.param_id", ids.param_id},
                          {"can.soil_estimate_id", ids.soil_estimate_id},
                          {"MEASURED_FORCE (fixed)", ids.measured_force_id}};
  const Use j1939[] = {{"j1939.depth_pgn", ids.depth_pgn},
                       {"j1939.force_pgn", ids.force_pgn},
                       {"j1939.status_pgn", ids.status_pgn},
                       {"j1939.param_pgn", ids.param_pgn},
                       {"j1939.soil_estimate_pgn", ids.soil_estimate_pgn},
                       {"MEASURED_FORCE (fixed)", ids.measured_force_pgn}};
  constexpr int kCount = 6;
  const Use* uses = ids.j1939 ? j1939 : standard;
  for (int a = 0; a < kCount; ++a)
    for (int b = a + 1; b < kCount; ++b)
      if (uses[a].value == uses[b].value) {
        // Named by the key the file sets (the later one if it sets both;
        // never the fixed MEASURED_FORCE, which is last), at its line.
        const bool b_named = b != kCount - 1 && (r.at(uses[b].key) != nullptr || r.at(uses[a].key) == nullptr);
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

/// The identifier's settings: the reader's ranges first (file:line: key),
/// then the identifier has the final word on the whole configuration.
bool identifier_settings(Reader& r, FileConfig& c) {
  IdentifierSettings& id = c.node.identifier;
  double lambda = id.config.forgetting_factor;
  double offset = id.config.offset_half_range;
  if (!(r.boolean("identifier.enabled", id.enabled) && r.number("identifier.forgetting_factor", lambda, 0.5, 1.0) &&
        r.number("identifier.offset_half_range_m", offset, 0.0, 1.0) &&
        r.millis("identifier.estimate_period_ms", id.estimate_period)))
    return false;
  if (!(lambda > 0.5))  // (0.5, 1]: 0.5 itself forgets too fast to fit 2 gains
    return r.fail(r.at("identifier.forgetting_factor"), "identifier.forgetting_factor", "must be in (0.5, 1]");
  id.config.forgetting_factor = lambda;
  id.config.offset_half_range = offset;
  if (!id.enabled) return true;
  Identifierd probe;
  const IdentifierConfigResult v = Identifierd::configure(c.soil, c.intruder, c.options, id.config, probe);
  if (v.ok()) return true;
  const char* key = v.setting == IdentifierSetting::forgetting_factor   ? "identifier.forgetting_factor"
                    : v.setting == IdentifierSetting::offset_half_range ? "identifier.offset_half_range_m"
                                                                        : "identifier.enabled";
  return r.fail(r.at(key), key,
                std::string("is refused by the identifier: ") + status_name(v.status) + " (" +
                    identifier_setting_name(v.setting) + ", docs/identifier.md)");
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
            r.integer("can.soil_estimate_id", ids.soil_estimate_id, 0, 0x7FF) &&
            r.integer("can.max_counter_delta", c.node.max_counter_delta, 1, kLargestMaxCounterDelta) &&
            r.integer("j1939.priority", ids.priority, 0, 7) &&
            r.integer("j1939.source_address", ids.source_address, 0, 253) &&
            r.integer("j1939.peer_address", ids.peer_address, -1, 253) &&
            r.integer("j1939.depth_pgn", ids.depth_pgn, 0xFF00, 0xFFFF) &&
            r.integer("j1939.force_pgn", ids.force_pgn, 0xFF00, 0xFFFF) &&
            r.integer("j1939.status_pgn", ids.status_pgn, 0xFF00, 0xFFFF) &&
            r.integer("j1939.param_pgn", ids.param_pgn, 0xFF00, 0xFFFF) &&
            r.integer("j1939.soil_estimate_pgn", ids.soil_estimate_pgn, 0xFF00, 0xFFFF) &&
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
            r.integer("model.param_set_id", c.param_set_id, 0, 4095);
  if (ok) ok = interface_name_fits(r, c.process.interface) && ids_are_distinct(r, ids);
  if (ok && c.process.reconnect_max_s < c.process.reconnect_min_s)
    ok = r.fail(r.at("process.reconnect_max_s"), "process.reconnect_max_s", "must be >= process.reconnect_min_s");
  for (const fields::InputField& f : fields::input_fields()) ok = ok && r.model_field(f, c.soil, c.intruder, c.options);
  if (ok) ok = r.model_verdict(c.soil, c.intruder, c.options);
  if (ok) ok = identifier_settings(r, c);
  if (!ok) {
    error = r.error;
    return false;
  }
  out = c;
  return true;
}

bool load_node_config(const std::string& path, FileConfig& out, std::string& error) {
  std::string text;  // read once: a FIFO will do
  return read_input_file(path, "node configuration", InputKind::file_or_fifo, text, error) &&
         parse_node_config(text, path, out, error);
}

}  // namespace malt::node
