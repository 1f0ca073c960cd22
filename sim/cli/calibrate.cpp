// malt-sim calibrate: χ at the scene's μ_gg for a target φ (Sec. 2.1.2 as a
// measurement: how a user turns a measured soil into DEM parameters).
// φ grows with χ (Table 1), so the target is bracketed in [χ_min, χ_max]
// (χ_min 0 unless a pile without rolling resistance runs off the saucer
// entirely and has no φ) and the bracket halved: each χ is a sand pile per
// seed, in its own folder OUT/chi_<χ>_seed<s>/ (scene.toml made from the scene with that χ and
// seed). A folder whose result.json exists is read, not run again; one
// with a checkpoint is resumed; so the same command resumes the study.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>


#include "atomic_file.hpp"
#include "cli/repose_runner.hpp"
#include "cli/run_folder.hpp"
#include "input_file.hpp"
#include "output_directory.hpp"
#include "scene/scene.hpp"
#include "toml_reader.hpp"

namespace malt::sim {
namespace {

void report(const std::string& m) { std::fprintf(stderr, "malt-sim calibrate: %s\n", m.c_str()); }

/// φ from a finished run's result.json (NaN when it has none).
double phi_of_result(const std::string& path) {
  std::string text, error;
  if (!read_input_file(path, "result", InputKind::regular_file, text, error)) return NAN;
  const std::size_t at = text.find("\"phi_deg\": ");
  if (at == std::string::npos) return NAN;
  char* end = nullptr;
  const double v = std::strtod(text.c_str() + at + 11, &end);
  return end == text.c_str() + at + 11 ? NAN : v;
}

struct Study {
  const CalibrateOptions& opt;
  toml::table root;  ///< the scene as parsed
  std::string out;
  std::vector<unsigned> seeds;
  std::ostringstream log;  ///< every point, for calibration.json
  bool first_point{true};

  /// φ at χ: mean and standard deviation over the seeds; false when a run
  /// did not finish (its exit status in `rc`).
  bool phi_at(double chi, double& mean, double& spread, ExitCode& rc) {
    std::vector<double> phis;
    for (unsigned seed : seeds) {
      char name[64];
      std::snprintf(name, sizeof name, "/chi_%.6f_seed%u", chi, seed);
      const std::string dir = out + name;
      double phi = phi_of_result(dir + "/result.json");
      if (std::isnan(phi)) {
        toml::table t = root;
        if (!t["grains"].is_table()) t.insert_or_assign("grains", toml::table{});
        t["grains"].as_table()->insert_or_assign("rolling_shape", chi);
        if (!t["scene"].is_table()) t.insert_or_assign("scene", toml::table{});
        t["scene"].as_table()->insert_or_assign("seed", static_cast<std::int64_t>(seed));
        std::ostringstream scene;
        scene << "# made by malt-sim calibrate from " << opt.scene_path << "\n" << t << "\n";
        std::string error;
        if (!write_run_scene(dir, scene.str(), error)) {
          report(error);
          rc = ExitCode::failed;
          return false;
        }
        RunnerOptions r;
        r.resume_path = checkpoint_to_resume(dir);
        if (r.resume_path.empty()) r.scene_path = dir + "/scene.toml";
        r.out_dir = dir;
        r.out_given = true;
        r.threads = opt.threads;
        r.quiet = opt.quiet;
        if (!opt.quiet) std::fprintf(stderr, "malt-sim calibrate: chi = %.6f, seed %u\n", chi, seed);
        rc = run_repose(r, &phi);
        if (rc != ExitCode::done) return false;
      }
      phis.push_back(phi);
      log << (first_point ? "" : ",\n") << "    {\"chi\": " << chi << ", \"seed\": " << seed << ", \"phi_deg\": " << phi
          << "}";
      first_point = false;
    }
    mean = 0;
    for (double p : phis) mean += p;
    mean /= static_cast<double>(phis.size());
    spread = 0;
    for (double p : phis) spread += (p - mean) * (p - mean);
    spread = phis.size() > 1 ? std::sqrt(spread / static_cast<double>(phis.size() - 1)) : 0.0;
    if (!opt.quiet) std::fprintf(stderr, "malt-sim calibrate: chi = %.6f: phi = %.2f +- %.2f deg\n", chi, mean, spread);
    return true;
  }
};

}  // namespace

ExitCode calibrate(const CalibrateOptions& opt) {
  std::string text, error;
  Scene scene;
  if (!read_scene_text(opt.scene_path, text, error) || !parse_scene(text, opt.scene_path, scene, error)) {
    report(error);
    return ExitCode::bad_input;
  }
  if (!scene.repose.present) {
    report(opt.scene_path + ": has no [repose] section");
    return ExitCode::bad_input;
  }
  if (!(opt.target_phi_deg > 0 && opt.target_phi_deg < 90) || !(opt.chi_max > 0 && opt.chi_max <= 10) ||
      !(opt.chi_min >= 0 && opt.chi_min < opt.chi_max) || opt.iterations < 0 || opt.iterations > 30 ||
      !(opt.tolerance_deg >= 0)) {
    report("--target-phi must be in (0, 90) deg, --chi-max in (0, 10], --chi-min in [0, chi_max), "
           "--iterations in [0, 30], --tolerance >= 0");
    return ExitCode::bad_input;
  }
  Study s{opt, {}, opt.out_dir.empty() ? scene.output.directory + "-calibrate" : opt.out_dir, opt.seeds, {}, true};
  if (s.seeds.empty()) s.seeds.push_back(scene.seed);
  if (!config::TomlReader::parse(text, opt.scene_path, s.root, error)) {
    report(error);
    return ExitCode::bad_input;
  }
  OutputDirectory directory;  // the study's own folder; each run locks its subfolder
  if (!directory.open(s.out, "malt-sim calibrate", error)) {
    report(error);
    return directory.in_use() ? ExitCode::in_use : ExitCode::failed;
  }
  double lo = opt.chi_min, hi = opt.chi_max, phi_lo = 0, phi_hi = 0, spread_lo = 0, spread_hi = 0, spread = 0;
  ExitCode rc = ExitCode::done;
  if (!s.phi_at(lo, phi_lo, spread_lo, rc) || !s.phi_at(hi, phi_hi, spread_hi, rc)) return rc;
  const double target = opt.target_phi_deg;
  std::string verdict = "bracketed";
  double hit = NAN;  // a midpoint within the tolerance of the target
  if (!(phi_lo <= target && target <= phi_hi)) {
    verdict = target < phi_lo ? "below the bracket" : "above the bracket";
  } else {
    for (int k = 0; k < opt.iterations; ++k) {
      const double mid = 0.5 * (lo + hi);
      double phi_mid = 0;
      if (!s.phi_at(mid, phi_mid, spread, rc)) return rc;
      if (phi_mid < target) {
        lo = mid;
        phi_lo = phi_mid;
        spread_lo = spread;
      } else {
        hi = mid;
        phi_hi = phi_mid;
        spread_hi = spread;
      }
      if (std::fabs(phi_mid - target) <= opt.tolerance_deg) {
        hit = mid;
        break;
      }
    }
  }
  // χ by linear interpolation in the final bracket; its uncertainty: half the
  // bracket, and the seed spread of φ turned into χ through the bracket's slope.
  const double slope = hi > lo && phi_hi != phi_lo ? (phi_hi - phi_lo) / (hi - lo) : NAN;
  const double chi = std::isfinite(hit)                     ? hit
                     : hi > lo && std::isfinite(slope) && slope > 0 ? lo + (target - phi_lo) / slope
                                                               : 0.5 * (lo + hi);
  const double chi_bracket = 0.5 * (hi - lo);
  const double seed_spread_deg = std::fmax(spread_lo, spread_hi);
  const double chi_seeds = std::isfinite(slope) && slope > 0 ? seed_spread_deg / slope : NAN;
  char fragment[600];
  std::snprintf(fragment, sizeof fragment,
                "# malt-sim calibrate %s: target phi %.2f deg at mu_gg = %.4g (%s)\n"
                "# chi = %.4f, bracket [%.4f, %.4f] (half width %.4f), seed spread of phi %.2f deg (chi %.4f), "
                "%zu seed(s)\n[grains]\nfriction = %.6g\nrolling_shape = %.6f\n",
                opt.scene_path.c_str(), target, scene.world.grains.friction, verdict.c_str(), chi, lo, hi,
                chi_bracket, seed_spread_deg, chi_seeds, s.seeds.size(), scene.world.grains.friction, chi);
  std::ostringstream json;
  json << "{\n  \"target_phi_deg\": " << target << ",\n  \"friction\": " << scene.world.grains.friction
       << ",\n  \"verdict\": \"" << verdict << "\",\n  \"chi\": " << chi << ",\n  \"bracket\": [" << lo << ", " << hi
       << "],\n  \"chi_half_bracket\": " << chi_bracket << ",\n  \"seed_spread_phi_deg\": " << seed_spread_deg
       << ",\n  \"chi_from_seed_spread\": " << (std::isfinite(chi_seeds) ? std::to_string(chi_seeds) : "null")
       << ",\n  \"runs\": [\n" << s.log.str() << "\n  ]\n}\n";
  auto put = [&](const std::string& name, const std::string& body) {
    return write_file_atomically(directory.file(name), [&](std::ostream& o, std::string&) {
      return static_cast<bool>(o << body);
    }, error);
  };
  if (!put("rolling_shape.toml", fragment) || !put("calibration.json", json.str())) {
    report(error);
    return ExitCode::failed;
  }
  std::printf("%swrote %s and %s\n", fragment, directory.file("rolling_shape.toml").c_str(),
              directory.file("calibration.json").c_str());
  return verdict == "bracketed" ? ExitCode::done : ExitCode::failed;
}

}  // namespace malt::sim
