// malt.h's parameter structs as the C++ ones (shared by the model's and the
// identifier's C API). An out-of-range enum code becomes 255, which
// validation refuses and names.
#pragma once
#include <cstdint>

#include "malt.h"
#include "malt/params.hpp"

namespace malt::c_api {

template <typename T>
inline malt::SoilT<T> to_soil(const malt_soil& s) {
  malt::SoilT<T> o;
  o.friction_angle = static_cast<T>(s.friction_angle);
  o.grain_density = static_cast<T>(s.grain_density);
  o.packing_fraction = static_cast<T>(s.packing_fraction);
  o.gravity = static_cast<T>(s.gravity);
  o.cohesion = static_cast<T>(s.cohesion);
  o.grain_friction = static_cast<T>(s.grain_friction);
  return o;
}

template <typename T>
inline malt::IntruderT<T> to_intruder(const malt_intruder& t) {
  malt::IntruderT<T> o;
  o.shape = static_cast<malt::Shape>(t.shape < 0 ? 255 : (t.shape > 255 ? 255 : t.shape));
  o.tip_half_angle = static_cast<T>(t.tip_half_angle);
  o.base_half_width = static_cast<T>(t.base_half_width);
  o.prism_length = static_cast<T>(t.prism_length);
  o.body_length = static_cast<T>(t.body_length);
  o.interface_friction = static_cast<T>(t.interface_friction);
  o.tooth_count = t.tooth_count;
  return o;
}

inline std::uint8_t clamp_enum(int v) { return static_cast<std::uint8_t>(v < 0 || v > 255 ? 255 : v); }

inline malt::Options to_options(const malt_options& p) {
  malt::Options o;
  o.failure_mode = static_cast<malt::FailureMode>(clamp_enum(p.failure_mode));
  o.cohesion_rule = static_cast<malt::CohesionRule>(clamp_enum(p.cohesion_rule));
  o.interface_friction = p.interface_friction != 0;
  o.accuracy = static_cast<malt::Accuracy>(clamp_enum(p.accuracy));
  return o;
}

}  // namespace malt::c_api
