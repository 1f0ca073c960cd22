// Input validation of configure(): every field is checked for NaN/Inf and
// against its range (malt/field_range.hpp, the one table every front end
// quotes), and the first bad field is named.
#include <cmath>

#include "malt/field_range.hpp"
#include "malt/model.hpp"

namespace malt {
namespace {

/// NaN or ±Inf (except +Inf where the field takes it) is not_finite; outside
/// the field's own range out_of_range; inside it but outside the range the
/// other fields allow, inconsistent.
template <typename T>
void check(ConfigResult& r, Field field, T value, const SoilT<T>& soil, const IntruderT<T>& intruder,
           const Options& options) noexcept {
  if (!r.ok()) return;
  const FieldRange<T> alone = field_range<T>(field);
  if (std::isnan(value) || (std::isinf(value) && !(alone.infinity_ok && value > T(0)))) {
    r = ConfigResult{Status::not_finite, field};
  } else if (!in_range(value, alone)) {
    r = ConfigResult{Status::out_of_range, field};
  } else if (!in_range(value, field_range(field, soil, intruder, options))) {
    r = ConfigResult{Status::inconsistent, field};
  }
}

/// An enum or count stored as an integer: out_of_range outside its codes.
template <typename T>
void check_code(ConfigResult& r, Field field, unsigned value) noexcept {
  if (!r.ok()) return;
  if (!in_range(static_cast<T>(value), field_range<T>(field))) r = ConfigResult{Status::out_of_range, field};
}

}  // namespace

template <typename T>
ConfigResult Model<T>::validate(const SoilT<T>& soil, const IntruderT<T>& intruder,
                                const Options& options) noexcept {
  ConfigResult r;
  const auto& s = soil;
  const auto& t = intruder;
  const auto& o = options;
  // Soil (μ_gg last: its range depends on ψ and C).
  check(r, Field::friction_angle, s.friction_angle, s, t, o);
  check(r, Field::grain_density, s.grain_density, s, t, o);
  check(r, Field::packing_fraction, s.packing_fraction, s, t, o);
  check(r, Field::gravity, s.gravity, s, t, o);
  check(r, Field::cohesion, s.cohesion, s, t, o);
  // Options before μ_gg: its range depends on the failure mode and rule.
  check_code<T>(r, Field::failure_mode, static_cast<unsigned>(o.failure_mode));
  check_code<T>(r, Field::cohesion_rule, static_cast<unsigned>(o.cohesion_rule));
  check_code<T>(r, Field::accuracy, static_cast<unsigned>(o.accuracy));
  check(r, Field::grain_friction, s.grain_friction, s, t, o);
  // Intruder.
  check_code<T>(r, Field::shape, static_cast<unsigned>(t.shape));
  check(r, Field::tip_half_angle, t.tip_half_angle, s, t, o);
  check(r, Field::base_half_width, t.base_half_width, s, t, o);
  if (r.ok() && describe(t.shape).uses_prism_length) check(r, Field::prism_length, t.prism_length, s, t, o);
  check(r, Field::body_length, t.body_length, s, t, o);
  check(r, Field::interface_friction, t.interface_friction, s, t, o);
  check_code<T>(r, Field::tooth_count, t.tooth_count);
  return r;
}

template ConfigResult Model<float>::validate(const SoilT<float>&, const IntruderT<float>&, const Options&) noexcept;
template ConfigResult Model<double>::validate(const SoilT<double>&, const IntruderT<double>&, const Options&) noexcept;

}  // namespace malt
