#include "study/study_file.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "input_file.hpp"
#include "number_text.hpp"
#include "paper/conditions.hpp"
#include "toml_reader.hpp"

namespace malt::sim {
namespace {

using config::TomlReader;

std::string num(double v) { return number_text(v); }

/// A string or a number of the file as the text a selection compares.
bool scalar_text(const toml::node& n, std::string& out) {
  if (n.is_string()) {
    out = *n.value<std::string>();
    return true;
  }
  if (n.is_integer() || n.is_floating_point()) {
    out = num(*n.value<double>());
    return true;
  }
  return false;
}

/// An array of strings (at least one), each one of `allowed` when given.
bool strings(TomlReader& r, const std::string& key, std::vector<std::string>& out) {
  const toml::node* n = r.at(key);
  if (n == nullptr) return true;
  const toml::array* a = n->as_array();
  if (a == nullptr) return r.fail(n, key, "must be an array of strings");
  out.clear();
  for (const toml::node& e : *a) {
    if (!e.is_string()) return r.fail(&e, key, "entries must be strings");
    out.push_back(*e.value<std::string>());
  }
  if (out.empty()) return r.fail(n, key, "needs at least one entry");
  return true;
}

bool types(TomlReader& r, std::vector<char>& out) {
  std::vector<std::string> names;
  if (!strings(r, "matrix.types", names)) return false;
  if (r.at("matrix.types") == nullptr) return true;
  out.clear();
  for (const std::string& t : names) {
    if (t.size() != 1 || paper::bed_type(t[0]) == nullptr)
      return r.fail(r.at("matrix.types"), "matrix.types", "entries must be one of A, B, C, D (got \"" + t + "\")");
    out.push_back(t[0]);
  }
  return true;
}

bool cohesions(TomlReader& r, std::vector<bool>& out) {
  std::vector<std::string> names;
  if (!strings(r, "matrix.cohesion", names)) return false;
  if (r.at("matrix.cohesion") == nullptr) return true;
  out.clear();
  for (const std::string& c : names) {
    if (c != "dry" && c != "cohesive")
      return r.fail(r.at("matrix.cohesion"), "matrix.cohesion", "entries must be \"dry\" or \"cohesive\" (got \"" + c + "\")");
    out.push_back(c == "cohesive");
  }
  return true;
}

bool shapes(TomlReader& r, std::vector<Shape>& out) {
  std::vector<std::string> names;
  if (!strings(r, "matrix.shapes", names)) return false;
  if (r.at("matrix.shapes") == nullptr) return true;
  out.clear();
  for (const std::string& s : names) {
    const ShapeInfo* info = find_shape(s);
    if (info == nullptr)
      return r.fail(r.at("matrix.shapes"), "matrix.shapes",
                    "entries must be cone, square_pyramid or triangular_prism (got \"" + s + "\")");
    out.push_back(info->shape);
  }
  return true;
}

bool seeds(TomlReader& r, std::vector<unsigned>& out) {
  const toml::node* n = r.at("study.seeds");
  if (n == nullptr) return true;
  const toml::array* a = n->as_array();
  if (a == nullptr || a->empty()) return r.fail(n, "study.seeds", "must be an array of at least one integer");
  out.clear();
  for (const toml::node& e : *a) {
    if (!e.is_integer() || *e.value<long long>() < 0 || *e.value<long long>() > 4294967295LL)
      return r.fail(&e, "study.seeds", "entries must be integers in [0, 4294967295]");
    out.push_back(static_cast<unsigned>(*e.value<long long>()));
  }
  return true;
}

/// The values a selection key accepts, checked as that factor's values.
bool selection_value_ok(const std::string& key, const std::string& v, std::string& why) {
  if (key == "type") {
    if (v.size() == 1 && paper::bed_type(v[0]) != nullptr) return true;
    why = "must be one of A, B, C, D";
  } else if (key == "cohesion") {
    if (v == "dry" || v == "cohesive") return true;
    why = "must be dry or cohesive";
  } else if (key == "shape") {
    if (find_shape(v) != nullptr) return true;
    why = "must be cone, square_pyramid or triangular_prism (or cone, sp, tp)";
  } else {
    char* end = nullptr;
    const double x = std::strtod(v.c_str(), &end);
    if (!v.empty() && *end == '\0' && std::isfinite(x) && (key != "seed" || (x >= 0 && x == std::floor(x))))
      return true;
    why = key == "seed" ? "must be a non-negative integer" : "must be a number";
  }
  return false;
}

bool is_selection_key(const std::string& key) {
  for (const char* k : kSelectionKeys)
    if (key == k) return true;
  return false;
}

std::string selection_keys_list() {
  std::string s;
  for (const char* k : kSelectionKeys) s += std::string(s.empty() ? "" : ", ") + k;
  return s;
}

bool read_selection(TomlReader& r, StudySelection& sel) {
  const toml::node* n = r.at("select");
  if (n == nullptr) return true;
  const toml::table* t = n->as_table();
  if (t == nullptr) return r.fail(n, "select", "must be a [section]");
  for (const auto& [k, v] : *t) {
    const std::string key(k.str()), full = "select." + key;
    if (!is_selection_key(key))
      return r.fail(&v, full, "is not a selection key (one of " + selection_keys_list() + ")");
    std::vector<std::string> values;
    std::string text, why;
    if (const toml::array* a = v.as_array()) {
      for (const toml::node& e : *a) {
        if (!scalar_text(e, text)) return r.fail(&e, full, "entries must be strings or numbers");
        values.push_back(text);
      }
    } else if (scalar_text(v, text)) {
      values.push_back(text);
    } else {
      return r.fail(&v, full, "must be a value or an array of values");
    }
    if (values.empty()) return r.fail(&v, full, "selects nothing (an empty array)");
    for (const std::string& x : values)
      if (!selection_value_ok(key, x, why)) return r.fail(&v, full, why + " (got \"" + x + "\")");
    sel.keys[key] = values;
    sel.where[key] = r.where(&v) + full;
  }
  return true;
}

bool same_number(double a, double b) { return std::fabs(a - b) <= 1e-9 * std::fmax(1.0, std::fabs(b)); }

bool value_matches(const std::string& key, const std::string& v, const StudyCondition& c) {
  if (key == "type") return v.size() == 1 && v[0] == c.type;
  if (key == "cohesion") return (v == "cohesive") == c.cohesive;
  if (key == "shape") {
    const ShapeInfo* info = find_shape(v);
    return info != nullptr && info->shape == c.shape;
  }
  const double x = std::strtod(v.c_str(), nullptr);
  if (key == "theta") return same_number(x, c.theta_deg);
  if (key == "mu_og") return same_number(x, c.mu_og);
  return same_number(x, static_cast<double>(c.seed));  // seed
}

bool repose_angles(TomlReader& r, std::map<char, double>& out) {
  for (char type : {'A', 'B', 'C', 'D'}) {
    const std::string key = std::string("repose_angles_deg.") + type;
    double phi = -1;
    if (!r.number(key, phi, 1, 89)) return false;
    if (phi > 0) out[type] = phi;
  }
  return true;
}

}  // namespace

std::string condition_name(const StudyCondition& c) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "%c-%s-%s-%gdeg-mu%g", c.type, c.cohesive ? "cohesive" : "dry",
                describe(c.shape).label, c.theta_deg, c.mu_og);
  return buf;
}

std::string condition_label(const StudyCondition& c) { return condition_name(c) + "-seed" + std::to_string(c.seed); }

std::string bed_label(const StudyCondition& c) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%c-%s-seed%u", c.type, c.cohesive ? "cohesive" : "dry", c.seed);
  return buf;
}

double repose_angle_deg(const StudySpec& spec, char type) {
  const auto it = spec.repose_angles_deg.find(type);
  return it != spec.repose_angles_deg.end() ? it->second : paper::bed_type(type)->phi_deg;
}

bool parse_study(const std::string& text, const std::string& source, StudySpec& out, std::string& error) {
  toml::table root;
  if (!TomlReader::parse(text, source, root, error)) return false;
  TomlReader r{root, source, {}};
  StudySpec s;
  s.source = source;
  std::string failure_mode = "table7";
  // [select] is read apart (read_selection): its keys are the factors.
  std::vector<std::string> known = {
      "study.name", "study.base_scene", "study.seeds", "study.failure_mode", "matrix.types", "matrix.cohesion",
      "matrix.tip_angles_deg", "matrix.shapes", "matrix.shape_friction", "matrix.cone_frictions",
      "scale.intruder_scale", "scale.diameter_scale", "scale.box_over_width", "scale.floor_over_width",
      "scale.burial_margin", "scale.packing", "repose_angles_deg.A", "repose_angles_deg.B", "repose_angles_deg.C",
      "repose_angles_deg.D"};
  bool ok = r.known_keys(known, "select");
  ok = ok && r.text("study.name", s.name) && r.text("study.base_scene", s.base_scene) && seeds(r, s.seeds) &&
       r.text("study.failure_mode", failure_mode) && types(r, s.types) && cohesions(r, s.cohesion) &&
       r.numbers("matrix.tip_angles_deg", s.tip_angles_deg, 1, 89, 1) && shapes(r, s.shapes) &&
       r.number("matrix.shape_friction", s.shape_friction, 0, 10) &&
       r.numbers("matrix.cone_frictions", s.cone_frictions, 0, 10, 0) &&
       r.number("scale.intruder_scale", s.scale.intruder_scale, 1e-3, 10) &&
       r.number("scale.diameter_scale", s.scale.diameter_scale, 1e-3, 1e3) &&
       r.number("scale.box_over_width", s.scale.box_over_width, 1.01, 100) &&
       r.number("scale.floor_over_width", s.scale.floor_over_width, 0.05, 100) &&
       r.number("scale.burial_margin", s.scale.burial_margin, 0, 10) &&
       r.number("scale.packing", s.scale.packing, 0.3, 0.74) && repose_angles(r, s.repose_angles_deg) &&
       read_selection(r, s.select);
  if (ok && failure_mode != "table7" && failure_mode != "measured")
    ok = r.fail(r.at("study.failure_mode"), "study.failure_mode",
                "must be \"table7\" (the paper's: A, B punching; C, D general) or \"measured\" (got \"" +
                    failure_mode + "\")");
  s.measured_failure_mode = failure_mode == "measured";
  if (ok && s.name.empty()) ok = r.fail(r.at("study.name"), "study.name", "must not be empty");
  if (ok) {
    bool shape_group_has_cone = false;
    for (Shape sh : s.shapes) shape_group_has_cone = shape_group_has_cone || sh == Shape::cone;
    for (double mu : s.cone_frictions)
      if (shape_group_has_cone && same_number(mu, s.shape_friction))
        ok = r.fail(r.first_of({"matrix.cone_frictions", "matrix.shape_friction"}), "matrix.cone_frictions",
                    "holds matrix.shape_friction (" + num(s.shape_friction) +
                        "): the cone at that mu_og is already in the shape group");
  }
  if (!ok) {
    error = r.error;
    return false;
  }
  out = s;
  return true;
}

bool load_study(const std::string& path, StudySpec& out, std::string& error) {
  std::string text;
  return read_input_file(path, "study file", InputKind::file_or_fifo, text, error) &&
         parse_study(text, path, out, error);
}

bool add_selection(const std::string& option, StudySelection& select, std::string& error) {
  const std::string where = "--select " + option + ": ";
  const std::size_t eq = option.find('=');
  if (eq == std::string::npos || eq == 0) {
    error = where + "must be key=value[,value...] (keys: " + selection_keys_list() + ")";
    return false;
  }
  const std::string key = option.substr(0, eq);
  if (!is_selection_key(key)) {
    error = where + key + " is not a selection key (one of " + selection_keys_list() + ")";
    return false;
  }
  std::vector<std::string> values;
  std::string rest = option.substr(eq + 1), why;
  std::size_t at = 0;
  while (at <= rest.size()) {
    const std::size_t comma = rest.find(',', at);
    const std::string v = rest.substr(at, comma == std::string::npos ? std::string::npos : comma - at);
    if (!selection_value_ok(key, v, why)) {
      error = where + key + " " + why + " (got \"" + v + "\")";
      return false;
    }
    values.push_back(v);
    if (comma == std::string::npos) break;
    at = comma + 1;
  }
  select.keys[key] = values;
  select.where[key] = "--select " + option;
  return true;
}

std::vector<StudyCondition> study_matrix(const StudySpec& spec) {
  std::vector<StudyCondition> out;
  for (char type : spec.types)
    for (bool cohesive : spec.cohesion)
      for (unsigned seed : spec.seeds) {
        for (Shape shape : spec.shapes)
          for (double theta : spec.tip_angles_deg) out.push_back({type, cohesive, shape, theta, spec.shape_friction, seed});
        for (double theta : spec.tip_angles_deg)
          for (double mu : spec.cone_frictions) out.push_back({type, cohesive, Shape::cone, theta, mu, seed});
      }
  return out;
}

bool select_conditions(const StudySpec& spec, std::vector<StudyCondition>& out, std::string& error) {
  out.clear();
  for (const StudyCondition& c : study_matrix(spec)) {
    bool keep = true;
    for (const auto& [key, values] : spec.select.keys) {
      bool any = false;
      for (const std::string& v : values) any = any || value_matches(key, v, c);
      keep = keep && any;
    }
    if (keep) out.push_back(c);
  }
  if (!out.empty()) return true;
  std::string what;
  for (const auto& [key, where] : spec.select.where) what += (what.empty() ? "" : "; ") + where;
  error = spec.source + ": the selection keeps none of the matrix's " + std::to_string(study_matrix(spec).size()) +
          " conditions" + (what.empty() ? std::string(" (the matrix is empty)") : " (" + what + ")");
  return false;
}

}  // namespace malt::sim
