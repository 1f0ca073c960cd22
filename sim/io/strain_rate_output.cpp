#include "io/strain_rate_output.hpp"

#include <cmath>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <ostream>

#include "atomic_file.hpp"
#include "io/run_messages.hpp"

namespace malt::sim {

malt_rt::strain_rate_field_t strain_rate_message(const PenetrationRun& run, const StrainRateWindow& w) {
  malt_rt::strain_rate_field_t m{};
  m.utime = static_cast<std::int64_t>(std::llround(w.time * 1e6));
  m.run_id = run_id_of(run.scene());
  m.window = w.index;
  m.num_windows = strain_rate_window_count(run.scene());
  m.depth_from = w.depth_from;
  m.depth_to = w.depth_to;
  m.snapshots = static_cast<std::int32_t>(w.snapshots);
  m.x_min = w.grid.x_min;
  m.z_min = w.grid.z_min;
  m.cell = w.grid.cell;
  m.y_plane = w.grid.y_plane;
  m.half_thickness = w.grid.half_thickness;
  m.nx = w.grid.nx;
  m.nz = w.grid.nz;
  m.num_cells = static_cast<std::int32_t>(w.gamma_dot.size());
  for (double g : w.gamma_dot) m.gamma_dot.push_back(static_cast<float>(g));
  for (std::uint32_t n : w.samples) m.samples.push_back(static_cast<std::int32_t>(n));
  m.threshold = w.rule.threshold;
  m.axis_x = w.rule.axis_x;
  m.half_width = w.rule.half_width;
  m.tip_z = w.rule.tip_z;
  m.reach = w.rule.reach;
  m.failure_mode = static_cast<std::int8_t>(!w.verdict.ok ? -1 : w.verdict.general ? 0 : 1);
  m.surface_reach = w.verdict.surface_reach;
  m.region_cells = static_cast<std::int32_t>(w.verdict.region_cells);
  return m;
}

bool write_strain_rate_vtk(const StrainRateField& f, const std::string& path, std::string& error) {
  return write_file_atomically(
      path,
      [&](std::ostream& out, std::string&) {
        const StrainRateGrid& g = f.grid;
        out.precision(9);
        // Points are the cells' corners, so the data sit on CELL_DATA and a
        // cell is drawn where its grains were.
        out << "# vtk DataFile Version 3.0\nMALT-RT shear strain rate (Eq. 12-13), one window\nASCII\n"
            << "DATASET STRUCTURED_POINTS\nDIMENSIONS " << g.nx + 1 << " 2 " << g.nz + 1 << "\n"
            << "ORIGIN " << g.x_min << ' ' << g.y_plane - 0.5 * g.cell << ' ' << g.z_min << "\n"
            << "SPACING " << g.cell << ' ' << g.cell << ' ' << g.cell << "\n"
            << "CELL_DATA " << f.gamma_dot.size() << "\n";
        const std::pair<const char*, const std::vector<double>*> arrays[] = {
            {"gamma_dot", &f.gamma_dot}, {"e_xx", &f.e_xx}, {"e_zz", &f.e_zz}, {"e_xz", &f.e_xz}};
        for (const auto& [name, values] : arrays) {
          out << "SCALARS " << name << " double 1\nLOOKUP_TABLE default\n";
          for (double v : *values) out << (std::isnan(v) ? 0.0 : v) << '\n';
        }
        out << "SCALARS samples int 1\nLOOKUP_TABLE default\n";
        for (std::uint32_t n : f.samples) out << n << '\n';
        out << "SCALARS fitted int 1\nLOOKUP_TABLE default\n";
        for (double v : f.gamma_dot) out << (std::isnan(v) ? 0 : 1) << '\n';
        return static_cast<bool>(out);
      },
      error);
}

namespace {

nlohmann::json number_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

}  // namespace

bool write_strain_rate_json(const PenetrationRun& run, const std::string& dir, std::string& error) {
  const StrainRateProgress& p = run.state().strain;
  if (p.done.empty()) return true;
  const Scene& s = run.scene();
  nlohmann::json j;
  j["run_id"] = run_id_of(s);
  j["measured_failure_mode"] = measured_failure_mode(p);
  j["scene_failure_mode"] = s.failure_mode;
  j["rule"] = {{"threshold_factor", s.strain_rate.threshold_factor},
               {"reach", s.strain_rate.reach},
               {"cell", s.strain_rate.cell},
               {"half_thickness", s.strain_rate.half_thickness},
               {"window_depth", s.strain_rate.window_depth},
               {"every_steps", s.strain_rate.every_steps}};
  nlohmann::json windows = nlohmann::json::array();
  for (const StrainRateWindow& w : p.done) {
    windows.push_back({{"window", w.index},
                       {"depth_from", w.depth_from},
                       {"depth_to", w.depth_to},
                       {"snapshots", w.snapshots},
                       {"threshold", w.rule.threshold},
                       {"half_width", w.rule.half_width},
                       {"failure_mode", !w.verdict.ok ? -1 : w.verdict.general ? 0 : 1},
                       {"surface_reach", w.verdict.surface_reach},
                       {"surface_reach_half_threshold", w.reach_half_threshold},
                       {"surface_reach_double_threshold", w.reach_double_threshold},
                       {"region_cells", w.verdict.region_cells}});
  }
  j["windows"] = windows;
  // The last window's field, for the plot.
  const StrainRateWindow& last = p.done.back();
  const IntruderGeometry& tool = s.penetration.intruder;
  nlohmann::json gamma = nlohmann::json::array();
  for (double g : last.gamma_dot) gamma.push_back(number_or_null(g));
  j["field"] = {{"x_min", last.grid.x_min},   {"z_min", last.grid.z_min}, {"cell", last.grid.cell},
                {"nx", last.grid.nx},         {"nz", last.grid.nz},       {"gamma_dot", gamma},
                {"samples", last.samples},    {"threshold", last.rule.threshold}};
  j["intruder"] = {{"shape", static_cast<int>(tool.shape)},
                   {"tip_x", last.rule.axis_x},
                   {"tip_z", last.rule.tip_z},
                   {"tip_half_angle", tool.tip_half_angle},
                   {"base_half_width", tool.base_half_width},
                   {"height", tool.height()}};
  j["surface_height"] = run.state().bed.surface_height;
  const std::string text = j.dump(1);
  return write_file_atomically(dir + "/strain_rate.json", text, error);
}

}  // namespace malt::sim
