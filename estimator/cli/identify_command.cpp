#include "cli/identify_command.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <sstream>
#include <string>

#include "atomic_file.hpp"
#include "cli/model_options.hpp"
#include "cli/scripts_dir.hpp"
#include "identify/bed_reference.hpp"
#include "identify/penetration_input.hpp"
#include "malt/malt.hpp"
#include "node/node_config.hpp"
#include "run_header_model.hpp"

namespace malt::cli {
namespace {

struct IdentifyArgs {
  std::string file;
  std::string config;         // node TOML: soil, tool, identifier.*, ids (as the node reads them)
  std::string run_id;         // DEM log: only this run
  std::string track;          // CSV of the estimate after every sample
  std::string plot;           // PNG of the track (scripts/plot_identify.py)
  int every{0};               // print every N accepted samples (0: 20 lines)
  double offset_range_mm{5};  // z0 search half range
  double forgetting{1};
  std::string mode{"auto"};
  CLI::Option* offset_option{nullptr};
  CLI::Option* forgetting_option{nullptr};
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

const char* mode_name(FailureMode m) { return m == FailureMode::punching ? "punching" : "general"; }

/// The soil, tool and identifier settings every run starts from: the node
/// configuration's (--config) or the defaults, then the options given.
struct Setup {
  node::FileConfig file;
  IdentifierConfig identifier;
};

bool make_setup(const IdentifyArgs& a, Setup& s, std::string& error) {
  if (!a.config.empty() && !node::load_node_config(a.config, s.file, error)) return false;
  s.identifier = s.file.node.identifier.config;  // the node's identifier.* keys, or their defaults
  if (a.config.empty() || a.offset_option->count() > 0) {
    s.identifier.offset_half_range = a.offset_range_mm * 1e-3;
    s.identifier.offset_count = s.identifier.offset_half_range == 0 ? 1 : IdentifierConfig{}.offset_count;
  }
  if (a.config.empty() || a.forgetting_option->count() > 0) s.identifier.forgetting_factor = a.forgetting;
  for (const auto& m : kModeChoices)
    if (a.mode == m.name) {
      s.identifier.mode = m.value;
      return true;
    }
  error = "--mode: '" + a.mode + "' is not auto, general or punching";
  return false;
}

struct RunOutcome {
  SoilEstimate<double> final;
  long rejected{0};
  bool configured{false};
};

/// One run through the identifier: the track (every sample) and ~20 lines printed.
RunOutcome identify_run(const IdentifyArgs& a, const identify::PenetrationInput& in, const identify::PenetrationRun& run,
                        const Soil& soil, const Intruder& tool, const Options& options, const IdentifierConfig& cfg,
                        std::ostringstream& track) {
  RunOutcome out;
  Identifierd id;
  const IdentifierConfigResult r = Identifierd::configure(soil, tool, options, cfg, id);
  if (!r.ok()) {
    const char* what = r.field != Field::none ? field_name(r.field) : identifier_setting_name(r.setting);
    std::fprintf(stderr, "malt identify: %s: %s: %s\n", run.name.c_str(), what, status_name(r.status));
    return out;
  }
  out.configured = true;
  const long rows = static_cast<long>(run.samples.size());
  const long every = a.every > 0 ? a.every : (rows > 20 ? rows / 20 : 1);
  std::printf("%10s %10s %8s %13s %16s %8s %9s  %s\n", "depth[mm]", "force[N]", "phi[deg]", "+-", "C'[Pa] +-",
              "mode", "z0[mm]", "flags");
  long n = 0;
  for (const identify::Sample& s : run.samples) {
    ++n;
    if (id.update(s.depth, s.force) == SampleStatus::rejected_input) {
      std::fprintf(stderr, "malt identify: %s: sample rejected (NaN, Inf or out of range), state kept\n",
                   in.where(run, s).c_str());
      ++out.rejected;
    }
    const SoilEstimate<double> e = id.estimate();
    const char* mode = e.valid ? mode_name(e.mode) : "none";
    track << run.name << ',' << s.depth << ',' << s.force << ',' << n << ',' << deg(e.friction_angle) << ','
          << deg(e.friction_angle_sigma) << ',' << e.bulk_cohesion << ',' << e.bulk_cohesion_sigma << ',' << mode << ','
          << e.surface_offset << ',' << e.flags << '\n';
    if (n % every == 0)
      std::printf("%10.3f %10.3f %8.3f +- %8.3f %9.1f +- %6.1f %8s %9.3f  %s\n", s.depth * 1e3, s.force,
                  deg(e.friction_angle), deg(e.friction_angle_sigma), e.bulk_cohesion, e.bulk_cohesion_sigma, mode,
                  e.surface_offset * 1e3, flag_names(e.flags).c_str());
    out.final = e;
  }
  return out;
}

void print_final(const SoilEstimate<double>& e) {
  std::printf("\nfinal (%u accepted, %u ignored, %u rejected, %u outliers):\n", e.accepted, e.ignored, e.rejected,
              e.outliers);
  if (!e.valid) {
    std::printf("  no estimate: %s\n", flag_names(e.flags).c_str());
    return;
  }
  for (int m = 0; m < 2; ++m) {
    const SoilCandidate<double>& c = e.candidates[m];
    std::printf("  %-8s phi = %.2f +- %.2f deg, C' = %.1f +- %.1f Pa%s%s\n", m == 0 ? "general" : "punching",
                deg(c.friction_angle), deg(c.friction_angle_sigma), c.bulk_cohesion, c.bulk_cohesion_sigma,
                c.in_regime ? "" : " (outside its phi regime)", c.outside_model ? " (outside the model)" : "");
  }
  std::printf("  chosen: %s, z0 = %.3f +- %.3f mm, condition %.1f, flags %s\n", mode_name(e.mode),
              e.surface_offset * 1e3, e.surface_offset_sigma * 1e3, e.condition, flag_names(e.flags).c_str());
}

/// A DEM run: the identified soil next to the bed the run was made with.
/// The difference is the model's error seen from the other side (Eq. 4
/// inverted on DEM forces), never a calibration.
void print_against_bed(const SoilEstimate<double>& e, const identify::BedReference& bed) {
  char across[48] = "grain size not in the header";
  if (bed.grains_across > 0) std::snprintf(across, sizeof across, "%.1f grains across", bed.grains_across);
  std::printf("  bed: %s, %s, %s; phi = %.2f deg (%s), C = %.1f Pa (DEM), C' = %.1f Pa (Table 7 rule)\n",
              bed.type.c_str(), bed.shape.c_str(), across, deg(bed.friction_angle), bed.phi_source.c_str(),
              bed.cohesion, bed.bulk_cohesion);
  if (!e.valid) return;
  for (int m = 0; m < 2; ++m) {
    const SoilCandidate<double>& c = e.candidates[m];
    std::printf("  %-8s identified - bed: phi %+.2f deg, C' %+.1f Pa%s\n", m == 0 ? "general" : "punching",
                deg(c.friction_angle - bed.friction_angle), c.bulk_cohesion - bed.bulk_cohesion,
                static_cast<int>(e.mode) == m ? " (chosen)" : "");
  }
  std::printf("  (the model's error seen from the other side: Eq. 4 inverted on the DEM's force; not tuned)\n");
}

int run(const IdentifyArgs& a) {
  Setup setup;
  std::string error;
  if (!make_setup(a, setup, error)) {
    std::fprintf(stderr, "malt identify: %s\n", error.c_str());
    return 2;
  }
  identify::PenetrationInput in;
  const identify::CandumpSettings candump{setup.file.node.ids, setup.file.node.depth_timeout};
  if (!identify::read_penetration_input(a.file, candump, in, error)) {
    std::fprintf(stderr, "malt identify: %s\n", error.c_str());
    return 2;
  }
  for (const identify::InputIssue& i : in.issues)
    std::fprintf(stderr, "malt identify: %s%s%s\n", i.where.c_str(), i.where.empty() ? "" : ": ", i.what.c_str());
  std::printf("%s: %s, %zu run%s\n", a.file.c_str(), identify::format_name(in.format), in.runs.size(),
              in.runs.size() == 1 ? "" : "s");
  if (in.format == identify::InputFormat::candump)
    std::printf("  %ld other frames, %ld MEASURED_FORCE without a fresh DEPTH before it (unused, as on the node)\n",
                in.ignored_frames, in.unpaired_forces);
  if (in.format == identify::InputFormat::dem_lcm && in.other_channel_events > 0)
    std::printf("  %ld events on other channels (not penetration runs), skipped\n", in.other_channel_events);
  std::ostringstream track;
  track << "run,depth_m,force_N,sample,phi_deg,phi_sigma_deg,cohesion_Pa,cohesion_sigma_Pa,mode,surface_offset_m,flags\n";
  long rejected = 0, identified = 0;
  bool bad_setting = false;
  for (const identify::PenetrationRun& run : in.runs) {
    if (!a.run_id.empty() && run.name != a.run_id) continue;
    Soil soil = setup.file.soil;
    Intruder tool = setup.file.intruder;
    Options options = setup.file.options;
    if (run.has_header) {  // the run's own bed and intruder (replay_input's reading)
      model_inputs(run.header, soil, tool);
      options = Options::modified(failure_mode_of(run.header));
    }
    if (!a.model.apply(soil, tool, options, error)) {  // the options given win
      std::fprintf(stderr, "malt identify: %s\n", error.c_str());
      return 2;
    }
    if (in.runs.size() > 1 || run.has_header) {
      double deepest = 0;
      for (const identify::Sample& s : run.samples) deepest = std::fmax(deepest, s.depth);
      std::printf("\nrun '%s' (%zu samples, to %.2f mm", run.name.c_str(), run.samples.size(), deepest * 1e3);
      if (run.has_header) std::printf(" = %.2f tip heights", deepest / identify::bed_reference(run.header).tip_height);
      std::printf(")\n");
    }
    const RunOutcome o = identify_run(a, in, run, soil, tool, options, setup.identifier, track);
    if (!o.configured) {
      bad_setting = true;
      continue;
    }
    ++identified;
    rejected += o.rejected;
    print_final(o.final);
    if (run.has_header) print_against_bed(o.final, identify::bed_reference(run.header));
  }
  if (bad_setting) return 2;
  if (identified == 0) {
    std::fprintf(stderr, "malt identify: %s: no run%s to identify\n", a.file.c_str(),
                 a.run_id.empty() ? "" : (" '" + a.run_id + "'").c_str());
    return 2;
  }
  std::string track_path = a.track;
  if (track_path.empty() && !a.plot.empty()) track_path = a.plot + ".csv";
  if (!track_path.empty() && !write_file_atomically(track_path, track.str(), error)) {
    std::fprintf(stderr, "malt identify: %s\n", error.c_str());
    return 2;
  }
  if (!a.plot.empty()) {
    const std::string cmd =
        std::string("/usr/bin/python3 '") + scripts_dir() + "/plot_identify.py' '" + track_path + "' '" + a.plot + "'";
    if (std::system(cmd.c_str()) != 0) {
      std::fprintf(stderr, "malt identify: plotting failed (%s)\n", cmd.c_str());
      return 1;
    }
  }
  if (!in.issues.empty() || rejected > 0) return 3;  // every good sample was used; the bad ones were named
  return 0;
}

}  // namespace

void add_identify_command(CLI::App& app) {
  auto a = std::make_shared<IdentifyArgs>();
  CLI::App* cmd = app.add_subcommand(
      "identify",
      "Identify phi and C' from depth and force: a CSV, a candump log or a DEM LCM log (docs/identifier.md)");
  cmd->add_option("file", a->file,
                  "CSV (depth_m,force_N per row), candump -l log (DEPTH + MEASURED_FORCE) or DEM run.lcm (one "
                  "identification per run, its bed and intruder from the run's header)")
      ->required();
  cmd->add_option("--config", a->config,
                  "Node configuration (TOML): soil, intruder, identifier.* and the CAN ids, as the node reads them");
  cmd->add_option("--run", a->run_id, "DEM log: identify only this run");
  cmd->add_option("--track", a->track, "Write the estimate after every sample as CSV here (scripts/plot_identify.py)");
  cmd->add_option("--plot", a->plot, "Plot the track to this PNG (scripts/plot_identify.py; the track beside it)");
  cmd->add_option("--every", a->every, "Print every N samples (default: about 20 lines)");
  a->offset_option =
      cmd->add_option("--offset-range-mm", a->offset_range_mm, "Search the free surface within +-this [mm]; 0: known")
          ->capture_default_str();
  a->forgetting_option =
      cmd->add_option("--forgetting", a->forgetting, "Forgetting factor per sample, (0.5, 1]")->capture_default_str();
  cmd->add_option("--mode", a->mode, "Failure mode: auto (the phi boundary), general or punching")->capture_default_str();
  a->model.add_to(*cmd, "Known soil and tool (phi, C and mu_gg are identified, not used); over --config and DEM headers");
  cmd->callback([a]() {
    const int rc = run(*a);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace malt::cli
