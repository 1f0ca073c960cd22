#include "cli/repose_runner.hpp"

#include <omp.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>
#include <system_error>

#include <lcm/lcm-cpp.hpp>

#include "atomic_file.hpp"
#include "channels.hpp"
#include "input_file.hpp"
#include "io/repose_checkpoint.hpp"
#include "io/repose_result.hpp"
#include "io/vtk_writer.hpp"
#include "output_directory.hpp"
#include "scene/scene.hpp"

namespace malt::sim {
namespace {

std::atomic<bool> g_stop{false};
extern "C" void on_repose_signal(int) { g_stop.store(true); }

using Clock = std::chrono::steady_clock;
double seconds_between(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }
void report(const std::string& m) { std::fprintf(stderr, "malt-sim: %s\n", m.c_str()); }

/// The scene (from the file, or from the checkpoint being resumed) and where the run writes.
bool load(const RunnerOptions& opt, std::string& text, std::string& source, Scene& scene, std::string& error) {
  if (opt.out_given && opt.out_dir.empty()) {
    error = "--out: an empty output directory name (\".\" is the working directory)";
    return false;
  }
  std::string dir;
  if (!opt.resume_path.empty()) {
    CheckpointOrigin origin;
    if (!read_repose_checkpoint_origin(opt.resume_path, origin, error)) return false;
    text = origin.scene_text;
    source = opt.resume_path + " (scene)";
    dir = opt.out_given ? opt.out_dir : origin.output_dir;
    std::error_code ec;
    if (dir.empty() || !std::filesystem::is_directory(dir, ec)) {
      error = opt.resume_path + ": the run's output directory '" + dir + "' is not there; give --out DIR";
      return false;
    }
  } else {
    if (!read_scene_text(opt.scene_path, text, error)) return false;
    source = opt.scene_path;
    if (opt.out_given) dir = opt.out_dir;
  }
  if (!parse_scene(text, source, scene, error)) return false;
  if (!scene.repose.present) {
    error = source + ": has no [repose] section (malt-sim repose builds a sand pile from it; see docs/simulator.md)";
    return false;
  }
  if (!dir.empty()) scene.output.directory = dir;
  if (!opt.lcm_url.empty()) scene.output.lcm_url = opt.lcm_url;
  if (opt.threads >= 0) scene.threads = opt.threads;
  if (scene.threads > 0) omp_set_num_threads(scene.threads);
  return true;
}

}  // namespace

ExitCode run_repose(const RunnerOptions& opt, double* phi_deg) {
  if (phi_deg != nullptr) *phi_deg = NAN;
  std::string text, source, error;
  Scene scene;
  if (!load(opt, text, source, scene, error)) {
    report(error);
    return ExitCode::bad_input;
  }
  OutputDirectory directory;
  if (!directory.open(scene.output.directory, "malt-sim repose", error)) {
    report(error);
    return directory.in_use() ? ExitCode::in_use : ExitCode::failed;
  }
  const std::string dir = directory.path(), absolute = absolute_directory(dir);
  const std::string checkpoint = directory.file("checkpoint.bin");
  ReposeRun run(scene);
  if (!opt.resume_path.empty()) {
    if (!load_repose_checkpoint(opt.resume_path, run, error)) {
      report(error);
      return ExitCode::bad_input;
    }
    if (!opt.quiet)
      std::fprintf(stderr, "malt-sim: resumed pile '%s' at t = %.6f s, step %ld, phase %s\n", scene.name.c_str(),
                   run.world().time(), run.world().steps(), repose_phase_name(run.state().phase));
  } else {
    run.start();
    if (!opt.quiet)
      std::fprintf(stderr, "malt-sim: pile '%s': %zu grains in a cylinder %.1f mm across (%.1f grains)\n",
                   scene.name.c_str(), run.world().particles().size(), 2e3 * scene.repose.cylinder_radius,
                   2.0 * scene.repose.cylinder_radius / mean_diameter(scene));
  }
  std::unique_ptr<lcm::LCM> bus;
  if (!scene.output.lcm_url.empty()) {
    bus = std::make_unique<lcm::LCM>(scene.output.lcm_url);
    if (!bus->good()) {
      report("cannot open LCM URL '" + scene.output.lcm_url + "'");
      return ExitCode::bad_input;
    }
  }

  g_stop.store(false);
  std::signal(SIGINT, on_repose_signal);
  std::signal(SIGTERM, on_repose_signal);
  const auto wall0 = Clock::now();
  auto last_checkpoint = wall0, last_print = wall0;
  const long step0 = run.world().steps();
  std::atomic<bool> stop{false};
  std::string output_error;
  auto output_failed = [&](const std::string& e) {
    if (output_error.empty()) output_error = e;
    stop.store(true);
  };
  ReposeHooks hooks;
  // Frames numbered by the run's own count, so that a resumed run goes on
  // numbering instead of writing over the frames before the interruption.
  hooks.on_frame = [&](const World& w, const ReposeState& st, const char* label) {
    char name[96];
    std::snprintf(name, sizeof name, "/frame_%04ld_%s.vtk", st.frames, label);
    std::string e;
    if (!write_particles_vtk(w.particles(), dir + name, e)) output_failed(e);
    ++run.state().frames;
  };
  hooks.on_progress = [&](const World& w, const ReposeState& st) {
    if (opt.stop_after_steps > 0 && w.steps() >= opt.stop_after_steps) stop.store(true);
    if (g_stop.load()) stop.store(true);
    const auto now = Clock::now();
    if (seconds_between(last_checkpoint, now) >= scene.output.checkpoint_every_s) {
      std::string e;
      if (!save_repose_checkpoint(checkpoint, text, run, e, absolute)) output_failed(e);
      last_checkpoint = now;
    }
    if (!opt.quiet && seconds_between(last_print, now) >= 2.0) {
      last_print = now;
      const double wall = seconds_between(wall0, now);
      // Measured now, in every phase: st.max_speed is the stop criterion's
      // last check, which only the discharge makes (it read 0 until then).
      std::fprintf(stderr, "[%s] t = %.4f s, step %ld, %.0f steps/s, %ld grains on the saucer, fastest %.4f m/s\n",
                   repose_phase_name(st.phase), w.time(), w.steps(),
                   static_cast<double>(w.steps() - step0) / wall, run.grains_on_saucer(), run.fastest_on_saucer());
    }
  };
  const RunStatus status = run.run(stop, hooks, error);
  const double wall = seconds_between(wall0, Clock::now());
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);

  if (!output_error.empty()) {
    report("stopped at step " + std::to_string(run.world().steps()) + ": an output could not be written: " +
           output_error);
    return ExitCode::failed;
  }
  if (status == RunStatus::interrupted) {
    if (!save_repose_checkpoint(checkpoint, text, run, error, absolute)) {
      report(error);
      return ExitCode::failed;
    }
    std::fprintf(stderr, "malt-sim: interrupted at t = %.6f s (step %ld); checkpoint %s; resume with "
                 "malt-sim repose --resume %s\n", run.world().time(), run.world().steps(), checkpoint.c_str(),
                 checkpoint.c_str());
    return ExitCode::interrupted;
  }
  if (status == RunStatus::failed) {
    std::fprintf(stderr, "malt-sim: engine failure: %s\n", error.c_str());
    std::string e;
    if (save_repose_checkpoint(dir + "/failed_state.bin", text, run, e, absolute))
      std::fprintf(stderr, "  failed state: %s/failed_state.bin\n", dir.c_str());
    else
      report(e);
    return ExitCode::failed;
  }
  const PileSlope fit = run.fit();
  if (!write_repose_results(run, fit, dir, wall, error) ||
      !save_repose_checkpoint(checkpoint, text, run, error, absolute)) {
    report(error);
    return ExitCode::failed;
  }
  if (bus) {
    const auto m = repose_message(run, fit, wall);
    bus->publish(channels::repose_result, &m);
  }
  if (phi_deg != nullptr && fit.ok) *phi_deg = fit.phi_deg;
  std::printf("pile %s: phi = %.2f deg (rms %.3f mm, %zu surface grains; discharge %s), %zu grains, %ld on the "
              "saucer, %ld steps, %.1f s wall\nwrote %s/result.json\n",
              scene.name.c_str(), fit.ok ? fit.phi_deg : NAN, fit.rms_residual * 1e3, fit.points,
              run.state().stopped ? "stopped" : "NOT stopped", run.world().particles().size(),
              run.grains_on_saucer(), run.world().steps(), wall, dir.c_str());
  return fit.ok ? ExitCode::done : ExitCode::failed;
}

}  // namespace malt::sim
