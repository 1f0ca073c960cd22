// The one case the Cortex-M4 self-test checks, shared by the firmware
// (float, target) and by gen_expected (double, host) so both evaluate the
// same inputs: the paper's type C bed with C = 800 Pa and its 30° cone.
#pragma once
#include "malt/model.hpp"
#include "malt/params.hpp"

namespace malt_selftest {

/// Depths [m]: above the surface, the surface, inside the 30° tip
/// (h = R / tan Θ ≈ 49.5 mm), at its top and down the shaft.
constexpr float kDepths[] = {-0.01f, 0.0f, 0.002f, 0.01f, 0.02f, 0.03f, 0.045f, 0.0495f, 0.08f, 0.25f};
constexpr int kDepthCount = static_cast<int>(sizeof(kDepths) / sizeof(kDepths[0]));

constexpr malt::Accuracy kAccuracies[] = {malt::Accuracy::fast, malt::Accuracy::standard};
constexpr int kAccuracyCount = static_cast<int>(sizeof(kAccuracies) / sizeof(kAccuracies[0]));

/// The float defaults, widened without rounding: the host reference then
/// sees bit-for-bit the inputs the target sees, and any difference is the
/// target's float arithmetic.
template <typename T>
malt::SoilT<T> soil() {
  const malt::Soilf f;
  malt::SoilT<T> s;
  s.friction_angle = static_cast<T>(f.friction_angle);
  s.grain_density = static_cast<T>(f.grain_density);
  s.packing_fraction = static_cast<T>(f.packing_fraction);
  s.gravity = static_cast<T>(f.gravity);
  s.cohesion = T(800);
  s.grain_friction = static_cast<T>(f.grain_friction);
  return s;
}

template <typename T>
malt::IntruderT<T> intruder() {
  const malt::Intruderf f;
  malt::IntruderT<T> t;
  t.shape = f.shape;
  t.tip_half_angle = static_cast<T>(f.tip_half_angle);
  t.base_half_width = static_cast<T>(f.base_half_width);
  t.prism_length = static_cast<T>(f.prism_length);
  t.body_length = static_cast<T>(f.body_length);
  t.interface_friction = static_cast<T>(f.interface_friction);
  t.tooth_count = f.tooth_count;
  return t;
}

inline malt::Options options(malt::Accuracy accuracy) {
  malt::Options o;  // general failure, Table 7 C', Eq. 15 on
  o.accuracy = accuracy;
  return o;
}

}  // namespace malt_selftest
