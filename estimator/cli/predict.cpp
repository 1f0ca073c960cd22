#include "cli/predict.hpp"

#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "atomic_file.hpp"
#include "can/codec.hpp"
#include "can/ids.hpp"
#include "cli/model_options.hpp"
#include "fields/input_fields.hpp"
#include "node/node_config.hpp"
#include "node/node_core.hpp"
#include "paper/conditions.hpp"

namespace malt::cli {
namespace {

constexpr int kRowsMin = 2;
constexpr int kRowsMax = 10000;
constexpr int kCsvRows = 201;

struct PredictArgs {
  std::string config;
  std::string type{"C"};
  std::string shape{"cone"};
  std::string theta_deg{"30"};
  std::string mu_og{"0.3"};
  bool cohesive{false};
  bool unmodified{false};
  std::string depth_max_mm;  // empty: the tip height
  std::string rows{"16"};
  std::string csv;
  ModelOptions model;
  CLI::Option* theta_option{nullptr};
  CLI::Option* mu_og_option{nullptr};
};

/// What the model is computed from, for the report and for error messages.
struct Inputs {
  Soil soil;
  Intruder tool;
  Options options;
  std::string source;  // "paper condition C-dry-cone-30deg-mu0.3" or "node config FILE"
  node::FileConfig file;  // with --config: the node's whole configuration
};

/// "cone, sp (square_pyramid), ...": the labels --shape takes, with the long names it also takes.
std::string shape_choices() {
  std::string out;
  for (const ShapeInfo& s : kShapes) {
    out += std::string(out.empty() ? "" : ", ") + s.label;
    if (std::string(s.label) != s.name) out += std::string(" (") + s.name + ")";
  }
  return out;
}

int usage(const std::string& message) {
  std::fprintf(stderr, "malt predict: %s\n", message.c_str());
  return 2;
}

/// The paper's condition (Table 1, Table 2) selected by --type, --shape,
/// --theta, --mu-og, --cohesive, --unmodified.
bool paper_inputs(const PredictArgs& a, Inputs& in, std::string& error) {
  if (a.type.size() != 1 || !paper::soil_for(a.type[0], false)) {
    error = "--type must be A, B, C or D (got \"" + a.type + "\")";
    return false;
  }
  const ShapeInfo* shape = find_shape(a.shape);
  if (shape == nullptr) {
    error = "--shape must be one of " + shape_choices() + " (got \"" + a.shape + "\")";
    return false;
  }
  double theta = 0, mu_og = 0;
  if (!parse_number(a.theta_deg, theta)) {
    error = "--theta = \"" + a.theta_deg + "\" must be a number";
    return false;
  }
  if (!parse_number(a.mu_og, mu_og)) {
    error = "--mu-og = \"" + a.mu_og + "\" must be a number";
    return false;
  }
  in.soil = *paper::soil_for(a.type[0], a.cohesive);
  in.tool = paper::intruder_for(shape->shape, theta, mu_og);
  in.options = paper::options_for(a.type[0], !a.unmodified);
  in.source = "paper condition " + paper::label(paper::Condition{a.type[0], a.cohesive, shape->shape, theta, mu_og});
  return true;
}

/// How a refused field was given: its option if on the command line, else
/// its key (from the paper condition, the config file or a default).
std::string name_of(const PredictArgs& a, Field field) {
  if (field == Field::tip_half_angle && a.theta_option->count() > 0) return "--theta";
  if (field == Field::interface_friction && a.mu_og_option->count() > 0) return "--mu-og";
  const fields::InputField* f = fields::find_field(field);
  const std::string key = f != nullptr ? f->key : field_name(field);
  return a.model.given(field) ? "--" + key : key;
}

/// What the configured node sends for a DEPTH frame of each depth: the node
/// core itself, fed one frame per depth (DEPTH quantized by its DBC signal,
/// FORCE by its own). `status` gets the ForceStatus bits; -1: no FORCE.
struct NodeAnswer {
  double force{0};
  int status{-1};
};
std::vector<NodeAnswer> node_answers(const node::FileConfig& file, const Modeld& model,
                                     const std::vector<double>& depths) {
  node::NodeCore core(file.node);
  core.install_model(model, file.param_set_id);
  std::vector<NodeAnswer> out;
  std::uint8_t counter = 0;
  can::Micros now = 1;
  for (double z : depths) {
    can::Frame f;
    can::encode_depth(can::DepthMsg{z, 0.0, false, counter}, f);
    can::address_tx(file.node.ids, can::Message::depth, f);
    counter = static_cast<std::uint8_t>((counter + 1U) & 0x0FU);
    const node::Outputs answers = core.on_frame(f, now++);
    NodeAnswer a;
    for (int i = 0; i < answers.count; ++i) {
      can::ForceMsg m;
      if (answers.frames[i].id == can::id_of(file.node.ids, can::Message::force) &&
          can::decode_force(answers.frames[i], m) == can::DecodeError::none) {
        a = NodeAnswer{m.force, m.status};
      }
    }
    out.push_back(a);
  }
  return out;
}

std::string force_status_names(int bits) {
  if (bits < 0) return "none sent";
  static const char* kNames[] = {"stale", "saturated", "outside_model", "no_model"};
  std::string out;
  for (int b = 0; b < 4; ++b)
    if (bits & (1 << b)) out += (out.empty() ? "" : "+") + std::string(kNames[b]);
  return out.empty() ? "ok" : out;
}

std::string value_text(const fields::InputField& f, const Inputs& in) {
  if (f.kind == fields::Kind::choice) return fields::choice_name(f.field, in.tool, in.options);
  if (f.kind == fields::Kind::flag) return in.options.interface_friction ? "true" : "false";
  const double v = fields::user_value(f.field, in.soil, in.tool);
  return fields::number(v, v) + (*f.unit != '\0' ? std::string(" ") + f.unit : "");
}

void print_report(const Inputs& in, const Modeld& model) {
  const Coefficients<double>& c = model.coefficients();
  const Options& o = in.options;
  const bool punching = o.failure_mode == FailureMode::punching;
  std::printf("inputs      %s\n", in.source.c_str());
  for (const fields::InputField& f : fields::input_fields()) {
    if (f.field == Field::prism_length && !describe(in.tool.shape).uses_prism_length) continue;
    std::printf("  %-30s %s\n", f.key, value_text(f, in).c_str());
  }
  std::printf("model       %s failure, cohesion rule %s, Eq. 15 %s, accuracy %s\n", punching ? "punching" : "general",
              fields::choice_name(Field::cohesion_rule, in.tool, o).c_str(), o.interface_friction ? "on" : "off",
              fields::choice_name(Field::accuracy, in.tool, o).c_str());
  std::printf("phi         %.2f deg   beta %.2f deg\n", in.soil.friction_angle / limits::deg,
              c.stagnant_angle / limits::deg);
  std::printf("K_phi, K_c  %.4f, %.4f   (failure mode, Eq. %s)\n", c.failure.K_phi, c.failure.K_c,
              punching ? "14" : "7-8");
  std::printf("Eq. 15      n = %.4f%s, factor %.4f -> K_phi %.4f, K_c %.4f\n", c.n, c.n_clamped ? " (clamped)" : "",
              c.friction_factor, c.K_phi, c.K_c);
  std::printf("f(Theta)    %.4f (Eq. 9, the tip's stagnant zone; not on the body)\n", c.tip_correction);
  const char* rule = !punching ? "C' = C: general failure"
                     : o.cohesion_rule == CohesionRule::table7
                         ? "C' = psi C / mu_gg: punching, table7 (C read as the DEM interparticle parameter)"
                         : "C' = C: as_given (C read as a bulk cohesion)";
  std::printf("C'          %.1f Pa (%s)\n", c.bulk_cohesion, rule);
  std::printf("z*          %.2f mm (Eq. 11)\n", c.characteristic_depth * 1e3);
  const Geometry<double>& g = model.geometry();
  std::printf("tip height  %.1f mm; tested range to %.1f mm (h + %g widths), flag beyond_tested past it\n\n",
              g.tip_height() * 1e3, g.tested_depth() * 1e3, limits::tested_widths_past_tip);
}

/// Log-spaced depths from z_max / 100 to z_max.
std::vector<double> depths(double z_max, int rows) {
  std::vector<double> z;
  for (int i = 0; i < rows; ++i) z.push_back(z_max * std::pow(100.0, static_cast<double>(i) / (rows - 1) - 1.0));
  return z;
}

int run(const PredictArgs& a) {
  Inputs in;
  std::string error;
  if (!a.config.empty()) {
    if (!node::load_node_config(a.config, in.file, error)) return usage(error);  // file:line: key ...
    in.soil = in.file.soil;
    in.tool = in.file.intruder;
    in.options = in.file.options;
    in.source = "node config " + a.config;
  } else if (!paper_inputs(a, in, error)) {
    return usage(error);
  }
  if (!a.model.apply(in.soil, in.tool, in.options, error)) return usage(error);
  std::string given;
  for (const std::string& key : a.model.given_keys()) given += (given.empty() ? "" : ", ") + key;
  if (!given.empty()) in.source += ", with " + given + " from the command line";
  Modeld model;
  const ConfigResult r = Modeld::configure(in.soil, in.tool, in.options, model);
  if (!r.ok()) return usage(fields::rejection(r, in.soil, in.tool, in.options, name_of(a, r.field)));

  double z_max = model.geometry().tip_height();
  if (!a.depth_max_mm.empty()) {
    const FieldRange<double> depth = field_range<double>(Field::depth);
    if (!checked_number("--depth-max", a.depth_max_mm, NumberRange{0.0, depth.hi * 1e3, true, false, " mm"}, z_max,
                        error))
      return usage(error);
    z_max *= 1e-3;
  }
  double rows = 0;
  if (!checked_number("--rows", a.rows, NumberRange{kRowsMin, kRowsMax, false, true, ""}, rows, error))
    return usage(error);

  print_report(in, model);
  const bool with_node = !a.config.empty();
  const std::vector<double> z = depths(z_max, static_cast<int>(rows));
  const std::vector<NodeAnswer> node = with_node ? node_answers(in.file, model, z) : std::vector<NodeAnswer>{};
  std::printf("%10s %14s %14s %14s %14s  %-32s", "z [mm]", "F_p [N]", "friction [N]", "cohesion [N]", "dF/dz [N/m]",
              "status");
  if (with_node) std::printf(" %12s  %s", "FORCE [N]", "ForceStatus");
  std::printf("\n");
  for (std::size_t i = 0; i < z.size(); ++i) {
    const ForceResult<double> f = model.force(z[i]);
    const std::string status = is_error(f.status) ? status_name(f.status) : fields::flag_names(f.flags);
    std::printf("%10.3f %14.6g %14.6g %14.6g %14.6g  %-32s", z[i] * 1e3, f.force, f.friction, f.cohesion, f.slope,
                status.c_str());
    if (with_node) std::printf(" %12.1f  %s", node[i].force, force_status_names(node[i].status).c_str());
    std::printf("\n");
  }
  std::printf("\nstatus: past_tip = the body is in the bed (K_phi rho_g psi g S(h) (z - h), no f); past_body = held "
              "at full burial; beyond_tested = more than %g widths past burial: an extrapolation\n",
              limits::tested_widths_past_tip);
  if (with_node)
    std::printf("FORCE: what this node sends for a DEPTH frame of that depth (its core and codec: DEPTH in 1e-5 m, "
                "FORCE in 0.5 N steps up to 32767.5 N)\n");
  if (!a.csv.empty()) {
    const Coefficients<double>& c = model.coefficients();
    std::ostringstream csv;
    csv << "# " << in.source << ", K_phi=" << c.K_phi << ", K_c=" << c.K_c << ", C'=" << c.bulk_cohesion
        << " Pa, z*=" << c.characteristic_depth << " m\n";
    csv << "depth_m,force_N,friction_N,cohesion_N,slope_N_per_m,status\n";
    csv.precision(10);
    for (double d : depths(z_max, kCsvRows)) {
      const ForceResult<double> f = model.force(d);
      csv << d << ',' << f.force << ',' << f.friction << ',' << f.cohesion << ',' << f.slope << ','
          << fields::flag_names(f.flags) << '\n';
    }
    if (!write_file_atomically(a.csv, csv.str(), error)) {
      std::fprintf(stderr, "malt predict: %s\n", error.c_str());
      return 1;
    }
    std::printf("\nwrote %s\n", a.csv.c_str());
  }
  return 0;
}

}  // namespace

void add_predict_command(CLI::App& app) {
  auto a = std::make_shared<PredictArgs>();
  CLI::App* cmd = app.add_subcommand(
      "predict",
      "Coefficients and the F_p(z) table of a paper condition, of any soil and tool (--soil.*, --intruder.*, "
      "--model.*: the node TOML's keys), or of a node configuration (--config)");
  const std::string paper = "Paper condition (Table 1, Table 2)";
  CLI::Option* config =
      cmd->add_option("--config", a->config,
                      "Node configuration (TOML): predict with its soil, intruder and model, and show the FORCE the "
                      "node would send");
  std::vector<CLI::Option*> paper_options = {
      cmd->add_option("--type", a->type, "Bed type A, B, C or D (Table 1)")->capture_default_str()->group(paper),
      cmd->add_option("--shape", a->shape, shape_choices() + "; picks Table 2's size")
          ->capture_default_str()
          ->group(paper),
      a->theta_option = cmd->add_option("--theta", a->theta_deg, "Tip half-angle [deg]; picks Table 2's size")
                            ->capture_default_str()
                            ->type_name("NUMBER")
                            ->group(paper),
      a->mu_og_option = cmd->add_option("--mu-og", a->mu_og, "Intruder-grain friction mu_og")
                            ->capture_default_str()
                            ->type_name("NUMBER")
                            ->group(paper),
      cmd->add_flag("--cohesive", a->cohesive, "Cohesive bed (C/mu_gg = 1000 Pa)")->group(paper),
      cmd->add_flag("--unmodified", a->unmodified, "Paper's unmodified model (C'=C, general failure, no Eq. 15)")
          ->group(paper),
  };
  for (CLI::Option* o : paper_options) o->excludes(config);
  a->model.add_to(*cmd, "Any field (over the paper condition or --config)");
  a->model.option(Field::tip_half_angle)->excludes(a->theta_option);
  a->model.option(Field::interface_friction)->excludes(a->mu_og_option);
  cmd->add_option("--depth-max", a->depth_max_mm, "Deepest depth [mm], in (0, 1e6] (default: tip height)")
      ->type_name("NUMBER");
  cmd->add_option("--rows", a->rows, "Rows of the printed table, 2 to 10000")->capture_default_str()->type_name("INT");
  cmd->add_option("--csv", a->csv, "Write 201 log-spaced rows as CSV here");
  cmd->callback([a]() {
    const int rc = run(*a);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace malt::cli
