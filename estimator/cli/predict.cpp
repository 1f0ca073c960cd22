#include "cli/predict.hpp"

#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>
#include <string>

#include "atomic_file.hpp"
#include "paper/conditions.hpp"

namespace malt::cli {
namespace {

struct PredictArgs {
  std::string type{"C"};
  std::string shape{"cone"};
  double theta_deg{30};
  double mu_og{0.3};
  bool cohesive{false};
  bool unmodified{false};
  std::string accuracy{"standard"};
  double depth_max_mm{0};  // 0: full burial of the tip
  int rows{16};
  std::string csv;
};

const char* accuracy_names[] = {"fast", "low", "standard", "high"};

/// "cone, sp (square_pyramid), ...": the labels --shape takes, with the long names it also takes.
std::string shape_choices() {
  std::string out;
  for (const ShapeInfo& s : kShapes) {
    out += std::string(out.empty() ? "" : ", ") + s.label;
    if (std::string(s.label) != s.name) out += std::string(" (") + s.name + ")";
  }
  return out;
}

int run(const PredictArgs& a) {
  if (a.type.size() != 1 || !paper::soil_for(a.type[0], false)) {
    std::fprintf(stderr, "malt predict: --type must be A, B, C or D (got '%s')\n", a.type.c_str());
    return 2;
  }
  const ShapeInfo* shape = find_shape(a.shape);
  if (shape == nullptr) {
    std::fprintf(stderr, "malt predict: --shape must be one of %s (got '%s')\n", shape_choices().c_str(),
                 a.shape.c_str());
    return 2;
  }
  Options options = paper::options_for(a.type[0], !a.unmodified);
  bool known_accuracy = false;
  for (int i = 0; i < 4; ++i) {
    if (a.accuracy == accuracy_names[i]) {
      options.accuracy = static_cast<Accuracy>(i);
      known_accuracy = true;
    }
  }
  if (!known_accuracy) {
    std::fprintf(stderr, "malt predict: --accuracy must be fast, low, standard or high (got '%s')\n", a.accuracy.c_str());
    return 2;
  }
  const Soil soil = *paper::soil_for(a.type[0], a.cohesive);
  const Intruder tool = paper::intruder_for(shape->shape, a.theta_deg, a.mu_og);
  Modeld model;
  const ConfigResult r = Modeld::configure(soil, tool, options, model);
  if (!r.ok()) {
    std::fprintf(stderr, "malt predict: rejected input: %s is %s\n", field_name(r.field), status_name(r.status));
    return 2;
  }
  const Coefficients<double>& c = model.coefficients();
  const paper::Condition cond{a.type[0], a.cohesive, shape->shape, a.theta_deg, a.mu_og};
  std::printf("condition   %s (%s model, %s failure, accuracy %s)\n", paper::label(cond).c_str(),
              a.unmodified ? "unmodified" : "modified (Table 7)",
              options.failure_mode == FailureMode::punching ? "punching" : "general", a.accuracy.c_str());
  std::printf("phi         %.2f deg   beta %.2f deg\n", soil.friction_angle / limits::deg, c.stagnant_angle / limits::deg);
  std::printf("K_phi, K_c  %.4f, %.4f   (failure mode, Eq. %s)\n", c.failure.K_phi, c.failure.K_c,
              options.failure_mode == FailureMode::punching ? "14" : "7-8");
  std::printf("Eq. 15      n = %.4f%s, factor %.4f -> K_phi %.4f, K_c %.4f\n", c.n, c.n_clamped ? " (clamped)" : "",
              c.friction_factor, c.K_phi, c.K_c);
  std::printf("f(Theta)    %.4f (Eq. 9)\n", c.tip_correction);
  std::printf("C'          %.1f Pa (Table 7)\n", c.bulk_cohesion);
  std::printf("z*          %.2f mm (Eq. 11)\n", c.characteristic_depth * 1e3);
  std::printf("tip height  %.1f mm\n\n", model.geometry().tip_height() * 1e3);

  const double z_max = a.depth_max_mm > 0 ? a.depth_max_mm * 1e-3 : model.geometry().tip_height();
  std::printf("%10s %14s %14s %14s %14s\n", "z [mm]", "F_p [N]", "friction [N]", "cohesion [N]", "dF/dz [N/m]");
  const int rows = a.rows < 2 ? 2 : a.rows;
  for (int i = 0; i < rows; ++i) {  // log-spaced from z_max/100 to z_max
    const double z = z_max * std::pow(100.0, static_cast<double>(i) / (rows - 1) - 1.0);
    const ForceResult<double> f = model.force(z);
    std::printf("%10.3f %14.6g %14.6g %14.6g %14.6g\n", z * 1e3, f.force, f.friction, f.cohesion, f.slope);
  }
  if (!a.csv.empty()) {
    std::ostringstream csv;
    csv << "# " << paper::label(cond) << ", K_phi=" << c.K_phi << ", K_c=" << c.K_c << ", C'=" << c.bulk_cohesion
        << " Pa, z*=" << c.characteristic_depth << " m\n";
    csv << "depth_m,force_N,friction_N,cohesion_N,slope_N_per_m\n";
    csv.precision(10);
    for (int i = 0; i <= 200; ++i) {
      const double z = z_max * std::pow(100.0, i / 200.0 - 1.0);
      const ForceResult<double> f = model.force(z);
      csv << z << ',' << f.force << ',' << f.friction << ',' << f.cohesion << ',' << f.slope << '\n';
    }
    std::string error;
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
  auto args = std::make_shared<PredictArgs>();
  CLI::App* cmd = app.add_subcommand("predict", "Coefficients and F_p(z) table of a paper condition");
  cmd->add_option("--type", args->type, "Bed type A, B, C or D (Table 1)")->capture_default_str();
  cmd->add_option("--shape", args->shape, shape_choices())->capture_default_str();
  cmd->add_option("--theta", args->theta_deg, "Tip half-angle [deg]")->capture_default_str();
  cmd->add_option("--mu-og", args->mu_og, "Intruder-grain friction")->capture_default_str();
  cmd->add_flag("--cohesive", args->cohesive, "Cohesive bed (C/mu_gg = 1000 Pa)");
  cmd->add_flag("--unmodified", args->unmodified, "Paper's unmodified model (C'=C, general failure, no Eq. 15)");
  cmd->add_option("--accuracy", args->accuracy, "fast, low, standard or high")->capture_default_str();
  cmd->add_option("--depth-max", args->depth_max_mm, "Deepest depth [mm] (default: tip height)");
  cmd->add_option("--rows", args->rows, "Rows of the printed table")->capture_default_str();
  cmd->add_option("--csv", args->csv, "Write 201 log-spaced rows as CSV here");
  cmd->callback([args]() {
    const int rc = run(*args);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace malt::cli
