#include "cli/sim_runner.hpp"

#include <omp.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <memory>

#include <lcm/lcm-cpp.hpp>

#include "atomic_file.hpp"
#include "channels.hpp"
#include "io/checkpoint.hpp"
#include "io/run_log.hpp"
#include "io/run_messages.hpp"
#include "io/vtk_writer.hpp"
#include "protocols/bed_reuse.hpp"

namespace malt::sim {
namespace {

std::atomic<bool> g_stop{false};
extern "C" void on_signal(int) { g_stop.store(true); }

using Clock = std::chrono::steady_clock;

}  // namespace

int run_scene(const RunnerOptions& opt) {
  std::string error, scene_text, source;
  if (!opt.resume_path.empty()) {
    if (!read_checkpoint_scene(opt.resume_path, scene_text, error)) {
      std::fprintf(stderr, "malt-sim: %s\n", error.c_str());
      return 2;
    }
    source = opt.resume_path + " (scene)";
  } else if (!read_scene_text(opt.scene_path, scene_text, error)) {
    std::fprintf(stderr, "malt-sim: %s\n", error.c_str());
    return 2;
  } else {
    source = opt.scene_path;
  }
  Scene scene;
  if (!parse_scene(scene_text, source, scene, error)) {
    std::fprintf(stderr, "malt-sim: %s\n", error.c_str());
    return 2;
  }
  if (!opt.out_dir.empty()) scene.output.directory = opt.out_dir;
  if (!opt.lcm_url.empty()) scene.output.lcm_url = opt.lcm_url;
  if (opt.threads >= 0) scene.threads = opt.threads;
  if (scene.threads > 0) omp_set_num_threads(scene.threads);
  // A scene that does not fit this machine is LIGGGHTS's (MPI, many nodes):
  // say so before allocating. At most ~750 bytes per grain measured, plus
  // ~630 while a list rebuild holds the old and the new lists
  // (docs/sim-performance.md): 1.4 KB per grain at the peak.
  {
    long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
    const double ram = static_cast<double>(pages) * static_cast<double>(page);
    const double need = 1400.0 * static_cast<double>(scene.bed.particles);
    if (ram > 0 && need > 0.7 * ram) {
      std::fprintf(stderr, "malt-sim: %ld grains need about %.1f GB, more than 70%% of this machine's %.1f GB: run "
                   "this scene with LIGGGHTS instead:\n  malt-sim-deck %s DECK && cd DECK && mpirun -np N liggghts "
                   "-in in.penetration\n  then: malt-sim import-liggghts %s DECK/force.dat --packing P --surface H\n",
                   scene.bed.particles, need / 1e9, ram / 1e9, source.c_str(), source.c_str());
      return 2;
    }
  }
  const std::string dir = scene.output.directory;
  if (!ensure_directory(dir, error)) {
    std::fprintf(stderr, "malt-sim: %s\n", error.c_str());
    return 1;
  }
  const std::string checkpoint = dir + "/checkpoint.bin";

  PenetrationRun run(scene);
  if (!opt.resume_path.empty()) {
    if (!load_checkpoint(opt.resume_path, run, error)) {
      std::fprintf(stderr, "malt-sim: %s\n", error.c_str());
      return 2;
    }
    if (!opt.quiet)
      std::fprintf(stderr, "malt-sim: resumed '%s' at t = %.6f s, step %ld, phase %s\n", scene.name.c_str(),
                   run.world().time(), run.world().steps(), phase_name(run.state().phase));
  } else if (!opt.bed_path.empty()) {
    // Reuse a prepared bed: same grains and preparation, this scene's intruder.
    std::string bed_text;
    Scene bed_scene;
    if (!read_checkpoint_scene(opt.bed_path, bed_text, error) ||
        !parse_scene(bed_text, opt.bed_path + " (scene)", bed_scene, error) ||
        !(error = bed_mismatch(bed_scene, scene)).empty() || !load_checkpoint(opt.bed_path, run, error)) {
      std::fprintf(stderr, "malt-sim: bed %s cannot be used for %s: %s\n", opt.bed_path.c_str(),
                   scene.name.c_str(), error.c_str());
      return 2;
    }
    if (run.state().phase != Phase::penetrate || !run.state().samples.empty()) {
      std::fprintf(stderr, "malt-sim: %s is not a prepared bed (phase %s, %zu samples); make one with "
                   "malt-sim prepare\n", opt.bed_path.c_str(), phase_name(run.state().phase),
                   run.state().samples.size());
      return 2;
    }
    run.restart_penetration();
    if (!opt.quiet)
      std::fprintf(stderr, "malt-sim: penetrating the prepared bed %s (packing %.3f)\n", opt.bed_path.c_str(),
                   run.state().bed.packing_fraction);
  } else {
    run.start();
  }

  std::unique_ptr<lcm::LCM> bus;
  if (!scene.output.lcm_url.empty()) {
    bus = std::make_unique<lcm::LCM>(scene.output.lcm_url);
    if (!bus->good()) {
      std::fprintf(stderr, "malt-sim: cannot open LCM URL '%s'\n", scene.output.lcm_url.c_str());
      return 2;
    }
  }
  bool header_sent = false;
  int published = 0;
  auto publish_header = [&] {
    if (bus && !header_sent) {
      const auto h = run_header(run);
      bus->publish(channels::dem_header, &h);
      header_sent = true;
    }
  };

  g_stop.store(false);
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  const auto wall0 = Clock::now();
  auto last_print = wall0, last_checkpoint = wall0;
  const long step0 = run.world().steps();
  const double sim0 = run.world().time();
  const std::size_t grains = run.world().particles().size();
  const int cores = omp_get_max_threads();

  RunHooks hooks;
  hooks.on_sample = [&](const Sample& s) {
    if (!bus) return;
    publish_header();
    const auto m = run_sample(run, s, static_cast<int>(run.state().samples.size()) - 1);
    bus->publish(channels::dem_sample, &m);
    ++published;
  };
  // VTK snapshots for ParaView: grains and the intruder, every vtk_every_depth.
  const TriangleMesh mesh = intruder_mesh(scene.penetration.intruder);
  int snapshot = 0;
  hooks.on_depth_snapshot = [&](const World& w, const RunState&) {
    char name[64];
    std::snprintf(name, sizeof name, "/snapshot_%04d", snapshot++);
    std::string e;
    if (!write_particles_vtk(w.particles(), dir + name + "_grains.vtk", e) ||
        !write_mesh_vtk(mesh, w.intruder().apex, dir + name + "_intruder.vtk", e))
      std::fprintf(stderr, "malt-sim: %s\n", e.c_str());
  };
  std::atomic<bool> stop{false};
  // The last good state, in memory: a snapshot every 1000 steps, written out
  // if the engine fails (blow-up or NaN) so the run can be inspected or
  // resumed with a smaller time step from just before the failure.
  std::string last_good;
  long last_good_step = -1;
  const bool keep_snapshots = grains <= 2000000;  // the copy costs memory: ~250 bytes per grain
  hooks.on_progress = [&](const World& w, const RunState& st) {
    if (keep_snapshots) {
      last_good = checkpoint_bytes(scene_text, run);
      last_good_step = w.steps();
    }
    if (opt.stop_after_steps > 0 && w.steps() >= opt.stop_after_steps) stop.store(true);
    if (g_stop.load()) stop.store(true);
    const auto now = Clock::now();
    if (std::chrono::duration<double>(now - last_checkpoint).count() >= scene.output.checkpoint_every_s) {
      std::string e;
      if (!save_checkpoint(checkpoint, scene_text, run, e)) std::fprintf(stderr, "malt-sim: %s\n", e.c_str());
      last_checkpoint = now;
    }
    if (opt.quiet || std::chrono::duration<double>(now - last_print).count() < 2.0) return;
    last_print = now;
    const double wall = std::chrono::duration<double>(now - wall0).count();
    const double steps_per_s = static_cast<double>(w.steps() - step0) / wall;
    const double ns = 1e9 / (steps_per_s * static_cast<double>(grains)) * cores;
    char eta[64] = "";
    if (st.phase == Phase::penetrate) {
      const double left_sim = (scene.penetration.target_depth - run.depth()) / scene.penetration.velocity;
      const double sim_per_wall = (w.time() - sim0) / wall;
      std::snprintf(eta, sizeof eta, ", depth %.2f/%.2f mm, ETA %.0f s", run.depth() * 1e3,
                    scene.penetration.target_depth * 1e3, left_sim / sim_per_wall);
    }
    std::fprintf(stderr, "[%s] t = %.4f s, step %ld, %.0f steps/s, %.0f ns per particle-step per core%s\n",
                 phase_name(st.phase), w.time(), w.steps(), steps_per_s, ns, eta);
  };

  const RunStatus status = run.run(stop, hooks, error, opt.prepare_only ? Phase::penetrate : Phase::done);
  const double wall = std::chrono::duration<double>(Clock::now() - wall0).count();
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);

  std::string io_error;
  if (status == RunStatus::interrupted) {
    if (!save_checkpoint(checkpoint, scene_text, run, io_error) ||
        !write_results(run, dir, 1, wall, "interrupted; resume from " + checkpoint, io_error)) {
      std::fprintf(stderr, "malt-sim: %s\n", io_error.c_str());
      return 1;
    }
    if (bus) {
      publish_header();
      const auto e = run_end(run, 1, wall, "interrupted");
      bus->publish(channels::dem_end, &e);
    }
    std::fprintf(stderr, "malt-sim: interrupted at t = %.6f s (step %ld); checkpoint %s; resume with "
                 "malt-sim run --resume %s\n", run.world().time(), run.world().steps(), checkpoint.c_str(),
                 checkpoint.c_str());
    return 3;
  }
  if (status == RunStatus::failed) {
    // The failed state for inspection, and the last good one to resume from.
    std::string e;
    save_checkpoint(dir + "/failed_state.bin", scene_text, run, e);
    write_results(run, dir, 2, wall, error, e);
    std::fprintf(stderr, "malt-sim: engine failure: %s\n", error.c_str());
    const std::string good = dir + "/last_good.bin";
    if (!last_good.empty() && write_checkpoint_bytes(good, last_good, e))
      std::fprintf(stderr, "  last good state (step %ld): %s (malt-sim run --resume %s)\n", last_good_step,
                   good.c_str(), good.c_str());
    std::fprintf(stderr, "  failed state: %s/failed_state.bin\n", dir.c_str());
    return 1;
  }
  if (opt.prepare_only) {
    const std::string bed = dir + "/bed.bin";
    if (!save_checkpoint(bed, scene_text, run, io_error)) {
      std::fprintf(stderr, "malt-sim: %s\n", io_error.c_str());
      return 1;
    }
    std::printf("bed of %zu grains ready: packing %.3f (%s), surface at %.2f mm; wrote %s\n"
                "penetrate it with: malt-sim run SCENE --bed %s\n", grains, run.state().bed.packing_fraction,
                run.state().settled ? "settled" : "NOT settled", run.state().bed.surface_height * 1e3, bed.c_str(),
                bed.c_str());
    return 0;
  }
  if (!write_results(run, dir, 0, wall, "", io_error)) {
    std::fprintf(stderr, "malt-sim: %s\n", io_error.c_str());
    return 1;
  }
  if (bus) {
    publish_header();
    const auto e = run_end(run, 0, wall, "");
    bus->publish(channels::dem_end, &e);
  }
  const RunState& st = run.state();
  std::printf("run %s: %zu grains, packing %.3f (%s), surface at %.2f mm, %zu samples to %.1f mm, "
              "%ld steps in %.1f s wall\nwrote %s/run.lcm and %s/samples.csv\n",
              run_id_of(scene).c_str(), grains, st.bed.packing_fraction, st.settled ? "settled" : "NOT settled",
              st.bed.surface_height * 1e3, st.samples.size(), scene.penetration.target_depth * 1e3,
              run.world().steps(), wall, dir.c_str(), dir.c_str());
  return 0;
}

}  // namespace malt::sim
