#include "io/run_messages.hpp"

#include <cmath>

namespace malt::sim {

std::string run_id_of(const Scene& s) { return s.name + "-seed" + std::to_string(s.seed); }

malt_rt::dem_run_header_t run_header(const PenetrationRun& run) {
  const Scene& s = run.scene();
  const RunState& st = run.state();
  malt_rt::dem_run_header_t h{};
  h.utime = static_cast<std::int64_t>(std::llround(run.world().time() * 1e6));
  h.run_id = run_id_of(s);
  h.scene = s.source.empty() ? s.name : s.source;
  h.bed_type = s.bed_type;
  h.friction_angle = s.repose_angle;
  h.grain_density = s.world.material.density;
  h.packing_fraction = st.bed.packing_fraction;
  h.gravity = s.world.gravity;
  h.cohesion = (s.world.effects & kCohesion) ? s.world.grains.cohesion : 0.0;
  h.grain_friction = s.world.grains.friction;
  h.rolling_shape = s.world.grains.rolling_shape;
  // -1 in the scene: as measured from the strain-rate field once a window
  // has a verdict (the results' log); still -1 before (the live header).
  h.failure_mode = static_cast<std::int8_t>(s.failure_mode >= 0 ? s.failure_mode : measured_failure_mode(st.strain));
  h.shape = static_cast<std::int8_t>(s.penetration.intruder.shape);
  h.tip_half_angle = s.penetration.intruder.tip_half_angle;
  h.base_half_width = s.penetration.intruder.base_half_width;
  h.prism_length = s.penetration.intruder.prism_length;
  h.interface_friction = s.world.grains.intruder_friction;
  h.velocity = s.penetration.velocity;
  h.surface_height = st.bed.surface_height;
  h.engine = "malt-sim";
  h.particle_count = static_cast<std::int64_t>(run.world().particles().size());
  for (double d : s.bed.diameters) h.diameters.push_back(d * s.bed.diameter_scale);
  h.num_diameters = static_cast<std::int32_t>(h.diameters.size());
  h.diameter_scale = s.bed.diameter_scale;
  h.youngs_modulus = s.world.material.youngs_modulus;
  h.poisson_ratio = s.world.material.poisson_ratio;
  h.restitution = s.world.material.restitution;
  h.timestep = s.world.timestep;
  h.bed_size[0] = s.bed.size_x;
  h.bed_size[1] = s.bed.size_y;
  h.bed_size[2] = st.bed.surface_height;
  std::string list = effect_list(s.world.effects);
  for (std::size_t start = 0; start <= list.size();) {
    const std::size_t comma = list.find(',', start);
    h.effects.push_back(list.substr(start, comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  h.num_effects = static_cast<std::int32_t>(h.effects.size());
  return h;
}

malt_rt::penetration_sample_t run_sample(const PenetrationRun& run, const Sample& s, int index) {
  malt_rt::penetration_sample_t m{};
  m.utime = static_cast<std::int64_t>(std::llround(s.time * 1e6));
  m.run_id = run_id_of(run.scene());
  m.index = index;
  m.depth = s.depth;
  m.velocity = run.scene().penetration.velocity;
  m.force_z = s.force.z();
  m.force_x = s.force.x();
  m.force_y = s.force.y();
  return m;
}

malt_rt::dem_run_end_t run_end(const PenetrationRun& run, int status, double wall_time, const std::string& message) {
  malt_rt::dem_run_end_t e{};
  e.utime = static_cast<std::int64_t>(std::llround(run.world().time() * 1e6));
  e.run_id = run_id_of(run.scene());
  e.status = static_cast<std::int8_t>(status);
  e.samples_sent = static_cast<std::int32_t>(run.state().samples.size());
  e.wall_time = wall_time;
  e.message = message;
  return e;
}

}  // namespace malt::sim
