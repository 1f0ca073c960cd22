#include "malt/status.hpp"

namespace malt {

const char* status_name(Status s) noexcept {
  switch (s) {
    case Status::ok: return "ok";
    case Status::not_finite: return "not finite (NaN or Inf)";
    case Status::out_of_range: return "out of range";
    case Status::inconsistent: return "inconsistent with other fields";
    case Status::not_configured: return "model not configured";
  }
  return "unknown status";
}

const char* field_name(Field f) noexcept {
  switch (f) {
    case Field::none: return "none";
    case Field::friction_angle: return "soil.friction_angle";
    case Field::grain_density: return "soil.grain_density";
    case Field::packing_fraction: return "soil.packing_fraction";
    case Field::gravity: return "soil.gravity";
    case Field::cohesion: return "soil.cohesion";
    case Field::grain_friction: return "soil.grain_friction";
    case Field::shape: return "intruder.shape";
    case Field::tip_half_angle: return "intruder.tip_half_angle";
    case Field::base_half_width: return "intruder.base_half_width";
    case Field::prism_length: return "intruder.prism_length";
    case Field::body_length: return "intruder.body_length";
    case Field::interface_friction: return "intruder.interface_friction";
    case Field::tooth_count: return "intruder.tooth_count";
    case Field::failure_mode: return "options.failure_mode";
    case Field::cohesion_rule: return "options.cohesion_rule";
    case Field::accuracy: return "options.accuracy";
    case Field::depth: return "depth";
  }
  return "unknown field";
}

}  // namespace malt
