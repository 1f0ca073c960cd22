#include "validate/report.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>

#include "paper/conditions.hpp"
#include "run_header_model.hpp"

namespace malt::validate {
namespace {

std::string fmt(const char* f, double a, double b) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, a, b);
  return buf;
}

std::string row_key(const RunResult& r) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%s, Θ=%g°, μ_og=%g, %s", paper::shape_name(r.shape), r.tip_half_angle_deg,
                r.interface_friction, r.cohesive ? "cohesive" : "dry");
  return buf;
}

}  // namespace

std::string results_markdown(const std::vector<RunResult>& results, const Diagnostics& diagnostics) {
  std::ostringstream md;
  md << "# Validation: extended MALT against DEM (Eq. 10)\n\n";
  md << "k is the least-squares slope of F_model against F_DEM through the origin; cells are `k (R²)`.\n\n";
  for (Variant v : {Variant::unmodified, Variant::modified}) {
    md << "## " << (v == Variant::unmodified ? "Unmodified model (C' = C, general failure, no Eq. 15; paper Table 4)"
                                             : "Modified model (Table 7; paper Table 5)")
       << "\n\n";
    std::set<std::string> types;
    std::map<std::string, std::map<std::string, std::string>> cells;
    std::map<std::string, std::string> substituted;  // run id -> what its engine ran instead of Eq. 2/3
    for (const RunResult& r : results) {
      if (r.variant != v) continue;
      types.insert(r.bed_type);
      std::string cell = r.ok ? fmt("%.3f (%.2f)", r.fit.k, r.fit.r_squared) : "rejected";
      if (!r.substitutes.empty()) {
        cell += " †";
        substituted[r.run_id] = r.substitutes;
      }
      cells[row_key(r)][r.bed_type] = cell;
    }
    md << "| condition |";
    for (const auto& t : types) md << " type " << t << " |";
    md << "\n|---|";
    for (std::size_t i = 0; i < types.size(); ++i) md << "---|";
    md << "\n";
    for (const auto& row : cells) {
      md << "| " << row.first << " |";
      for (const auto& t : types) {
        const auto it = row.second.find(t);
        md << " " << (it == row.second.end() ? "" : it->second) << " |";
      }
      md << "\n";
    }
    if (!substituted.empty()) {
      md << "\n† from an engine that ran substitutes, not the paper's Eq. 2/3 (docs/simulator.md, \"What LIGGGHTS "
            "does instead of Eq. 2 and Eq. 3\"):";
      for (const auto& [run, subs] : substituted) md << " " << run << ": " << subs << ";";
      md << "\n";
    }
    const Summary s = summarize(results, v);
    if (s.runs == 0)
      md << "\n|k − 1|: no runs (no usable run for this model).\n\n";
    else
      md << "\n|k − 1| = " << summary_text(s, "±") << " (mean ± sample standard deviation).\n\n";
  }
  md << "## Input diagnostics\n\n";
  if (diagnostics.total() == 0) {
    md << "None: every message decoded and every sample was used.\n";
  } else {
    md << "| problem | count |\n|---|---|\n";
    for (const auto& kv : diagnostics.counts()) md << "| " << kv.first << " | " << kv.second << " |\n";
    md << "\nFirst messages:\n\n";
    std::size_t shown = 0;
    for (const auto& m : diagnostics.messages()) {
      if (++shown > 30) break;
      md << "- " << m << "\n";
    }
  }
  return md.str();
}

std::string results_csv(const std::vector<RunResult>& results) {
  std::ostringstream csv;
  csv << "run_id,variant,bed_type,cohesive,shape,theta_deg,mu_og,k,r_squared,abs_k_minus_1,samples,status,message,"
         "substitutes\n";
  csv.precision(10);
  for (const RunResult& r : results) {
    csv << r.run_id << ',' << variant_name(r.variant) << ',' << r.bed_type << ',' << (r.cohesive ? 1 : 0) << ','
        << paper::shape_name(r.shape) << ',' << r.tip_half_angle_deg << ',' << r.interface_friction << ',' << r.fit.k
        << ',' << r.fit.r_squared << ',' << std::fabs(r.fit.k - 1.0) << ',' << r.fit.samples << ','
        << (r.ok ? "ok" : "rejected") << ",\"" << r.message << "\",\"" << r.substitutes << "\"\n";
  }
  return csv.str();
}

std::string curves_csv(const std::vector<const Run*>& runs) {
  std::ostringstream csv;
  csv << "run_id,depth_m,force_dem_N,force_unmodified_N,force_modified_N\n";
  csv.precision(10);
  for (const Run* run : runs) {
    Soil soil;
    Intruder tool;
    model_inputs(run->header, soil, tool);
    Modeld unmod, mod;
    if (!Modeld::configure(soil, tool, Options::unmodified(), unmod).ok()) continue;
    if (!Modeld::configure(soil, tool, Options::modified(failure_mode_of(run->header)), mod).ok()) continue;
    for (const Sample& s : run->samples) {
      if (s.depth <= 0) continue;
      csv << run->header.run_id << ',' << s.depth << ',' << s.force_z << ',' << unmod.force(s.depth).force << ','
          << mod.force(s.depth).force << '\n';
    }
  }
  return csv.str();
}

}  // namespace malt::validate
