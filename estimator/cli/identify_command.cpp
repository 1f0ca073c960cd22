#include "cli/identify_command.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <sstream>
#include <string>

#include "atomic_file.hpp"
#include "cli/model_options.hpp"
#include "input_file.hpp"
#include "malt/malt.hpp"

namespace malt::cli {
namespace {

struct IdentifyArgs {
  std::string file;
  std::string track;          // CSV of the estimate after every sample
  int every{0};               // print every N accepted samples (0: 20 lines)
  double offset_range_mm{5};  // z0 search half range
  double forgetting{1};
  std::string mode{"auto"};
  ModelOptions model;
};

double deg(double rad) { return rad / limits::deg; }

std::string flag_names(unsigned flags) {
  static const char* names[] = {"depth_range", "not_separable", "offset_not_separable", "outside_model",
                                "mode_ambiguous", "motion_ignored", "input_rejected"};
  std::string out;
  for (unsigned i = 0; i < 7; ++i)
    if (flags & (1U << i)) out += (out.empty() ? "" : "|") + std::string(names[i]);
  return out.empty() ? "-" : out;
}

/// One CSV row: "depth_m,force_N" (more columns ignored). False on a row
/// that is not two numbers.
bool parse_row(const std::string& line, double& z, double& f) {
  const char* p = line.c_str();
  char* end = nullptr;
  z = std::strtod(p, &end);
  if (end == p) return false;
  while (*end == ' ' || *end == '\t') ++end;
  if (*end != ',') return false;
  p = end + 1;
  f = std::strtod(p, &end);
  if (end == p) return false;
  while (*end == ' ' || *end == '\t' || *end == '\r') ++end;
  return *end == '\0' || *end == ',';
}

int run(const IdentifyArgs& a) {
  Soil soil;  // ρ_g, ψ, g of the paper's beds unless given
  Intruder tool;
  Options options;
  std::string error;
  if (!a.model.apply(soil, tool, options, error)) {
    std::fprintf(stderr, "malt identify: %s\n", error.c_str());
    return 2;
  }
  IdentifierConfig cfg;
  cfg.offset_half_range = a.offset_range_mm * 1e-3;
  if (cfg.offset_half_range == 0) cfg.offset_count = 1;
  cfg.forgetting_factor = a.forgetting;
  bool mode_known = false;
  for (const auto& m : kModeChoices)
    if (a.mode == m.name) {
      cfg.mode = m.value;
      mode_known = true;
    }
  if (!mode_known) {
    std::fprintf(stderr, "malt identify: --mode: '%s' is not auto, general or punching\n", a.mode.c_str());
    return 2;
  }
  Identifierd id;
  const IdentifierConfigResult r = Identifierd::configure(soil, tool, options, cfg, id);
  if (!r.ok()) {
    const char* what = r.field != Field::none ? field_name(r.field) : identifier_setting_name(r.setting);
    std::fprintf(stderr, "malt identify: %s: %s\n", what, status_name(r.status));
    return 2;
  }
  std::string content;
  if (!read_input_file(a.file, "CSV file", InputKind::file_or_fifo, content, error)) {
    std::fprintf(stderr, "malt identify: %s\n", error.c_str());
    return 2;
  }
  // First pass: count the data rows, for the print interval.
  std::istringstream in(content);
  std::string line;
  int rows = 0;
  while (std::getline(in, line))
    if (!line.empty() && line[0] != '#') ++rows;
  const int every = a.every > 0 ? a.every : (rows > 20 ? rows / 20 : 1);
  std::ostringstream track;
  track << "depth_m,force_N,sample,phi_deg,phi_sigma_deg,cohesion_Pa,cohesion_sigma_Pa,mode,surface_offset_m,flags\n";
  std::printf("%10s %10s %8s %13s %16s %8s %9s  %s\n", "depth[mm]", "force[N]", "phi[deg]", "+-", "C'[Pa] +-",
              "mode", "z0[mm]", "flags");
  in.clear();
  in.seekg(0);
  int line_no = 0, data_no = 0, bad_lines = 0, rejected = 0;
  SoilEstimate<double> e;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line[0] == '#') continue;
    double z = 0, f = 0;
    if (!parse_row(line, z, f)) {
      if (data_no == 0 && line_no == 1) continue;  // a header
      std::fprintf(stderr, "malt identify: %s:%d: not 'depth_m,force_N': %s\n", a.file.c_str(), line_no, line.c_str());
      ++bad_lines;
      continue;
    }
    ++data_no;
    const SampleStatus s = id.update(z, f);
    if (s == SampleStatus::rejected_input) {
      std::fprintf(stderr, "malt identify: %s:%d: sample rejected (NaN, Inf or out of range), state kept\n",
                   a.file.c_str(), line_no);
      ++rejected;
    }
    e = id.estimate();
    const char* mode = e.mode == FailureMode::punching ? "punching" : "general";
    track << z << ',' << f << ',' << data_no << ',' << deg(e.friction_angle) << ',' << deg(e.friction_angle_sigma) << ','
          << e.bulk_cohesion << ',' << e.bulk_cohesion_sigma << ',' << (e.valid ? mode : "none") << ','
          << e.surface_offset << ',' << e.flags << '\n';
    if (data_no % every == 0)
      std::printf("%10.3f %10.3f %8.3f +- %8.3f %9.1f +- %6.1f %8s %9.3f  %s\n", z * 1e3, f, deg(e.friction_angle),
                  deg(e.friction_angle_sigma), e.bulk_cohesion, e.bulk_cohesion_sigma, e.valid ? mode : "none",
                  e.surface_offset * 1e3, flag_names(e.flags).c_str());
  }
  if (!a.track.empty() && !write_file_atomically(a.track, track.str(), error)) {
    std::fprintf(stderr, "malt identify: %s\n", error.c_str());
    return 2;
  }
  std::printf("\nfinal (%u accepted, %u ignored, %u rejected, %u outliers):\n", e.accepted, e.ignored, e.rejected,
              e.outliers);
  if (!e.valid) {
    std::printf("  no estimate: %s\n", flag_names(e.flags).c_str());
  } else {
    for (int m = 0; m < 2; ++m) {
      const SoilCandidate<double>& c = e.candidates[m];
      std::printf("  %-8s phi = %.2f +- %.2f deg, C' = %.1f +- %.1f Pa%s%s\n", m == 0 ? "general" : "punching",
                  deg(c.friction_angle), deg(c.friction_angle_sigma), c.bulk_cohesion, c.bulk_cohesion_sigma,
                  c.in_regime ? "" : " (outside its phi regime)", c.outside_model ? " (outside the model)" : "");
    }
    std::printf("  chosen: %s, z0 = %.3f +- %.3f mm, condition %.1f, flags %s\n",
                e.mode == FailureMode::punching ? "punching" : "general", e.surface_offset * 1e3,
                e.surface_offset_sigma * 1e3, e.condition, flag_names(e.flags).c_str());
  }
  if (bad_lines > 0 || rejected > 0) return 3;  // every good row was used; the bad ones were named
  return 0;
}

}  // namespace

void add_identify_command(CLI::App& app) {
  auto a = std::make_shared<IdentifyArgs>();
  CLI::App* cmd = app.add_subcommand(
      "identify", "Identify phi and C' from a CSV of depth [m] and force [N] (penetrometer mode, docs/identifier.md)");
  cmd->add_option("file", a->file, "CSV: depth_m,force_N per row (header and # comments allowed)")->required();
  cmd->add_option("--track", a->track, "Write the estimate after every sample as CSV here (scripts/plot_identify.py)");
  cmd->add_option("--every", a->every, "Print every N samples (default: about 20 lines)");
  cmd->add_option("--offset-range-mm", a->offset_range_mm, "Search the free surface within +-this [mm]; 0: known")
      ->capture_default_str();
  cmd->add_option("--forgetting", a->forgetting, "Forgetting factor per sample, (0.5, 1]")->capture_default_str();
  cmd->add_option("--mode", a->mode, "Failure mode: auto (the phi boundary), general or punching")->capture_default_str();
  a->model.add_to(*cmd, "Known soil and tool (phi, C and mu_gg are identified, not used)");
  cmd->callback([a]() {
    const int rc = run(*a);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace malt::cli
