#include "run_header_model.hpp"

#include <cmath>

namespace malt {

FailureMode failure_mode_of(const malt_rt::dem_run_header_t& h) {
  if (h.failure_mode == 1) return FailureMode::punching;
  if (h.failure_mode == 0) return FailureMode::general;
  return h.friction_angle < 30.0 * limits::deg ? FailureMode::punching : FailureMode::general;
}

void model_inputs(const malt_rt::dem_run_header_t& h, Soil& soil, Intruder& tool) {
  soil.friction_angle = h.friction_angle;
  soil.grain_density = h.grain_density;
  soil.packing_fraction = h.packing_fraction;
  soil.gravity = h.gravity;
  soil.cohesion = h.cohesion;
  soil.grain_friction = h.grain_friction;
  tool.shape = static_cast<Shape>(h.shape < 0 ? 255 : h.shape);
  tool.tip_half_angle = h.tip_half_angle;
  tool.base_half_width = h.base_half_width;
  tool.prism_length = h.prism_length;
  tool.interface_friction = h.interface_friction;
  tool.body_length = INFINITY;
  tool.tooth_count = 1;
}

}  // namespace malt
