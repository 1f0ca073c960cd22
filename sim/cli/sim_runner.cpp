#include "cli/sim_runner.hpp"

#include <omp.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <string>
#include <system_error>

#include "atomic_file.hpp"
#include "output_directory.hpp"
#include "io/checkpoint.hpp"
#include "io/live_stream.hpp"
#include "io/phase_costs_output.hpp"
#include "io/prepared_bed.hpp"
#include "io/run_log.hpp"
#include "io/run_messages.hpp"
#include "io/strain_rate_output.hpp"
#include "io/vtk_writer.hpp"
#include "protocols/penetration_run.hpp"
#include "scene/scene.hpp"

namespace malt::sim {
namespace {

// Peak memory of a whole run per grain (the process's peak RSS): 1,804-1,868
// bytes measured on 50,000 grains, of which the engine ~750, the last good
// state ~550 and a rebuild's transients the rest (docs/sim-performance.md,
// "Where a whole run's memory went").
constexpr double kPeakBytesPerGrain = 1900.0;
// The share of this machine's memory a scene may need; the rest is for the
// system, other jobs and the error of the estimate above (a margin chosen,
// not measured).
constexpr double kMaxMemoryShare = 0.7;
// The last good state is kept in memory as a checkpoint's bytes (280 per
// grain for the 250 grains of tests/sim/data/tiny.toml, scene included);
// above this many grains (about 0.5 GB) the copy is not kept.
constexpr std::size_t kMaxGrainsForLastGood = 2000000;
// The progress line at most once per this wall time [s].
constexpr double kProgressEverySeconds = 2.0;

std::atomic<bool> g_stop{false};
extern "C" void on_signal(int) { g_stop.store(true); }

using Clock = std::chrono::steady_clock;

double seconds_between(Clock::time_point from, Clock::time_point to) {
  return std::chrono::duration<double>(to - from).count();
}

void report(const std::string& message) { std::fprintf(stderr, "malt-sim: %s\n", message.c_str()); }

/// The run's scene as text (what checkpoints carry), where it came from, and parsed.
struct SceneOfRun {
  std::string text;
  std::string source;  ///< for messages: the scene file, or "<checkpoint> (scene)"
  Scene scene;
};

// Resuming: the run goes on writing where it wrote (the directory the
// checkpoint records), not into its scene's output.directory, which may
// be another run's folder by now; --out says otherwise.
bool resumed_output_directory(const RunnerOptions& opt, const CheckpointOrigin& origin, std::string& dir,
                              std::string& error) {
  if (opt.out_given) {
    dir = opt.out_dir;
    return true;
  }
  if (origin.output_dir.empty()) {
    error = opt.resume_path + ": the checkpoint records no output directory; give --out DIR";
    return false;
  }
  std::error_code ec;
  if (!std::filesystem::is_directory(origin.output_dir, ec)) {
    error = opt.resume_path + ": the run wrote into " + origin.output_dir +
            ", which is not a directory any more; give --out DIR to say where the resumed run writes";
    return false;
  }
  dir = origin.output_dir;
  return true;
}

// Pass 1: the scene from the checkpoint being resumed or from the scene file,
// with the command line's overrides applied.
bool load_scene_of_run(const RunnerOptions& opt, SceneOfRun& out, std::string& error) {
  if (opt.out_given && opt.out_dir.empty()) {
    error = "--out: an empty output directory name (\".\" is the working directory)";
    return false;
  }
  std::string resumed_dir;
  if (!opt.resume_path.empty()) {
    CheckpointOrigin origin;
    if (!read_checkpoint_origin(opt.resume_path, origin, error) ||
        !resumed_output_directory(opt, origin, resumed_dir, error))
      return false;
    out.text = origin.scene_text;
    out.source = opt.resume_path + " (scene)";
  } else {
    if (!read_scene_text(opt.scene_path, out.text, error)) return false;
    out.source = opt.scene_path;
  }
  if (!parse_scene(out.text, out.source, out.scene, error)) return false;
  if (out.scene.repose.present) {  // its intruder is not checked against the box: a pile has none
    error = out.source + ": has a [repose] section: it is a sand pile (malt-sim repose), not a penetration";
    return false;
  }
  Scene& scene = out.scene;
  if (!resumed_dir.empty()) {
    scene.output.directory = resumed_dir;
  } else if (opt.out_given) {
    scene.output.directory = opt.out_dir;
  }
  if (!opt.lcm_url.empty()) scene.output.lcm_url = opt.lcm_url;
  if (opt.threads >= 0) scene.threads = opt.threads;
  if (scene.threads > 0) omp_set_num_threads(scene.threads);
  return true;
}

// Pass 1b: a bounded number of VTK files, unless --force (prepare writes none).
bool vtk_output_is_bounded(const RunnerOptions& opt, const SceneOfRun& s, std::string& error) {
  const double files = planned_vtk_files(s.scene);
  if (opt.force || opt.prepare_only || files <= static_cast<double>(kMaxVtkFiles)) return true;
  char what[320];
  std::snprintf(what, sizeof what,
                "output.vtk_every_depth = %g m writes about %.0f VTK files over penetration.target_depth = %g m, "
                "more than %ld; take a larger value, or give --force to write them all",
                s.scene.output.vtk_every_depth, files, s.scene.penetration.target_depth, kMaxVtkFiles);
  const std::string& where = s.scene.output.vtk_every_depth_where;
  error = (where.empty() ? s.source + ": " : where) + what;
  return false;
}

// Pass 2: a scene that does not fit this machine is LIGGGHTS's (MPI, many
// nodes). Says so, with the commands, before anything is allocated.
bool fits_this_machine(const SceneOfRun& s) {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  const double ram = static_cast<double>(pages) * static_cast<double>(page);
  const double need = kPeakBytesPerGrain * static_cast<double>(s.scene.bed.particles);
  if (!(ram > 0 && need > kMaxMemoryShare * ram)) return true;
  std::fprintf(stderr, "malt-sim: %ld grains need about %.1f GB, more than %.0f%% of this machine's %.1f GB: run "
               "this scene with LIGGGHTS instead:\n  malt-sim run %s --engine liggghts --ranks N [--hostfile F]\n",
               s.scene.bed.particles, need / 1e9, kMaxMemoryShare * 100.0, ram / 1e9, s.source.c_str());
  return false;
}

// Pass 3 (prepared bed): the grains and preparation of the bed, the scene's
// intruder, the penetration from its start.
bool open_on_bed(const std::string& bed_path, const Scene& scene, PenetrationRun& run, bool quiet) {
  std::string bytes, error;
  if (!read_checkpoint_file(bed_path, bytes, error) || !open_prepared_bed(bytes, bed_path, scene, run, error)) {
    std::fprintf(stderr, "malt-sim: bed %s cannot be used for %s: %s\n", bed_path.c_str(), scene.name.c_str(),
                 error.c_str());
    return false;
  }
  if (!quiet)
    std::fprintf(stderr, "malt-sim: penetrating the prepared bed %s (packing %.3f)\n", bed_path.c_str(),
                 run.state().bed.packing_fraction);
  return true;
}

// Pass 3: the run's starting state: resumed, on a prepared bed, or new.
bool open_run(const RunnerOptions& opt, const Scene& scene, PenetrationRun& run) {
  if (!opt.resume_path.empty()) {
    std::string error;
    if (!load_checkpoint(opt.resume_path, run, error)) {
      report(error);
      return false;
    }
    if (!opt.quiet)
      std::fprintf(stderr, "malt-sim: resumed '%s' at t = %.6f s, step %ld, phase %s\n", scene.name.c_str(),
                   run.world().time(), run.world().steps(), phase_name(run.state().phase));
    return true;
  }
  if (!opt.bed_path.empty()) return open_on_bed(opt.bed_path, scene, run, opt.quiet);
  run.start();
  return true;
}

std::string fmt_widths(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", x);
  return buf;
}

/// The last good state, in memory: a checkpoint's bytes at every progress
/// call (every 1000 steps), written out if the engine fails (blow-up or
/// NaN) so that the run can be inspected, or resumed with a smaller time
/// step from just before the failure.
struct LastGood {
  bool keep{false};
  std::string bytes;
  long step{-1};
};

/// The progress line: phase, time, speed and, while penetrating, depth and ETA.
class ProgressLine {
 public:
  ProgressLine(const PenetrationRun& run, Clock::time_point start)
      : start_(start), last_print_(start), step0_(run.world().steps()), sim0_(run.world().time()),
        grains_(run.world().particles().size()), cores_(omp_get_max_threads()) {}

  void print_if_due(const World& w, const RunState& st, const PenetrationRun& run, const PenetrationSpec& pen,
                    Clock::time_point now) {
    if (seconds_between(last_print_, now) < kProgressEverySeconds) return;
    last_print_ = now;
    const double wall = seconds_between(start_, now);
    const double steps_per_s = static_cast<double>(w.steps() - step0_) / wall;
    const double ns = 1e9 / (steps_per_s * static_cast<double>(grains_)) * cores_;
    char eta[64] = "";
    if (st.phase == Phase::penetrate) {
      const double left_sim = (pen.target_depth - run.depth()) / pen.velocity;
      const double sim_per_wall = (w.time() - sim0_) / wall;
      std::snprintf(eta, sizeof eta, ", depth %.2f/%.2f mm, ETA %.0f s", run.depth() * 1e3, pen.target_depth * 1e3,
                    left_sim / sim_per_wall);
    }
    std::fprintf(stderr, "[%s] t = %.4f s, step %ld, %.0f steps/s, %.0f ns per particle-step per core%s\n",
                 phase_name(st.phase), w.time(), w.steps(), steps_per_s, ns, eta);
  }

 private:
  Clock::time_point start_, last_print_;
  long step0_;
  double sim0_;
  std::size_t grains_;
  int cores_;
};

/// Where the run writes.
struct Outputs {
  std::string dir;         ///< output.directory (or, resuming, the checkpoint's)
  std::string absolute;    ///< the same, absolute: what checkpoints record for --resume
  std::string checkpoint;  ///< dir/checkpoint.bin: periodic, and on an interruption
};

/// What the passes after the run need.
struct RunEnding {
  const SceneOfRun& scene;
  const Outputs& out;
  PenetrationRun& run;
  LiveStream& stream;
  std::size_t grains;  ///< when the run started
  double wall;         ///< [s] of this process's run
};

// Pass 5: interrupted. Checkpoint and results, the stream's end, how to resume.
ExitCode finish_interrupted(const RunEnding& r) {
  std::string error;
  if (!save_checkpoint(r.out.checkpoint, r.scene.text, r.run, error, r.out.absolute) ||
      !write_results(r.run, r.out.dir, run_end_status::interrupted, r.wall,
                     "interrupted; resume from " + r.out.checkpoint, error)) {
    report(error);
    return ExitCode::failed;
  }
  r.stream.end(r.run, run_end_status::interrupted, r.wall, "interrupted");
  std::fprintf(stderr, "malt-sim: interrupted at t = %.6f s (step %ld); checkpoint %s; resume with "
               "malt-sim run --resume %s\n", r.run.world().time(), r.run.world().steps(), r.out.checkpoint.c_str(),
               r.out.checkpoint.c_str());
  return ExitCode::interrupted;
}

// Pass 5: engine failure. The failed state for inspection, and the last
// good one to resume from; a file among them that cannot be written is
// reported, and the others are still tried.
ExitCode finish_failed(const RunEnding& r, const std::string& failure, const LastGood& last_good) {
  const std::string& dir = r.out.dir;
  std::fprintf(stderr, "malt-sim: engine failure: %s\n", failure.c_str());
  std::string e;
  const bool failed_saved = save_checkpoint(dir + "/failed_state.bin", r.scene.text, r.run, e, r.out.absolute);
  if (!failed_saved) report(e);
  if (!write_results(r.run, dir, run_end_status::failed, r.wall, failure, e)) report(e);
  const std::string good = dir + "/last_good.bin";
  if (!last_good.bytes.empty()) {
    if (write_checkpoint_bytes(good, last_good.bytes, e))
      std::fprintf(stderr, "  last good state (step %ld): %s (malt-sim run --resume %s)\n", last_good.step,
                   good.c_str(), good.c_str());
    else
      report(e);
  }
  if (failed_saved) std::fprintf(stderr, "  failed state: %s/failed_state.bin\n", dir.c_str());
  return ExitCode::failed;
}

// Pass 5: an output could not be written during the run (periodic
// checkpoint, VTK snapshot). The run stopped there rather than go on for
// hours without a checkpoint or with holes in its outputs; the last
// checkpoint written before, if any, is where to resume once there is room.
ExitCode finish_output_failed(const RunEnding& r, const std::string& failure, const std::string& resume_from) {
  std::fprintf(stderr, "malt-sim: stopped at t = %.6f s (step %ld): an output could not be written: %s\n",
               r.run.world().time(), r.run.world().steps(), failure.c_str());
  if (!resume_from.empty())
    std::fprintf(stderr, "  the last checkpoint: %s (malt-sim run --resume %s)\n", resume_from.c_str(),
                 resume_from.c_str());
  return ExitCode::failed;
}

// Pass 5: malt-sim prepare. The bed as bed.bin, and how to use it.
ExitCode finish_prepared(const RunEnding& r) {
  const std::string bed = r.out.dir + "/bed.bin";
  std::string error;
  if (!save_checkpoint(bed, r.scene.text, r.run, error, r.out.absolute) ||
      !write_phase_costs_json(r.run, r.out.dir, r.run.world().threads(), error)) {
    report(error);
    return ExitCode::failed;
  }
  const RunState& st = r.run.state();
  std::printf("bed of %zu grains ready: packing %.3f (%s), surface at %.2f mm, %ld steps; wrote %s\n"
              "penetrate it with: malt-sim run SCENE --bed %s\n", r.grains,
              st.bed.packing_fraction, st.settled ? "settled" : "NOT settled", st.bed.surface_height * 1e3,
              r.run.world().steps(), bed.c_str(), bed.c_str());
  return ExitCode::done;
}

// Pass 5: the whole run done. Results, the stream's end, a summary line.
ExitCode finish_done(const RunEnding& r) {
  std::string error;
  if (!write_results(r.run, r.out.dir, run_end_status::complete, r.wall, "", error)) {
    report(error);
    return ExitCode::failed;
  }
  r.stream.end(r.run, run_end_status::complete, r.wall, "");
  const Scene& scene = r.scene.scene;
  const RunState& st = r.run.state();
  const std::string& dir = r.out.dir;
  std::printf("run %s: %zu grains, packing %.3f (%s), surface at %.2f mm, %zu samples to %.1f mm, "
              "%ld steps in %.1f s wall\nwrote %s/run.lcm and %s/samples.csv\n",
              run_id_of(scene).c_str(), r.grains, st.bed.packing_fraction,
              st.settled ? "settled" : "NOT settled", st.bed.surface_height * 1e3, st.samples.size(),
              scene.penetration.target_depth * 1e3, r.run.world().steps(), r.wall, dir.c_str(), dir.c_str());
  return ExitCode::done;
}

}  // namespace

ExitCode run_scene(const RunnerOptions& opt) {
  SceneOfRun s;
  std::string error;
  if (!load_scene_of_run(opt, s, error)) {
    report(error);
    return ExitCode::bad_input;
  }
  const Scene& scene = s.scene;
  if (!vtk_output_is_bounded(opt, s, error)) {
    report(error);
    return ExitCode::bad_input;
  }
  if (!fits_this_machine(s)) return ExitCode::bad_input;
  // Created and locked before anything is written into it; held to the end.
  OutputDirectory directory;
  if (!directory.open(scene.output.directory, opt.prepare_only ? "malt-sim prepare" : "malt-sim run", error)) {
    report(error);
    return directory.in_use() ? ExitCode::in_use : ExitCode::failed;
  }
  const std::string dir = directory.path();
  const Outputs out{dir, absolute_directory(dir), directory.file("checkpoint.bin")};

  PenetrationRun run(scene);
  if (!open_run(opt, scene, run)) return ExitCode::bad_input;
  LiveStream stream;
  if (!stream.open(scene.output.lcm_url)) {
    std::fprintf(stderr, "malt-sim: cannot open LCM URL '%s'\n", scene.output.lcm_url.c_str());
    return ExitCode::bad_input;
  }

  // Pass 4: the run, with its hooks: live samples, VTK snapshots, the last
  // good state, stop requests, periodic checkpoints and the progress line.
  g_stop.store(false);
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  const auto wall0 = Clock::now();
  auto last_checkpoint = wall0;
  ProgressLine progress(run, wall0);
  const std::size_t grains = run.world().particles().size();
  LastGood last_good;
  last_good.keep = grains <= kMaxGrainsForLastGood;
  std::atomic<bool> stop{false};

  // The first output that cannot be written stops the run (finish_output_failed).
  std::string output_error;
  std::string resume_from = opt.resume_path;  // the newest checkpoint on disk of this run
  auto output_failed = [&](const std::string& e) {
    if (output_error.empty()) output_error = e;
    stop.store(true);
  };

  RunHooks hooks;
  hooks.on_sample = [&](const Sample& sample) { stream.sample(run, sample); };
  // VTK snapshots for ParaView: grains and the intruder, every vtk_every_depth.
  // Numbered by depth, so that a resumed run continues the numbering instead
  // of writing over the snapshots the interrupted run made.
  const TriangleMesh mesh = intruder_mesh(scene.penetration.intruder);
  const double vtk_every = scene.output.vtk_every_depth;
  hooks.on_depth_snapshot = [&](const World& w, const RunState& st) {
    const long snapshot = std::lround(st.next_snapshot_depth / vtk_every);
    char name[64];
    std::snprintf(name, sizeof name, "/snapshot_%04ld", snapshot);
    std::string e;
    if (!write_particles_vtk(w.particles(), dir + name + "_grains.vtk", e) ||
        !write_mesh_vtk(mesh, w.intruder().apex, dir + name + "_intruder.vtk", e))
      output_failed(e);
  };
  // Each strain-rate window: its field for ParaView and, live, its message.
  hooks.on_strain_window = [&](const StrainRateWindow& w, const StrainRateField& field) {
    char name[64];
    std::snprintf(name, sizeof name, "/strain_rate_%03d.vtk", w.index);
    std::string e;
    if (!write_strain_rate_vtk(field, dir + name, e)) output_failed(e);
    stream.strain_rate(run, w);
    if (!opt.quiet)
      std::fprintf(stderr, "malt-sim: strain-rate window %d/%d (depth %.2f-%.2f mm, %zu snapshots): %s, "
                   "high region meets the surface %s\n", w.index + 1, strain_rate_window_count(scene),
                   w.depth_from * 1e3, w.depth_to * 1e3, w.snapshots,
                   !w.verdict.ok ? "no verdict" : w.verdict.general ? "general failure" : "punching",
                   w.verdict.surface_reach <= -1 ? "nowhere"
                                               : (fmt_widths(w.verdict.surface_reach) + " widths beyond the edge").c_str());
  };
  hooks.on_progress = [&](const World& w, const RunState& st) {
    if (last_good.keep) {
      checkpoint_bytes_into(last_good.bytes, s.text, run, out.absolute);
      last_good.step = w.steps();
    }
    if (opt.stop_after_steps > 0 && w.steps() >= opt.stop_after_steps) stop.store(true);
    if (g_stop.load()) stop.store(true);
    const auto now = Clock::now();
    if (seconds_between(last_checkpoint, now) >= scene.output.checkpoint_every_s) {
      // The last good state is this very state: its bytes are the
      // checkpoint's (no second buffer of the whole bed beside them).
      std::string e;
      if (last_good.keep ? write_checkpoint_bytes(out.checkpoint, last_good.bytes, e)
                         : save_checkpoint(out.checkpoint, s.text, run, e, out.absolute))
        resume_from = out.checkpoint;
      else
        output_failed(e);
      last_checkpoint = now;
    }
    if (!opt.quiet) progress.print_if_due(w, st, run, scene.penetration, now);
  };

  const RunStatus status = run.run(stop, hooks, error, opt.prepare_only ? Phase::penetrate : Phase::done);
  const RunEnding ending{s, out, run, stream, grains, seconds_between(wall0, Clock::now())};
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);

  if (!output_error.empty()) return finish_output_failed(ending, output_error, resume_from);
  if (status == RunStatus::interrupted) return finish_interrupted(ending);
  if (status == RunStatus::failed) return finish_failed(ending, error, last_good);
  if (opt.prepare_only) return finish_prepared(ending);
  return finish_done(ending);
}

}  // namespace malt::sim
