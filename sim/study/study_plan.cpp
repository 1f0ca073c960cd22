#include "study/study_plan.hpp"

#include <cmath>
#include <map>
#include <sstream>

#include "paper/conditions.hpp"
#include "toml_reader.hpp"

namespace malt::sim {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

/// Table 2's intruder of a condition, every length times intruder_scale.
IntruderGeometry intruder_of(const StudyCondition& c, double scale) {
  const Intruder paper = paper::intruder_for(c.shape, c.theta_deg, c.mu_og);
  IntruderGeometry g;
  g.shape = c.shape;
  g.tip_half_angle = c.theta_deg * kDeg;
  g.base_half_width = paper.base_half_width * scale;
  g.prism_length = paper.prism_length * scale;
  return g;
}

/// Width of the intruder across the box: its larger extent along x or y [m].
double width_of(const IntruderGeometry& g) {
  const Vec3 half = IntruderSurface(g).half_extent();
  return 2.0 * std::fmax(half.x(), half.y());
}

toml::table& section(toml::table& root, const char* name) {
  if (!root[name].is_table()) root.insert_or_assign(name, toml::table{});
  return *root[name].as_table();
}

/// Rough steps of a bed's preparation: the rain column (the lattice is
/// looser than the bed, about 1.5 times as tall) falls in 1.5 free-fall
/// times, then relaxes. Only for the cost printed up front and the ETA's
/// first guess; the ETA then uses the measured rate.
double preparation_steps(const Scene& s, double height) {
  const double g = std::fmax(s.world.gravity, 1e-9);
  const double settle = 1.5 * std::sqrt(2.0 * 1.5 * height / g);
  return (settle + s.preparation.relax_time) / s.world.timestep;
}

}  // namespace

bool plan_study(const StudySpec& spec, const std::vector<StudyCondition>& conditions, const std::string& base_text,
                const std::string& base_source, StudyPlan& out, std::string& error) {
  toml::table base;
  if (!config::TomlReader::parse(base_text, base_source, base, error)) return false;
  Scene base_scene;
  if (!parse_scene(base_text, base_source, base_scene, error)) {
    // The base scene's own intruder may not fit its own box: only the keys
    // the study keeps matter, so try again without [intruder] and [bed] sizes.
    toml::table t = base;
    t.erase("intruder");
    if (toml::table* bed = t["bed"].as_table()) {
      bed->erase("size_x");
      bed->erase("size_y");
    }
    section(t, "bed").insert_or_assign("size_x", 10.0);
    section(t, "bed").insert_or_assign("size_y", 10.0);
    std::ostringstream text;
    text << t;
    std::string again;
    if (!parse_scene(text.str(), base_source, base_scene, again)) return false;
    error.clear();
  }
  if (base_scene.repose.present) {
    error = base_source + ": has a [repose] section: a study's base scene is a penetration scene";
    return false;
  }
  BedSpec grains = base_scene.bed;
  grains.diameter_scale = spec.scale.diameter_scale;
  const double grain_volume = mean_grain_volume(grains);

  // Beds: one per (type, cohesion, seed), its box fitted to the widest
  // intruder that uses it and its height to the deepest burial.
  StudyPlan plan;
  std::map<std::string, std::size_t> bed_of;
  std::vector<double> widest, deepest;
  std::vector<std::size_t> widest_run;
  for (const StudyCondition& c : conditions) {
    PlannedRun run;
    run.condition = c;
    run.label = condition_label(c);
    const IntruderGeometry g = intruder_of(c, spec.scale.intruder_scale);
    run.tip_height = tip_height(g.base_half_width, g.tip_half_angle);
    run.target_depth = run.tip_height * (1.0 + spec.scale.burial_margin);
    const std::string key = bed_label(c);
    auto [it, fresh] = bed_of.try_emplace(key, plan.beds.size());
    if (fresh) {
      PlannedBed b;
      b.label = key;
      plan.beds.push_back(b);
      widest.push_back(0);
      deepest.push_back(0);
      widest_run.push_back(plan.runs.size());
    }
    run.bed = it->second;
    if (width_of(g) > widest[run.bed]) {
      widest[run.bed] = width_of(g);
      widest_run[run.bed] = plan.runs.size();
    }
    deepest[run.bed] = std::fmax(deepest[run.bed], run.target_depth);
    plan.runs.push_back(run);
  }
  for (std::size_t b = 0; b < plan.beds.size(); ++b) {
    PlannedBed& bed = plan.beds[b];
    bed.box = spec.scale.box_over_width * widest[b];
    bed.height = deepest[b] + spec.scale.floor_over_width * widest[b];
    // The packing set as the paper sets it (Sec. 2.1.3): N = psi Lx Ly H / v.
    bed.particles = std::lround(spec.scale.packing * bed.box * bed.box * bed.height / grain_volume);
  }

  for (PlannedRun& run : plan.runs) {
    const StudyCondition& c = run.condition;
    const PlannedBed& bed = plan.beds[run.bed];
    const paper::BedType& type = *paper::bed_type(c.type);
    const IntruderGeometry g = intruder_of(c, spec.scale.intruder_scale);
    toml::table t = base;
    toml::table& scene = section(t, "scene");
    scene.insert_or_assign("name", condition_name(c));
    scene.insert_or_assign("seed", static_cast<std::int64_t>(c.seed));
    scene.insert_or_assign("bed_type", std::string(1, c.type));
    scene.insert_or_assign("repose_angle_deg", repose_angle_deg(spec, c.type));
    const int table7 = paper::failure_mode_for(c.type) == FailureMode::punching ? 1 : 0;
    scene.insert_or_assign("failure_mode", spec.measured_failure_mode ? -1 : table7);
    toml::table& gr = section(t, "grains");
    gr.insert_or_assign("friction", type.grain_friction);
    gr.insert_or_assign("rolling_shape", type.rolling_shape);
    if (c.cohesive) {
      gr.insert_or_assign("cohesion", type.cohesion);
    } else {
      gr.erase("cohesion");
    }
    section(t, "effects").insert_or_assign("cohesion", c.cohesive);
    toml::table& b = section(t, "bed");
    b.insert_or_assign("size_x", bed.box);
    b.insert_or_assign("size_y", bed.box);
    b.insert_or_assign("particles", static_cast<std::int64_t>(bed.particles));
    b.insert_or_assign("diameter_scale", spec.scale.diameter_scale);
    toml::table& in = section(t, "intruder");
    in.insert_or_assign("shape", std::string(describe(c.shape).name));
    in.insert_or_assign("tip_half_angle_deg", c.theta_deg);
    in.insert_or_assign("base_half_width", g.base_half_width);
    in.insert_or_assign("prism_length", g.prism_length);
    // A body above the tip one base width tall beyond the target: grains
    // never flow over the top once the tip is buried.
    in.insert_or_assign("body_length", run.target_depth - run.tip_height + 2.0 * g.base_half_width);
    in.insert_or_assign("interface_friction", c.mu_og);
    section(t, "penetration").insert_or_assign("target_depth", run.target_depth);
    if (spec.measured_failure_mode) section(t, "strain_rate").insert_or_assign("enabled", true);
    toml::table& o = section(t, "output");
    o.insert_or_assign("directory", "runs/" + run.label);  // the study gives --out
    std::ostringstream text;
    text << "# made by malt-sim study from " << spec.source << " and " << base_source << "\n" << t << "\n";
    run.scene_text = text.str();
    Scene parsed;
    if (!parse_scene(run.scene_text, run.label + " (generated from " + base_source + ")", parsed, error)) return false;
    run.cost = static_cast<double>(bed.particles) * (parsed.penetration.start_gap + run.target_depth) /
               (parsed.penetration.velocity * parsed.world.timestep);
  }
  for (std::size_t b = 0; b < plan.beds.size(); ++b) {
    PlannedBed& bed = plan.beds[b];
    bed.scene_text = plan.runs[widest_run[b]].scene_text;
    Scene parsed;
    if (!parse_scene(bed.scene_text, bed.label, parsed, error)) return false;
    bed.cost = static_cast<double>(bed.particles) * preparation_steps(parsed, bed.height);
  }
  out = std::move(plan);
  return true;
}

}  // namespace malt::sim
