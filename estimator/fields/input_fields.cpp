#include "fields/input_fields.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace malt::fields {
namespace {

constexpr double kPerDeg = 1.0 / limits::deg;

template <typename E, std::size_t N>
std::vector<std::string> names_of(const EnumName<E> (&rows)[N]) {
  std::vector<std::string> out;
  for (const auto& r : rows) out.emplace_back(r.name);
  return out;
}

template <typename E, std::size_t N>
bool set_by_name(const EnumName<E> (&rows)[N], const std::string& name, E& out) {
  for (const auto& r : rows) {
    if (name == r.name) {
      out = r.value;
      return true;
    }
  }
  return false;
}

template <typename E, std::size_t N>
std::string name_of(const EnumName<E> (&rows)[N], E value) {
  for (const auto& r : rows)
    if (r.value == value) return r.name;
  return std::to_string(static_cast<unsigned>(value));
}

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace

const std::vector<InputField>& input_fields() {
  static const std::vector<InputField> rows = {
      {Field::friction_angle, "soil.friction_angle_deg", Kind::real, kPerDeg, "deg",
       "phi, angle of repose = internal friction angle"},
      {Field::grain_density, "soil.grain_density", Kind::real, 1, "kg/m^3", "rho_g, density of one grain"},
      {Field::packing_fraction, "soil.packing_fraction", Kind::real, 1, "", "psi, solid volume fraction of the bed"},
      {Field::gravity, "soil.gravity", Kind::real, 1, "m/s^2", "g (Earth 9.81, Moon 1.62, Mars 3.71)"},
      {Field::cohesion, "soil.cohesion", Kind::real, 1, "Pa",
       "C, cohesive stress: the DEM parameter under cohesion_rule table7, a bulk cohesion under as_given"},
      {Field::grain_friction, "soil.grain_friction", Kind::real, 1, "", "mu_gg, grain-grain sliding friction"},
      {Field::shape, "intruder.shape", Kind::choice, 1, "", "tip shape (Table 2)"},
      {Field::tip_half_angle, "intruder.tip_half_angle_deg", Kind::real, kPerDeg, "deg",
       "Theta, tip half-angle from the vertical axis"},
      {Field::base_half_width, "intruder.base_half_width", Kind::real, 1, "m",
       "R (cone) or l (pyramid, prism): half width at the top of the tip"},
      {Field::prism_length, "intruder.prism_length", Kind::real, 1, "m", "l_c, length of the triangular prism"},
      {Field::body_length, "intruder.body_length", Kind::real, 1, "m",
       "constant-section body above the tip (inf: endless)"},
      {Field::interface_friction, "intruder.interface_friction", Kind::real, 1, "", "mu_og, intruder-grain friction"},
      {Field::tooth_count, "intruder.tooth_count", Kind::count, 1, "", "N identical, non-interacting teeth"},
      {Field::failure_mode, "model.failure_mode", Kind::choice, 1, "",
       "general (Eq. 7-8) or punching (Eq. 14), Table 7"},
      {Field::cohesion_rule, "model.cohesion_rule", Kind::choice, 1, "",
       "table7: C is the DEM interparticle parameter, C' = psi C / mu_gg in punching; as_given: C is a measured bulk "
       "cohesion, C' = C"},
      {Field::none, "model.interface_friction", Kind::flag, 1, "", "apply Eq. 15 (true or false)"},
      {Field::accuracy, "model.accuracy", Kind::choice, 1, "", "Eq. 7-8 set-up: fast (default), low, standard, high"},
  };
  return rows;
}

const InputField* find_field(Field field) {
  if (field == Field::none) return nullptr;
  for (const InputField& f : input_fields())
    if (f.field == field) return &f;
  return nullptr;
}

const InputField* find_key(const std::string& key) {
  for (const InputField& f : input_fields())
    if (key == f.key) return &f;
  return nullptr;
}

std::vector<std::string> choice_names(Field field) {
  switch (field) {
    case Field::shape: {
      std::vector<std::string> out;
      for (const ShapeInfo& s : kShapes) out.emplace_back(s.name);
      return out;
    }
    case Field::failure_mode: return names_of(kFailureModes);
    case Field::cohesion_rule: return names_of(kCohesionRules);
    case Field::accuracy: return names_of(kAccuracies);
    default: return {};
  }
}

bool set_choice(Field field, const std::string& name, Intruder& intruder, Options& options) {
  switch (field) {
    case Field::shape:
      for (const ShapeInfo& s : kShapes) {
        if (name == s.name) {
          intruder.shape = s.shape;
          return true;
        }
      }
      return false;
    case Field::failure_mode: return set_by_name(kFailureModes, name, options.failure_mode);
    case Field::cohesion_rule: return set_by_name(kCohesionRules, name, options.cohesion_rule);
    case Field::accuracy: return set_by_name(kAccuracies, name, options.accuracy);
    default: return false;
  }
}

std::string choice_name(Field field, const Intruder& intruder, const Options& options) {
  switch (field) {
    case Field::shape:
      return is_known(intruder.shape) ? describe(intruder.shape).name
                                      : std::to_string(static_cast<unsigned>(intruder.shape));
    case Field::failure_mode: return name_of(kFailureModes, options.failure_mode);
    case Field::cohesion_rule: return name_of(kCohesionRules, options.cohesion_rule);
    case Field::accuracy: return name_of(kAccuracies, options.accuracy);
    default: return "";
  }
}

double user_value(Field field, const Soil& s, const Intruder& t) {
  const InputField* row = find_field(field);
  const double scale = row != nullptr ? row->per_si : 1.0;
  switch (field) {
    case Field::friction_angle: return s.friction_angle * scale;
    case Field::grain_density: return s.grain_density;
    case Field::packing_fraction: return s.packing_fraction;
    case Field::gravity: return s.gravity;
    case Field::cohesion: return s.cohesion;
    case Field::grain_friction: return s.grain_friction;
    case Field::tip_half_angle: return t.tip_half_angle * scale;
    case Field::base_half_width: return t.base_half_width;
    case Field::prism_length: return t.prism_length;
    case Field::body_length: return t.body_length;
    case Field::interface_friction: return t.interface_friction;
    case Field::tooth_count: return t.tooth_count;
    default: return std::nan("");
  }
}

void set_user_value(Field field, double v, Soil& s, Intruder& t) {
  const InputField* row = find_field(field);
  const double si = row != nullptr ? v / row->per_si : v;
  switch (field) {
    case Field::friction_angle: s.friction_angle = si; break;
    case Field::grain_density: s.grain_density = si; break;
    case Field::packing_fraction: s.packing_fraction = si; break;
    case Field::gravity: s.gravity = si; break;
    case Field::cohesion: s.cohesion = si; break;
    case Field::grain_friction: s.grain_friction = si; break;
    case Field::tip_half_angle: t.tip_half_angle = si; break;
    case Field::base_half_width: t.base_half_width = si; break;
    case Field::prism_length: t.prism_length = si; break;
    case Field::body_length: t.body_length = si; break;
    case Field::interface_friction: t.interface_friction = si; break;
    default: break;
  }
}

std::string number(double value, double other) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char a[40], b[40];
  for (int digits = 6; digits <= 17; ++digits) {
    std::snprintf(a, sizeof a, "%.*g", digits, value);
    std::snprintf(b, sizeof b, "%.*g", digits, other);
    if (value == other || std::string(a) != b) break;
  }
  return a;
}

std::string allowed(Field field, const Soil& soil, const Intruder& intruder, const Options& options) {
  const InputField* row = find_field(field);
  if (row == nullptr) return "";
  if (row->kind == Kind::choice) return "must be one of " + join(choice_names(field));
  const FieldRange<double> r = field_range(field, soil, intruder, options);
  const double v = user_value(field, soil, intruder);
  const double lo = r.lo * row->per_si, hi = r.hi * row->per_si;
  // Print each bound with the digits that tell it from the value refused.
  std::string text = std::string("must be ") + (r.integer ? "a whole number in " : "in ") + (r.lo_open ? "(" : "[") +
                     number(lo, v) + ", " + number(hi, v) + "]";
  if (*row->unit != '\0') text += std::string(" ") + row->unit;
  if (r.infinity_ok) text += " (inf: endless)";
  if (r.depends) text += std::string(" (") + r.note + ")";
  return text;
}

std::string rejection(const ConfigResult& result, const Soil& soil, const Intruder& intruder, const Options& options,
                      const std::string& key, const std::string& written) {
  const InputField* row = find_field(result.field);
  const std::string name = !key.empty() ? key : (row != nullptr ? row->key : field_name(result.field));
  std::string value = written;
  if (value.empty() && row != nullptr) {
    if (row->kind == Kind::choice) {
      value = choice_name(result.field, intruder, options);
    } else {
      const double v = user_value(result.field, soil, intruder);
      const FieldRange<double> r = field_range(result.field, soil, intruder, options);
      const double nearest = std::fabs(v - r.lo * row->per_si) < std::fabs(v - r.hi * row->per_si)
                                 ? r.lo * row->per_si
                                 : r.hi * row->per_si;
      value = number(v, nearest);
    }
  }
  return name + " = " + value + " is " + status_name(result.status) + ": " +
         allowed(result.field, soil, intruder, options);
}

std::string flag_names(std::uint8_t flags) {
  struct Name {
    std::uint8_t bit;
    const char* name;
  };
  static constexpr Name kNames[] = {{flag_above_surface, "above_surface"},
                                    {flag_past_tip, "past_tip"},
                                    {flag_past_body, "past_body"},
                                    {flag_beyond_tested, "beyond_tested"}};
  std::string out;
  for (const Name& n : kNames)
    if (flags & n.bit) out += (out.empty() ? "" : "+") + std::string(n.name);
  return out.empty() ? "ok" : out;
}

}  // namespace malt::fields
