#include "validate/synthetic.hpp"

#include <cmath>
#include <random>

#include "channels.hpp"
#include "malt_rt/dem_run_end_t.hpp"
#include "malt_rt/dem_run_header_t.hpp"
#include "malt_rt/penetration_sample_t.hpp"
#include "run_header_model.hpp"
#include "validate/validator.hpp"

namespace malt::validate {
namespace {

template <typename Msg>
LcmMessage encode(std::int64_t utime, const char* channel, const Msg& msg) {
  LcmMessage m;
  m.utime = utime;
  m.channel = channel;
  m.bytes.resize(static_cast<std::size_t>(msg.getEncodedSize()));
  msg.encode(m.bytes.data(), 0, static_cast<int>(m.bytes.size()));
  return m;
}

malt_rt::dem_run_header_t header_for(const paper::Condition& c, const std::string& run_id) {
  const Soil soil = *paper::soil_for(c.type, c.cohesive);
  const Intruder tool = paper::intruder_for(c.shape, c.tip_half_angle_deg, c.interface_friction);
  malt_rt::dem_run_header_t h{};
  h.run_id = run_id;
  h.scene = "synthetic " + paper::label(c);
  h.bed_type = std::string(1, c.type);
  h.friction_angle = soil.friction_angle;
  h.grain_density = soil.grain_density;
  h.packing_fraction = soil.packing_fraction;
  h.gravity = soil.gravity;
  h.cohesion = soil.cohesion;
  h.grain_friction = soil.grain_friction;
  h.rolling_shape = 0;
  h.failure_mode = static_cast<std::int8_t>(paper::failure_mode_for(c.type));
  h.shape = static_cast<std::int8_t>(c.shape);
  h.tip_half_angle = tool.tip_half_angle;
  h.base_half_width = tool.base_half_width;
  h.prism_length = tool.prism_length;
  h.interface_friction = tool.interface_friction;
  h.velocity = 0.05;
  h.surface_height = 0.18;
  h.engine = "synthetic";
  h.particle_count = 0;
  h.num_diameters = 0;
  h.diameter_scale = 1;
  h.youngs_modulus = 1e9;
  h.poisson_ratio = 0.25;
  h.restitution = 0.9;
  h.timestep = 4e-6;
  h.bed_size[0] = h.bed_size[1] = 0.3;
  h.bed_size[2] = 0.18;
  h.num_effects = 0;
  return h;
}

}  // namespace

std::vector<paper::Condition> small_condition_set() {
  std::vector<paper::Condition> out;
  for (char type : {'A', 'B', 'C', 'D'})
    for (bool cohesive : {false, true})
      for (double theta : {30.0, 60.0}) out.push_back(paper::Condition{type, cohesive, Shape::cone, theta, 0.3});
  return out;
}

std::vector<LcmMessage> synthetic_stream(const std::vector<paper::Condition>& conditions, const SyntheticOptions& opt) {
  std::mt19937_64 rng(opt.seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::vector<LcmMessage> out;
  std::int64_t utime = 1700000000000000;
  int run_number = 0;
  for (const paper::Condition& c : conditions) {
    const std::string run_id = "synth-" + std::to_string(run_number++) + "-" + paper::label(c) + opt.run_id_suffix;
    const malt_rt::dem_run_header_t h = header_for(c, run_id);
    out.push_back(encode(utime, channels::dem_header, h));
    Soil soil;
    Intruder tool;
    model_inputs(h, soil, tool);
    Modeld truth;
    Modeld::configure(soil, tool, Options::modified(failure_mode_of(h)), truth);
    const double h_tip = truth.geometry().tip_height();
    std::int32_t sent = 0;
    for (int i = 0; i < opt.samples_per_run; ++i) {
      malt_rt::penetration_sample_t s{};
      s.run_id = run_id;
      s.index = i;
      s.depth = h_tip * (i + 1) / opt.samples_per_run;
      s.velocity = 0.05;
      s.utime = static_cast<std::int64_t>(std::llround(s.depth / s.velocity * 1e6));
      s.force_z = truth.force(s.depth).force / opt.k_true * (1.0 + opt.noise * gauss(rng));
      out.push_back(encode(utime + s.utime, channels::dem_sample, s));
      ++sent;
      if (opt.faults && run_number == 1 && i == 10) {  // a repeated sample and an out-of-order pair
        out.push_back(out.back());
        std::swap(out[out.size() - 2], out[out.size() - 3]);
      }
    }
    malt_rt::dem_run_end_t e{};
    e.run_id = run_id;
    e.status = 0;
    e.samples_sent = sent;
    e.wall_time = 0;
    const bool drop_end = opt.faults && run_number == 2;
    if (!drop_end) out.push_back(encode(utime + 5000000, channels::dem_end, e));
    utime += 10000000;
  }
  if (opt.faults) {
    malt_rt::penetration_sample_t orphan{};
    orphan.run_id = "no-such-run";
    out.push_back(encode(utime, channels::dem_sample, orphan));
    LcmMessage garbage;
    garbage.utime = utime + 1;
    garbage.channel = channels::dem_header;
    garbage.bytes = {0xde, 0xad, 0xbe, 0xef, 0x00, 0x01};
    out.push_back(garbage);
    LcmMessage unknown = garbage;
    unknown.channel = "SOMEONE_ELSES_CHANNEL";
    out.push_back(unknown);
    malt_rt::dem_run_header_t bad = header_for(conditions.front(), "rejected-header");
    bad.tip_half_angle = 90.0 * limits::deg;  // a flat punch: the model rejects it by name
    out.push_back(encode(utime + 2, channels::dem_header, bad));
    malt_rt::dem_run_end_t bad_end{};
    bad_end.run_id = "rejected-header";
    out.push_back(encode(utime + 3, channels::dem_end, bad_end));
  }
  return out;
}

}  // namespace malt::validate
