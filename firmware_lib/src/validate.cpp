// Input validation of configure(): every field is checked for NaN/Inf and for
// the documented domain (limits.hpp, docs/model.md), and the first bad field
// is named.
#include <cmath>

#include "malt/limits.hpp"
#include "malt/model.hpp"

namespace malt {
namespace {

template <typename T>
bool check(ConfigResult& r, Field field, T value, T lo, T hi) noexcept {
  if (!r.ok()) return false;
  if (!std::isfinite(value)) {
    r = ConfigResult{Status::not_finite, field};
  } else if (!(value >= lo && value <= hi)) {
    r = ConfigResult{Status::out_of_range, field};
  }
  return r.ok();
}

template <typename T>
bool check_positive(ConfigResult& r, Field field, T value, T hi) noexcept {
  if (!check(r, field, value, T(0), hi)) return false;
  if (!(value > T(0))) r = ConfigResult{Status::out_of_range, field};
  return r.ok();
}

}  // namespace

template <typename T>
ConfigResult Model<T>::validate(const SoilT<T>& soil, const IntruderT<T>& intruder,
                                const Options& options) noexcept {
  ConfigResult r;
  // Soil. Upper bounds keep every product of Eq. 4 finite in float.
  check(r, Field::friction_angle, soil.friction_angle, T(0), T(limits::friction_angle_max));
  check_positive(r, Field::grain_density, soil.grain_density, T(3e4));
  check_positive(r, Field::packing_fraction, soil.packing_fraction, T(limits::packing_fraction_max));
  check_positive(r, Field::gravity, soil.gravity, T(2e3));
  check(r, Field::cohesion, soil.cohesion, T(0), T(1e9));
  check(r, Field::grain_friction, soil.grain_friction, T(0), T(10));
  // Intruder.
  if (r.ok() && !is_known(intruder.shape)) r = ConfigResult{Status::out_of_range, Field::shape};
  check(r, Field::tip_half_angle, intruder.tip_half_angle, T(limits::tip_half_angle_min),
        T(limits::tip_half_angle_max));
  check_positive(r, Field::base_half_width, intruder.base_half_width, T(100));
  if (describe(intruder.shape).uses_prism_length)
    check_positive(r, Field::prism_length, intruder.prism_length, T(1000));
  if (r.ok()) {  // body_length may be +inf (an endless shaft), never NaN or negative
    if (std::isnan(intruder.body_length)) r = ConfigResult{Status::not_finite, Field::body_length};
    else if (!(intruder.body_length >= T(0))) r = ConfigResult{Status::out_of_range, Field::body_length};
  }
  check(r, Field::interface_friction, intruder.interface_friction, T(0), T(10));
  if (r.ok() && (intruder.tooth_count < 1 || intruder.tooth_count > limits::tooth_count_max))
    r = ConfigResult{Status::out_of_range, Field::tooth_count};
  // Options.
  if (r.ok() && static_cast<unsigned>(options.failure_mode) > 1U) r = ConfigResult{Status::out_of_range, Field::failure_mode};
  if (r.ok() && static_cast<unsigned>(options.cohesion_rule) > 1U) r = ConfigResult{Status::out_of_range, Field::cohesion_rule};
  if (r.ok() && static_cast<unsigned>(options.accuracy) > 3U) r = ConfigResult{Status::out_of_range, Field::accuracy};
  // Table 7 punching divides C by μ_gg.
  if (r.ok() && options.failure_mode == FailureMode::punching && options.cohesion_rule == CohesionRule::table7 &&
      soil.cohesion > T(0) && !(soil.grain_friction > T(0)))
    r = ConfigResult{Status::inconsistent, Field::grain_friction};
  return r;
}

template ConfigResult Model<float>::validate(const SoilT<float>&, const IntruderT<float>&, const Options&) noexcept;
template ConfigResult Model<double>::validate(const SoilT<double>&, const IntruderT<double>&, const Options&) noexcept;

}  // namespace malt
