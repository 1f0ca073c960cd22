#include "scene/scene.hpp"

#include <cmath>
#include <fstream>
#include <random>
#include <sstream>

#include "toml_reader.hpp"

namespace malt::sim {

bool parse_scene(const std::string& text, const std::string& source, Scene& out, std::string& error) {
  toml::table root;
  if (!config::TomlReader::parse(text, source, root, error)) return false;
  config::TomlReader r{root, source, {}};
  Scene s;
  s.source = source;
  WorldSettings& w = s.world;
  // Effects: each one on or off; Hertz and gravity are always on.
  bool damping = true, tangential = true, rolling = true, twisting = true, cohesion = false;
  std::string shape = "cone";
  double tip_deg = 30;
  bool ok = r.known_keys({"scene.name", "scene.seed", "scene.bed_type", "scene.repose_angle_deg",
                          "scene.failure_mode", "scene.threads", "material.youngs_modulus",
                          "material.poisson_ratio", "material.restitution", "material.density",
                          "effects.damping", "effects.tangential", "effects.rolling", "effects.twisting",
                          "effects.cohesion", "grains.friction", "grains.rolling_shape", "grains.cohesion",
                          "grains.cohesion_range", "bed.size_x", "bed.size_y", "bed.particles", "bed.diameters",
                          "bed.number_ratio", "bed.diameter_scale", "engine.timestep", "engine.gravity",
                          "engine.skin_fraction", "engine.parallel_min_grains", "preparation.rain_friction", "preparation.rain_rolling_shape",
                          "preparation.settle_time_max", "preparation.settle_speed", "preparation.relax_time",
                          "intruder.shape", "intruder.tip_half_angle_deg", "intruder.base_half_width",
                          "intruder.prism_length", "intruder.body_length", "intruder.interface_friction",
                          "penetration.velocity", "penetration.start_gap", "penetration.target_depth",
                          "penetration.sample_dz", "output.directory", "output.lcm_url",
                          "output.vtk_every_depth", "output.checkpoint_every_s"}) &&
            r.text("scene.name", s.name) && r.integer("scene.seed", s.seed, 0, 4294967295LL) &&
            r.text("scene.bed_type", s.bed_type) && r.degrees("scene.repose_angle_deg", s.repose_angle, 0, 60) &&
            r.integer("scene.failure_mode", s.failure_mode, -1, 1) && r.integer("scene.threads", s.threads, 0, 1024) &&
            r.number("material.youngs_modulus", w.material.youngs_modulus, 1e3, 1e13) &&
            r.number("material.poisson_ratio", w.material.poisson_ratio, 0, 0.49) &&
            r.number("material.restitution", w.material.restitution, 0.01, 1) &&
            r.number("material.density", w.material.density, 1, 1e5) && r.boolean("effects.damping", damping) &&
            r.boolean("effects.tangential", tangential) && r.boolean("effects.rolling", rolling) &&
            r.boolean("effects.twisting", twisting) && r.boolean("effects.cohesion", cohesion) &&
            r.number("grains.friction", w.grains.friction, 0, 10) &&
            r.number("grains.rolling_shape", w.grains.rolling_shape, 0, 10) &&
            r.number("grains.cohesion", w.grains.cohesion, 0, 1e7) &&
            r.number("grains.cohesion_range", w.grains.cohesion_range, 1e-6, 1) &&
            r.number("bed.size_x", s.bed.size_x, 1e-3, 10) && r.number("bed.size_y", s.bed.size_y, 1e-3, 10) &&
            r.integer("bed.particles", s.bed.particles, 1, 50000000) &&
            r.numbers("bed.diameters", s.bed.diameters, 1e-6, 1, 1) &&
            r.numbers("bed.number_ratio", s.bed.number_ratio, 0, 1e6, 1) &&
            r.number("bed.diameter_scale", s.bed.diameter_scale, 1e-3, 1e3) &&
            r.number("engine.timestep", w.timestep, 1e-10, 1e-2) && r.number("engine.gravity", w.gravity, 0, 1000) &&
            r.number("engine.skin_fraction", w.skin_fraction, 0.01, 1) &&
            r.integer("engine.parallel_min_grains", w.parallel_min_grains, 0, 4294967295LL) &&
            r.number("preparation.rain_friction", s.preparation.rain_friction, 0, 10) &&
            r.number("preparation.rain_rolling_shape", s.preparation.rain_rolling_shape, 0, 10) &&
            r.number("preparation.settle_time_max", s.preparation.settle_time_max, 1e-4, 1e4) &&
            r.number("preparation.settle_speed", s.preparation.settle_speed, 1e-9, 10) &&
            r.number("preparation.relax_time", s.preparation.relax_time, 0, 1e4) && r.text("intruder.shape", shape) &&
            r.number("intruder.tip_half_angle_deg", tip_deg, 1, 89) &&
            r.number("intruder.base_half_width", s.penetration.intruder.base_half_width, 1e-4, 10) &&
            r.number("intruder.prism_length", s.penetration.intruder.prism_length, 1e-4, 10) &&
            r.number("intruder.body_length", s.penetration.intruder.body_length, 0, 100) &&
            r.number("intruder.interface_friction", w.grains.intruder_friction, 0, 10) &&
            r.number("penetration.velocity", s.penetration.velocity, 1e-6, 100) &&
            r.number("penetration.start_gap", s.penetration.start_gap, 0, 10) &&
            r.number("penetration.target_depth", s.penetration.target_depth, 1e-5, 100) &&
            r.number("penetration.sample_dz", s.penetration.sample_dz, 1e-7, 10) &&
            r.text("output.directory", s.output.directory) && r.text("output.lcm_url", s.output.lcm_url) &&
            r.number("output.vtk_every_depth", s.output.vtk_every_depth, 0, 100) &&
            r.number("output.checkpoint_every_s", s.output.checkpoint_every_s, 0.1, 1e6);
  if (ok) {
    if (shape == "cone") {
      s.penetration.intruder.shape = IntruderShape::cone;
    } else if (shape == "square_pyramid") {
      s.penetration.intruder.shape = IntruderShape::square_pyramid;
    } else if (shape == "triangular_prism") {
      s.penetration.intruder.shape = IntruderShape::triangular_prism;
    } else {
      ok = r.fail(r.at("intruder.shape"), "intruder.shape",
                  "must be one of cone, square_pyramid, triangular_prism (got \"" + shape + "\")");
    }
  }
  if (ok && s.bed.diameters.size() != s.bed.number_ratio.size())
    ok = r.fail(r.at("bed.number_ratio"), "bed.number_ratio", "must have one entry per bed.diameters entry");
  if (ok && cohesion && !(w.grains.friction > 0))
    ok = r.fail(r.at("grains.friction"), "grains.friction", "must be > 0 with cohesion (Eq. 3 divides C by it)");
  if (!ok) {
    error = r.error;
    return false;
  }
  s.penetration.intruder.tip_half_angle = tip_deg * M_PI / 180.0;
  w.domain = Domain{s.bed.size_x, s.bed.size_y};
  w.effects = (damping ? kDamping : 0U) | (tangential ? kTangential : 0U) | (rolling ? kRolling : 0U) |
              (twisting ? kTwisting : 0U) | (cohesion ? kCohesion : 0U);
  double r_min = 1e300;
  for (double d : s.bed.diameters) r_min = std::fmin(r_min, 0.5 * d * s.bed.diameter_scale);
  const std::string why = World::check(w, r_min);
  if (!why.empty()) {
    const toml::node* n = r.at("engine.timestep");
    error = r.where(n) + why;
    return false;
  }
  out = s;
  return true;
}

bool read_scene_text(const std::string& path, std::string& text, std::string& error) {
  std::ifstream in(path);
  if (!in) {
    error = path + ": cannot open the scene file";
    return false;
  }
  std::ostringstream s;
  s << in.rdbuf();
  text = s.str();
  return true;
}

bool load_scene(const std::string& path, Scene& out, std::string& error) {
  std::string text;
  return read_scene_text(path, text, error) && parse_scene(text, path, out, error);
}

std::vector<double> grain_radii(const Scene& s) {
  std::mt19937_64 rng(s.seed);
  std::discrete_distribution<int> pick(s.bed.number_ratio.begin(), s.bed.number_ratio.end());
  std::vector<double> r(static_cast<std::size_t>(s.bed.particles));
  for (double& x : r) x = 0.5 * s.bed.diameters[static_cast<std::size_t>(pick(rng))] * s.bed.diameter_scale;
  return r;
}

}  // namespace malt::sim
