#include "scene/scene.hpp"

#include <cmath>
#include <cstdio>
#include <functional>
#include <random>
#include <sstream>

#include "input_file.hpp"
#include "number_text.hpp"
#include "toml_reader.hpp"

namespace malt::sim {
namespace {

using config::TomlReader;

std::string num(double v) { return number_text(v); }

// One key of a scene file: its name, and how to read it (kind, bounds) into
// its field. The reading and the unknown-key check both come from one table
// of these, in parse_scene.
struct Key {
  const char* name;
  std::function<bool(TomlReader&)> read;
};

Key number(const char* name, double& field, double lo, double hi) {
  return {name, [name, &field, lo, hi](TomlReader& r) { return r.number(name, field, lo, hi); }};
}
template <typename Int>
Key integer(const char* name, Int& field, long long lo, long long hi) {
  return {name, [name, &field, lo, hi](TomlReader& r) { return r.integer(name, field, lo, hi); }};
}
Key degrees(const char* name, double& radians, double lo, double hi) {
  return {name, [name, &radians, lo, hi](TomlReader& r) { return r.degrees(name, radians, lo, hi); }};
}
Key boolean(const char* name, bool& field) {
  return {name, [name, &field](TomlReader& r) { return r.boolean(name, field); }};
}
Key text(const char* name, std::string& field) {
  return {name, [name, &field](TomlReader& r) { return r.text(name, field); }};
}
/// An array of at least one number, each in [lo, hi].
Key numbers(const char* name, std::vector<double>& field, double lo, double hi) {
  return {name, [name, &field, lo, hi](TomlReader& r) { return r.numbers(name, field, lo, hi, 1); }};
}
/// One of the names of malt::kShapes.
Key shape(const char* name, Shape& field) {
  return {name, [name, &field](TomlReader& r) {
            return r.choice(name, field, kShapes, &ShapeInfo::name, &ShapeInfo::shape);
          }};
}

/// r* of Eq. 2 between grains, by name (engine/contact_law.hpp: kRollingRadii).
Key rolling_radius(const char* name, RollingRadius& field) {
  return {name, [name, &field](TomlReader& r) {
            return r.choice(name, field, kRollingRadii, &RollingRadiusName::name, &RollingRadiusName::value);
          }};
}

/// The sand pile's saucer surface by name (scene.hpp: kSaucerSurfaces).
Key saucer_surface(const char* name, SaucerSurface& field) {
  return {name, [name, &field](TomlReader& r) {
            return r.choice(name, field, kSaucerSurfaces, &SaucerSurfaceName::name, &SaucerSurfaceName::value);
          }};
}

/// What no single key's range can say: the keys that must agree with each
/// other. Each error names the line of a key that takes part (the first of
/// them the file sets), or only the file when every one is a default.
bool combinations_hold(TomlReader& r, const Scene& s, bool cohesion_on) {
  const BedSpec& bed = s.bed;
  const GrainInteraction& g = s.world.grains;
  if (bed.diameters.size() != bed.number_ratio.size())
    return r.fail(r.first_of({"bed.number_ratio", "bed.diameters"}), "bed.number_ratio",
                  "must have one entry per bed.diameters entry (" + std::to_string(bed.number_ratio.size()) +
                      " against " + std::to_string(bed.diameters.size()) + ")");
  // std::discrete_distribution has no distribution to draw from when every
  // weight is zero (undefined behaviour), so the bed would have no sizes.
  double ratio_sum = 0;
  for (double x : bed.number_ratio) ratio_sum += x;
  if (!(ratio_sum > 0))
    return r.fail(r.first_of({"bed.number_ratio"}), "bed.number_ratio", "needs at least one entry > 0");
  if (cohesion_on && !(g.friction > 0))
    return r.fail(r.at("grains.friction"), "grains.friction", "must be > 0 with cohesion (Eq. 3 divides C by it)");
  if (!cohesion_on && g.cohesion > 0)
    return r.fail(r.at("grains.cohesion"), "grains.cohesion",
                  "is " + num(g.cohesion) + " Pa but effects.cohesion is off, so it would have no effect "
                  "(set effects.cohesion = true, or leave grains.cohesion out)");
  return true;
}

/// The [output] keys together: a directory to write into, a checkpoint
/// period, and where vtk_every_depth was set (the runner bounds the files
/// it makes, and names the key).
bool output_is_usable(TomlReader& r, Scene& s) {
  // "" would put run.lcm, samples.csv and checkpoint.bin into the file
  // system's root (the runner joins it with "/run.lcm"). A relative
  // directory is taken against the working directory (docs/files.md).
  if (s.output.directory.empty())
    return r.fail(r.at("output.directory"), "output.directory",
                  "must not be empty (\".\" is the working directory; a relative path is taken against it)");
  if (s.output.checkpoint_every_s > 0 && s.output.checkpoint_every_s < 0.1)
    return r.fail(r.at("output.checkpoint_every_s"), "output.checkpoint_every_s",
                  "must be 0 (at every progress call, ~1000 steps) or in [0.1, 1e6]");
  if (const toml::node* n = r.at("output.vtk_every_depth")) s.output.vtk_every_depth_where = r.where(n);
  return true;
}

/// The bed's and the intruder's sizes against the periodic box.
bool sizes_fit_the_box(TomlReader& r, const Scene& s) {
  const BedSpec& bed = s.bed;
  // Each box side must hold kMinGrainsAcross of the largest grains side by
  // side. Narrower, the grains at one height cannot all keep clear of each
  // other's periodic images: a 3 mm box of the default 1.7-2.3 mm grains
  // ended in an overlap blow-up ("time step too large") after 1 s of
  // simulated time, seconds into the run; below one grain, each grain
  // overlaps its own image, which the engine does not see at all.
  double d_max = 0;
  for (double d : bed.diameters) d_max = std::fmax(d_max, d);
  d_max *= bed.diameter_scale;
  const double least = kMinGrainsAcross * d_max;
  const std::pair<const char*, double> sides[] = {{"bed.size_x", bed.size_x}, {"bed.size_y", bed.size_y}};
  for (const auto& [key, side] : sides)
    if (side < least)
      return r.fail(r.first_of({key, "bed.diameters", "bed.diameter_scale"}), key,
                    "= " + num(side * 1e3) + " mm cannot hold the grains: " + num(kMinGrainsAcross) +
                        " of the largest (" + num(d_max * 1e3) + " mm) side by side need " + num(least * 1e3) + " mm");
  // The box is periodic in x and y: an intruder as wide as it or wider
  // would meet its own periodic image (the LIGGGHTS deck writer refuses the
  // same, liggghts/deck_writer.cpp).
  // A sand pile has no intruder (repose_geometry_holds checks its walls).
  if (s.repose.present) return true;
  const Vec3 half = IntruderSurface(s.penetration.intruder).half_extent();
  const std::pair<const char*, double> widths[] = {{"bed.size_x", 2.0 * half.x()}, {"bed.size_y", 2.0 * half.y()}};
  // Named at the key that sets the width: l_c along y for a prism, else R or l.
  const bool prism_along_y = s.penetration.intruder.shape == Shape::triangular_prism;
  for (std::size_t axis = 0; axis < 2; ++axis) {
    const double side = axis == 0 ? bed.size_x : bed.size_y;
    const char* width_key = axis == 1 && prism_along_y ? "intruder.prism_length" : "intruder.base_half_width";
    if (widths[axis].second >= side)
      return r.fail(r.first_of({width_key, "intruder.base_half_width", "intruder.shape", widths[axis].first}),
                    "intruder", std::string("is ") + num(widths[axis].second * 1e3) + " mm wide along " +
                                    (axis == 0 ? "x" : "y") + ", not narrower than the periodic box (" +
                                    widths[axis].first + " = " + num(side * 1e3) +
                                    " mm): it would meet its own periodic image");
  }
  return true;
}

/// [strain_rate]: the defaults follow the paper's grid (2 mm for its 2 mm
/// grains) scaled with the grains, and the windows must fit the run.
bool strain_rate_is_usable(TomlReader& r, Scene& s) {
  StrainRateSpec& sr = s.strain_rate;
  if (sr.cell == 0) sr.cell = 2e-3 * s.bed.diameter_scale;
  if (sr.half_thickness == 0) sr.half_thickness = sr.cell;
  if (sr.window_depth == 0) sr.window_depth = 2 * sr.cell;
  if (!sr.enabled) return true;
  if (!(sr.cell > 0))
    return r.fail(r.at("strain_rate.cell"), "strain_rate.cell", "must be > 0 (0 takes the default)");
  const double lx = s.bed.size_x;
  if (lx < 3 * sr.cell)
    return r.fail(r.first_of({"strain_rate.cell", "bed.size_x"}), "strain_rate.cell",
                  "= " + num(sr.cell * 1e3) + " mm leaves fewer than 3 cells across bed.size_x = " + num(lx * 1e3) +
                      " mm: Eq. 13's gradients need a 3 x 3 block");
  const double windows = std::ceil(s.penetration.target_depth / sr.window_depth - 1e-9);
  if (windows > kMaxStrainWindows)
    return r.fail(r.first_of({"strain_rate.window_depth", "penetration.target_depth", "strain_rate.cell"}),
                  "strain_rate.window_depth",
                  "= " + num(sr.window_depth * 1e3) + " mm makes " + num(windows) + " windows over penetration.target_depth = " +
                      num(s.penetration.target_depth * 1e3) + " mm, more than " + std::to_string(kMaxStrainWindows));
  return true;
}

/// penetration.freeze_beyond: outside the intruder's own width, or off.
bool freezing_is_usable(TomlReader& r, const Scene& s) {
  const double f = s.penetration.freeze_beyond;
  if (f == 0 || f > 0.5) return true;
  return r.fail(r.at("penetration.freeze_beyond"), "penetration.freeze_beyond",
                "= " + num(f) + " would freeze grains the intruder meets: 0 (off) or more than 0.5 widths");
}

/// Number-weighted mean and largest grain diameter, and the mean grain volume [m, m, m³].
struct GrainSizes {
  double d_mean{0}, d_max{0}, volume_mean{0};
};
GrainSizes grain_sizes(const BedSpec& bed) {
  GrainSizes g;
  double weight = 0;
  for (std::size_t k = 0; k < bed.diameters.size() && k < bed.number_ratio.size(); ++k) {
    const double d = bed.diameters[k] * bed.diameter_scale;
    g.d_mean += bed.number_ratio[k] * d;
    g.volume_mean += bed.number_ratio[k] * M_PI / 6.0 * d * d * d;
    weight += bed.number_ratio[k];
    g.d_max = std::fmax(g.d_max, d);
  }
  if (weight > 0) {
    g.d_mean /= weight;
    g.volume_mean /= weight;
  }
  return g;
}

/// The bulk height the grains would make spread over the whole box at
/// packing 0.55: what lies on the floor if every grain fell off the saucer [m].
double spread_height(const Scene& s, long grains) {
  return static_cast<double>(grains) * grain_sizes(s.bed).volume_mean / (0.55 * s.bed.size_x * s.bed.size_y);
}

/// [repose]: the defaults that scale with the grain size, then the
/// geometry that no single key's range can check. Each error names the
/// line of a key that takes part.
bool repose_geometry_holds(TomlReader& r, Scene& s) {
  ReposeSpec& p = s.repose;
  p.present = r.at("repose") != nullptr;
  if (!p.present) return true;
  const GrainSizes g = grain_sizes(s.bed);
  const double d = g.d_mean, d_max = g.d_max;
  const double sqrt_gd = std::sqrt(std::fmax(s.world.gravity, 1e-9) * d);
  auto given = [&](const char* key) { return r.at(std::string("repose.") + key) != nullptr; };
  if (!given("cylinder_radius")) p.cylinder_radius = 10.0 * d;
  if (!given("cylinder_height")) p.cylinder_height = 2.0 * p.cylinder_radius;
  if (!given("lift_speed")) p.lift_speed = 0.5 * sqrt_gd;
  if (!given("saucer_radius")) p.saucer_radius = p.cylinder_radius;
  if (!given("saucer_friction")) p.saucer_friction = p.wall_friction;
  if (!given("fill_height")) p.fill_height = 0.9 * p.cylinder_height;
  if (!given("stop_speed")) p.stop_speed = 0.035 * sqrt_gd;
  if (!given("bin_width")) p.bin_width = d;
  if (!given("fit_from")) p.fit_from = 0.2 * p.saucer_radius;
  if (!given("fit_to")) p.fit_to = 0.85 * p.saucer_radius;
  if (r.at("bed.particles") == nullptr) s.bed.particles = repose_grain_count(s);
  const double need_below = spread_height(s, s.bed.particles) + 2.0 * d_max;
  if (!given("saucer_height")) p.saucer_height = 2.0 * need_below;
  const auto mm = [](double x) { return num(x * 1e3) + " mm"; };
  if (p.cylinder_radius < 3.0 * d_max)
    return r.fail(r.first_of({"repose.cylinder_radius", "bed.diameters", "bed.diameter_scale"}),
                  "repose.cylinder_radius",
                  "= " + mm(p.cylinder_radius) + " is too narrow for the grains: it must be at least 3 of the "
                  "largest grains (" + mm(3.0 * d_max) + ")");
  // A saucer narrower than the cylinder leaves a gap at its edge through
  // which the rain would leak before the lift; a wider one is allowed (the
  // pile then spreads over it before grains fall off).
  if (p.saucer_radius < p.cylinder_radius)
    return r.fail(r.first_of({"repose.saucer_radius", "repose.cylinder_radius"}), "repose.saucer_radius",
                  "= " + mm(p.saucer_radius) + " is smaller than repose.cylinder_radius (" + mm(p.cylinder_radius) +
                      "): the grains would leak past the saucer's edge while they are rained in");
  if (p.fill_height > p.cylinder_height)
    return r.fail(r.first_of({"repose.fill_height", "repose.cylinder_height"}), "repose.fill_height",
                  "= " + mm(p.fill_height) + " is above the cylinder's top (repose.cylinder_height = " +
                      mm(p.cylinder_height) + ")");
  // The periodic images of the saucer's pile (and of the walls) must never
  // touch it: two grain diameters of clearance on each side.
  const double widest = 2.0 * std::fmax(p.saucer_radius, p.cylinder_radius) + 4.0 * d_max;
  const std::pair<const char*, double> sides[] = {{"bed.size_x", s.bed.size_x}, {"bed.size_y", s.bed.size_y}};
  for (const auto& [key, side] : sides)
    if (side < widest)
      return r.fail(r.first_of({key, "repose.saucer_radius", "repose.cylinder_radius"}), key,
                    "= " + mm(side) + " is too small for the sand pile: its periodic images would touch it (the " +
                        "saucer or cylinder, " + mm(2.0 * std::fmax(p.saucer_radius, p.cylinder_radius)) +
                        " across, needs a box of at least " + mm(widest) + ")");
  // Grains that roll off the saucer fall to the floor and stay there: the
  // saucer must be high enough that their heap never reaches it.
  if (p.saucer_height < need_below)
    return r.fail(r.first_of({"repose.saucer_height", "bed.particles", "bed.size_x"}), "repose.saucer_height",
                  "= " + mm(p.saucer_height) + " leaves too little room below the saucer for the grains that fall " +
                      "off it: at least " + mm(need_below) + " (all grains spread over the box, plus two grains)");
  if (!(p.fit_to > p.fit_from))
    return r.fail(r.first_of({"repose.fit_to", "repose.fit_from"}), "repose.fit_to",
                  "= " + mm(p.fit_to) + " must be beyond repose.fit_from (" + mm(p.fit_from) + ")");
  if (p.fit_to > p.saucer_radius)
    return r.fail(r.first_of({"repose.fit_to", "repose.saucer_radius"}), "repose.fit_to",
                  "= " + mm(p.fit_to) + " is beyond the saucer's edge (" + mm(p.saucer_radius) + ")");
  if (s.bed.particles < 1)
    return r.fail(r.first_of({"repose.fill_height", "repose.cylinder_radius"}), "repose.fill_height",
                  "holds no grain");
  return true;
}
}  // namespace

long repose_grain_count(const Scene& s) {
  const ReposeSpec& p = s.repose;
  const double v = grain_sizes(s.bed).volume_mean;
  if (!(v > 0)) return 0;
  return std::lround(0.6 * M_PI * p.cylinder_radius * p.cylinder_radius * p.fill_height / v);
}

bool parse_scene(const std::string& toml_text, const std::string& source, Scene& out, std::string& error) {
  toml::table root;
  if (!TomlReader::parse(toml_text, source, root, error)) return false;
  TomlReader r{root, source, {}};
  Scene s;
  s.source = source;
  WorldSettings& w = s.world;
  GrainInteraction& g = w.grains;
  IntruderGeometry& tool = s.penetration.intruder;
  // Effects: each one on or off; Hertz and gravity are always on.
  bool damping = true, tangential = true, rolling = true, twisting = true, cohesion = false;
  double tip_deg = 30;
  const Key keys[] = {
      text("scene.name", s.name),
      integer("scene.seed", s.seed, 0, 4294967295LL),
      text("scene.bed_type", s.bed_type),
      degrees("scene.repose_angle_deg", s.repose_angle, 0, 60),
      integer("scene.failure_mode", s.failure_mode, -1, 1),
      integer("scene.threads", s.threads, 0, 1024),
      number("material.youngs_modulus", w.material.youngs_modulus, 1e3, 1e13),
      number("material.poisson_ratio", w.material.poisson_ratio, 0, 0.49),
      number("material.restitution", w.material.restitution, 0.01, 1),
      number("material.density", w.material.density, 1, 1e5),
      boolean("effects.damping", damping),
      boolean("effects.tangential", tangential),
      boolean("effects.rolling", rolling),
      boolean("effects.twisting", twisting),
      boolean("effects.cohesion", cohesion),
      number("grains.friction", g.friction, 0, 10),
      number("grains.rolling_shape", g.rolling_shape, 0, 10),
      rolling_radius("grains.rolling_radius", g.rolling_radius),
      number("grains.cohesion", g.cohesion, 0, 1e7),
      number("grains.cohesion_range", g.cohesion_range, 1e-6, 1),
      number("bed.size_x", s.bed.size_x, 1e-3, 10),
      number("bed.size_y", s.bed.size_y, 1e-3, 10),
      integer("bed.particles", s.bed.particles, 1, 50000000),
      numbers("bed.diameters", s.bed.diameters, 1e-6, 1),
      numbers("bed.number_ratio", s.bed.number_ratio, 0, 1e6),
      number("bed.diameter_scale", s.bed.diameter_scale, 1e-3, 1e3),
      number("engine.timestep", w.timestep, 1e-10, 1e-2),
      number("engine.gravity", w.gravity, 0, 1000),
      number("engine.skin_fraction", w.skin_fraction, 0.01, 1),
      integer("engine.parallel_min_grains", w.parallel_min_grains, 0, 4294967295LL),
      number("preparation.rain_friction", s.preparation.rain_friction, 0, 10),
      number("preparation.rain_rolling_shape", s.preparation.rain_rolling_shape, 0, 10),
      number("preparation.settle_time_max", s.preparation.settle_time_max, 1e-4, 1e4),
      number("preparation.settle_speed", s.preparation.settle_speed, 1e-9, 10),
      number("preparation.relax_time", s.preparation.relax_time, 0, 1e4),
      shape("intruder.shape", tool.shape),
      number("intruder.tip_half_angle_deg", tip_deg, 1, 89),
      number("intruder.base_half_width", tool.base_half_width, 1e-4, 10),
      number("intruder.prism_length", tool.prism_length, 1e-4, 10),
      number("intruder.body_length", tool.body_length, 0, 100),
      number("intruder.interface_friction", g.intruder_friction, 0, 10),
      number("penetration.velocity", s.penetration.velocity, 1e-6, 100),
      number("penetration.start_gap", s.penetration.start_gap, 0, 10),
      number("penetration.target_depth", s.penetration.target_depth, 1e-5, 100),
      number("penetration.sample_dz", s.penetration.sample_dz, 1e-7, 10),
      number("penetration.freeze_beyond", s.penetration.freeze_beyond, 0, 100),
      boolean("strain_rate.enabled", s.strain_rate.enabled),
      number("strain_rate.cell", s.strain_rate.cell, 0, 10),
      number("strain_rate.half_thickness", s.strain_rate.half_thickness, 0, 10),
      number("strain_rate.window_depth", s.strain_rate.window_depth, 0, 100),
      integer("strain_rate.every_steps", s.strain_rate.every_steps, 1, 1000000),
      number("strain_rate.threshold_factor", s.strain_rate.threshold_factor, 1e-6, 1e6),
      number("strain_rate.reach", s.strain_rate.reach, 0, 100),
      text("output.directory", s.output.directory),
      text("output.lcm_url", s.output.lcm_url),
      number("output.vtk_every_depth", s.output.vtk_every_depth, 0, 100),
      number("output.checkpoint_every_s", s.output.checkpoint_every_s, 0, 1e6),
      number("repose.cylinder_radius", s.repose.cylinder_radius, 1e-5, 100),
      number("repose.cylinder_height", s.repose.cylinder_height, 1e-5, 100),
      number("repose.lift_speed", s.repose.lift_speed, 1e-6, 100),
      number("repose.saucer_radius", s.repose.saucer_radius, 1e-5, 100),
      number("repose.saucer_height", s.repose.saucer_height, 1e-5, 100),
      number("repose.fill_height", s.repose.fill_height, 1e-5, 100),
      number("repose.wall_friction", s.repose.wall_friction, 0, 10),
      number("repose.saucer_friction", s.repose.saucer_friction, 0, 10),
      saucer_surface("repose.saucer_surface", s.repose.saucer_surface),
      number("repose.relax_time", s.repose.relax_time, 0, 1e4),
      number("repose.stop_speed", s.repose.stop_speed, 1e-9, 10),
      number("repose.stop_hold", s.repose.stop_hold, 0, 1e4),
      number("repose.discharge_time_max", s.repose.discharge_time_max, 1e-3, 1e4),
      number("repose.bin_width", s.repose.bin_width, 1e-6, 10),
      integer("repose.sectors", s.repose.sectors, 1, 360),
      number("repose.fit_from", s.repose.fit_from, 0, 100),
      number("repose.fit_to", s.repose.fit_to, 1e-6, 100),
      number("repose.vtk_every_s", s.repose.vtk_every_s, 0, 1e4),
  };
  std::vector<const char*> names;
  for (const Key& k : keys) names.push_back(k.name);
  bool ok = r.known_keys(names);
  for (const Key& k : keys) ok = ok && k.read(r);
  tool.tip_half_angle = tip_deg * M_PI / 180.0;
  ok = ok && combinations_hold(r, s, cohesion) && output_is_usable(r, s) && strain_rate_is_usable(r, s) &&
       freezing_is_usable(r, s);
  if (!ok) {
    error = r.error;
    return false;
  }
  w.domain = Domain{s.bed.size_x, s.bed.size_y};
  s.effect_lines = {r.where(r.at("effects.rolling")), r.where(r.at("effects.twisting")),
                    r.where(r.at("effects.cohesion"))};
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
  s.repose.present = r.at("repose") != nullptr;
  if (!sizes_fit_the_box(r, s) || !repose_geometry_holds(r, s)) {
    error = r.error;
    return false;
  }
  out = s;
  return true;
}

bool read_scene_text(const std::string& path, std::string& text, std::string& error) {
  return read_input_file(path, "scene file", InputKind::file_or_fifo, text, error);  // read once: a FIFO will do
}

bool load_scene(const std::string& path, Scene& out, std::string& error) {
  std::string text;
  return read_scene_text(path, text, error) && parse_scene(text, path, out, error);
}

double planned_vtk_files(const Scene& s) {
  const double every = s.output.vtk_every_depth;
  if (!(every > 0)) return 0;
  const PenetrationSpec& p = s.penetration;
  const double by_depth = std::floor(p.target_depth / every) + 1.0;
  const double steps = std::ceil((p.target_depth + p.start_gap) / (p.velocity * s.world.timestep)) + 1.0;
  return 2.0 * std::fmin(by_depth, steps);
}

double mean_grain_volume(const BedSpec& bed) { return grain_sizes(bed).volume_mean; }

std::vector<double> grain_radii(const Scene& s) {
  std::mt19937_64 rng(s.seed);
  std::discrete_distribution<int> pick(s.bed.number_ratio.begin(), s.bed.number_ratio.end());
  std::vector<double> r(static_cast<std::size_t>(s.bed.particles));
  for (double& x : r) x = 0.5 * s.bed.diameters[static_cast<std::size_t>(pick(rng))] * s.bed.diameter_scale;
  return r;
}

}  // namespace malt::sim
