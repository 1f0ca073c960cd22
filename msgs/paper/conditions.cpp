#include "paper/conditions.hpp"

#include <cmath>
#include <cstdio>

namespace malt::paper {

const BedType* bed_type(char type) {
  // Table 1 / Sec. 2.1: angle of repose, grain friction, shape parameter, cohesive C.
  static constexpr BedType kTypes[] = {
      {'A', 17.3, 0.1, 0.05, 100}, {'B', 25.0, 0.2, 0.2, 200}, {'C', 35.6, 0.8, 0.6, 800}, {'D', 38.6, 1.0, 1.0, 1000}};
  for (const BedType& t : kTypes)
    if (t.type == type) return &t;
  return nullptr;
}

std::optional<Soil> soil_for(char type, bool cohesive) {
  const BedType* r = bed_type(type);
  if (r == nullptr) return std::nullopt;
  Soil s;
  s.friction_angle = r->phi_deg * limits::deg;
  s.grain_density = 2500;
  s.packing_fraction = 0.6;
  s.gravity = 9.8;
  s.grain_friction = r->grain_friction;
  s.cohesion = cohesive ? r->cohesion : 0.0;
  return s;
}

Intruder intruder_for(Shape shape, double tip_half_angle_deg, double interface_friction) {
  // Table 2: the two slender tips are the small size, the blunt three the large.
  const bool small = tip_half_angle_deg < 37.5;
  Intruder t;
  t.shape = shape;
  t.tip_half_angle = tip_half_angle_deg * limits::deg;
  t.base_half_width = shape == Shape::cone ? (small ? 0.0286 : 0.0429) : (small ? 0.025 : 0.0375);
  t.prism_length = small ? 0.05 : 0.075;
  t.interface_friction = interface_friction;
  return t;
}

FailureMode failure_mode_for(char type) {
  return (type == 'A' || type == 'B') ? FailureMode::punching : FailureMode::general;
}

Options options_for(char type, bool modified) {
  return modified ? Options::modified(failure_mode_for(type)) : Options::unmodified();
}

const char* shape_name(Shape shape) { return is_known(shape) ? describe(shape).label : "unknown"; }

std::string label(const Condition& c) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%c-%s-%s-%gdeg-mu%g", c.type, c.cohesive ? "cohesive" : "dry", shape_name(c.shape),
                c.tip_half_angle_deg, c.interface_friction);
  return buf;
}

}  // namespace malt::paper
