#include "io/repose_result.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <vector>

#include "atomic_file.hpp"
#include "channels.hpp"
#include "io/run_messages.hpp"
#include "lcmlog/event_log.hpp"

namespace malt::sim {
namespace {

std::string json_number(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

std::string json_text(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

bool write_text(const std::string& path, const std::string& text, std::string& error) {
  return write_file_atomically(
      path, [&](std::ostream& out, std::string&) { return static_cast<bool>(out << text); }, error);
}

}  // namespace

int repose_status_of(const ReposeRun& run, const PileSlope& fit) {
  if (!fit.ok) return repose_status::no_fit;
  return run.state().stopped ? repose_status::stopped : repose_status::not_stopped;
}

double mean_diameter(const Scene& s) {
  double sum = 0, weight = 0;
  for (std::size_t k = 0; k < s.bed.diameters.size() && k < s.bed.number_ratio.size(); ++k) {
    sum += s.bed.number_ratio[k] * s.bed.diameters[k] * s.bed.diameter_scale;
    weight += s.bed.number_ratio[k];
  }
  return weight > 0 ? sum / weight : 0.0;
}

malt_rt::repose_result_t repose_message(const ReposeRun& run, const PileSlope& fit, double wall) {
  const Scene& s = run.scene();
  malt_rt::repose_result_t m{};
  m.utime = static_cast<std::int64_t>(std::llround(run.world().time() * 1e6));
  m.run_id = run_id_of(s);
  m.bed_type = s.bed_type;
  m.status = static_cast<std::int8_t>(repose_status_of(run, fit));
  m.phi_deg = fit.phi_deg;
  m.rms_residual = fit.rms_residual;
  m.points = static_cast<std::int32_t>(fit.points);
  m.sectors = static_cast<std::int32_t>(fit.sector_phi_deg.size());
  m.sector_phi_deg = fit.sector_phi_deg;
  m.friction = s.world.grains.friction;
  m.rolling_shape = s.world.grains.rolling_shape;
  m.youngs_modulus = s.world.material.youngs_modulus;
  m.cylinder_radius = s.repose.cylinder_radius;
  m.mean_diameter = mean_diameter(s);
  m.grains = static_cast<std::int32_t>(run.world().particles().size());
  m.grains_on_saucer = static_cast<std::int32_t>(run.grains_on_saucer());
  m.seed = s.seed;
  m.steps = run.world().steps();
  m.wall_time = wall;
  return m;
}

std::string repose_json(const ReposeRun& run, const PileSlope& fit, double wall) {
  const Scene& s = run.scene();
  const ReposeSpec& r = s.repose;
  const PileSurfaceSettings set = run.surface_settings();
  std::ostringstream j;
  j << "{\n  \"run_id\": " << json_text(run_id_of(s)) << ",\n  \"scene\": " << json_text(s.source)
    << ",\n  \"bed_type\": " << json_text(s.bed_type) << ",\n  \"status\": "
    << json_text(fit.ok ? (run.state().stopped ? "stopped" : "not_stopped") : "no_fit")
    << ",\n  \"phi_deg\": " << json_number(fit.ok ? fit.phi_deg : NAN)
    << ",\n  \"intercept_m\": " << json_number(fit.intercept) << ",\n  \"rms_residual_m\": "
    << json_number(fit.rms_residual) << ",\n  \"points\": " << fit.points << ",\n  \"sector_phi_deg\": [";
  for (std::size_t k = 0; k < fit.sector_phi_deg.size(); ++k) j << (k ? ", " : "") << json_number(fit.sector_phi_deg[k]);
  j << "],\n  \"surface\": {\"rho_m\": [";
  for (std::size_t k = 0; k < fit.surface_rho.size(); ++k) j << (k ? ", " : "") << json_number(fit.surface_rho[k]);
  j << "], \"z_top_m\": [";
  for (std::size_t k = 0; k < fit.surface_z.size(); ++k) j << (k ? ", " : "") << json_number(fit.surface_z[k]);
  j << "]},\n  \"fit\": {\"bin_width_m\": " << json_number(set.bin_width) << ", \"sectors\": " << set.sectors
    << ", \"fit_from_m\": " << json_number(set.fit_from) << ", \"fit_to_m\": " << json_number(set.fit_to)
    << ", \"z_floor_m\": " << json_number(set.z_floor) << "},\n  \"scale\": {\"mean_diameter_m\": "
    << json_number(mean_diameter(s)) << ", \"cylinder_radius_m\": " << json_number(r.cylinder_radius)
    << ", \"cylinder_height_m\": " << json_number(r.cylinder_height)
    << ", \"cylinder_diameter_grains\": " << json_number(2.0 * r.cylinder_radius / mean_diameter(s))
    << ", \"saucer_radius_m\": " << json_number(r.saucer_radius) << ", \"saucer_height_m\": "
    << json_number(r.saucer_height) << ", \"lift_speed_m_s\": " << json_number(r.lift_speed)
    << ", \"youngs_modulus_Pa\": " << json_number(s.world.material.youngs_modulus)
    << ", \"timestep_s\": " << json_number(s.world.timestep) << "},\n  \"grains\": {\"friction\": "
    << json_number(s.world.grains.friction) << ", \"rolling_shape\": " << json_number(s.world.grains.rolling_shape)
    << ", \"wall_friction\": " << json_number(r.wall_friction)
    << ", \"saucer_friction\": " << json_number(r.saucer_friction) << "},\n  \"seed\": " << s.seed
    << ",\n  \"grain_count\": " << run.world().particles().size()
    << ",\n  \"grains_on_saucer\": " << run.grains_on_saucer() << ",\n  \"saucer_surface\": "
    << json_text(saucer_surface_name(r.saucer_surface)) << ",\n  \"pinned\": " << run.pinned()
    << ",\n  \"simulated_time_s\": "
    << json_number(run.world().time()) << ",\n  \"steps\": " << run.world().steps()
    << ",\n  \"wall_time_s\": " << json_number(wall) << "\n}\n";
  return j.str();
}

bool write_repose_results(const ReposeRun& run, const PileSlope& fit, const std::string& dir, double wall,
                          std::string& error) {
  if (!write_text(dir + "/result.json", repose_json(run, fit, wall), error)) return false;
  std::ostringstream surface;
  surface.precision(10);
  surface << "rho_m,z_top_m\n";
  for (std::size_t k = 0; k < fit.surface_rho.size(); ++k) surface << fit.surface_rho[k] << ',' << fit.surface_z[k] << '\n';
  if (!write_text(dir + "/surface.csv", surface.str(), error)) return false;
  // Every grain above the saucer's plane, as the side view draws it.
  const PileSurfaceSettings set = run.surface_settings();
  const Particles& p = run.world().particles();
  const Domain& d = run.scene().world.domain;
  std::ostringstream pile;
  pile.precision(8);
  pile << "x_m,rho_m,z_m,radius_m\n";
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3 rel = d.image(p.x[i] - Vec3(set.axis_x, set.axis_y, 0.0));
    if (p.x[i].z() + p.r[i] < set.z_floor) continue;
    pile << rel.x() << ',' << std::hypot(rel.x(), rel.y()) << ',' << p.x[i].z() << ',' << p.r[i] << '\n';
  }
  if (!write_text(dir + "/pile.csv", pile.str(), error)) return false;
  const auto m = repose_message(run, fit, wall);
  std::vector<std::uint8_t> buf(static_cast<std::size_t>(m.getEncodedSize()));
  lcmlog::EventLogWriter log;
  if (!log.open(dir + "/repose.lcm")) {
    error = log.error();
    return false;
  }
  const bool ok = m.encode(buf.data(), 0, static_cast<int>(buf.size())) >= 0 &&
                  log.write(m.utime, channels::repose_result, buf.data(), buf.size());
  if (!ok || !log.commit()) {
    error = log.error().empty() ? dir + "/repose.lcm: encode failed" : log.error();
    return false;
  }
  return true;
}

}  // namespace malt::sim
