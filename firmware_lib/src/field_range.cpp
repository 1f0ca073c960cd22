// The input domain of malt/limits.hpp as one range per field.
#include "malt/field_range.hpp"

#include <cstddef>
#include <limits>

#include "malt/limits.hpp"
#include "malt/shape.hpp"

namespace malt {
namespace {

template <typename T>
constexpr FieldRange<T> closed(double lo, double hi, const char* unit) noexcept {
  FieldRange<T> r;
  r.lo = static_cast<T>(lo);
  r.hi = static_cast<T>(hi);
  r.unit = unit;
  return r;
}
template <typename T>
constexpr FieldRange<T> positive(double hi, const char* unit) noexcept {
  FieldRange<T> r = closed<T>(0.0, hi, unit);
  r.lo_open = true;
  return r;
}
template <typename T, typename Table, std::size_t N>
constexpr FieldRange<T> code(const Table (&)[N]) noexcept {
  FieldRange<T> r = closed<T>(0.0, static_cast<double>(N - 1), "");
  r.integer = true;
  return r;
}

}  // namespace

template <typename T>
FieldRange<T> field_range(Field field) noexcept {
  switch (field) {
    case Field::friction_angle: return closed<T>(0.0, limits::friction_angle_max, "rad");
    case Field::grain_density: return closed<T>(limits::grain_density_min, limits::grain_density_max, "kg/m^3");
    case Field::packing_fraction: return closed<T>(limits::packing_fraction_min, limits::packing_fraction_max, "");
    case Field::gravity: return closed<T>(limits::gravity_min, limits::gravity_max, "m/s^2");
    case Field::cohesion: return closed<T>(0.0, limits::cohesion_max, "Pa");
    case Field::grain_friction: return closed<T>(0.0, limits::grain_friction_max, "");
    case Field::shape: return code<T>(kShapes);
    case Field::tip_half_angle: return closed<T>(limits::tip_half_angle_min, limits::tip_half_angle_max, "rad");
    case Field::base_half_width: return positive<T>(limits::base_half_width_max, "m");
    case Field::prism_length: return positive<T>(limits::prism_length_max, "m");
    case Field::body_length: {
      FieldRange<T> r = closed<T>(0.0, 0.0, "m");
      r.hi = std::numeric_limits<T>::infinity();
      r.infinity_ok = true;
      return r;
    }
    case Field::interface_friction: return closed<T>(0.0, limits::interface_friction_max, "");
    case Field::tooth_count: {
      FieldRange<T> r = closed<T>(1.0, static_cast<double>(limits::tooth_count_max), "");
      r.integer = true;
      return r;
    }
    case Field::failure_mode: return code<T>(kFailureModes);
    case Field::cohesion_rule: return code<T>(kCohesionRules);
    case Field::accuracy: return code<T>(kAccuracies);
    case Field::depth: return closed<T>(-limits::depth_max, limits::depth_max, "m");
    case Field::none: break;
  }
  FieldRange<T> none;
  none.used = false;
  return none;
}

template <typename T>
FieldRange<T> field_range(Field field, const SoilT<T>& soil, const IntruderT<T>& intruder,
                          const Options& options) noexcept {
  FieldRange<T> r = field_range<T>(field);
  if (field == Field::prism_length) r.used = is_known(intruder.shape) && describe(intruder.shape).uses_prism_length;
  // Table 7 punching: C' = ψ C / μ_gg must stay within C's own bound, so
  // μ_gg ≥ ψ C / 1e9, and μ_gg > 0 even where ψ C / 1e9 rounds to zero.
  if (field == Field::grain_friction && options.failure_mode == FailureMode::punching &&
      options.cohesion_rule == CohesionRule::table7 && soil.cohesion > T(0)) {
    const T lo = soil.packing_fraction * soil.cohesion / static_cast<T>(limits::cohesion_max);
    if (lo > r.lo) r.lo = lo;
    r.lo_open = !(lo > T(0));
    r.depends = true;
    r.note = "punching with cohesion_rule table7 and C > 0: C' = psi C / mu_gg must not exceed 1e9 Pa";
  }
  return r;
}

template FieldRange<float> field_range<float>(Field) noexcept;
template FieldRange<double> field_range<double>(Field) noexcept;
template FieldRange<float> field_range(Field, const SoilT<float>&, const IntruderT<float>&, const Options&) noexcept;
template FieldRange<double> field_range(Field, const SoilT<double>&, const IntruderT<double>&,
                                        const Options&) noexcept;

}  // namespace malt
