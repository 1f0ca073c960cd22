#include "cli/liggghts_runner.hpp"

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <system_error>
#include <thread>

#include <nlohmann/json.hpp>

#include "atomic_file.hpp"
#include "cli/child_process.hpp"
#include "liggghts/liggghts_resume.hpp"
#include "input_file.hpp"
#include "io/checkpoint.hpp"
#include "io/liggghts_result.hpp"
#include "io/live_stream.hpp"
#include "io/prepared_bed.hpp"
#include "io/run_log.hpp"
#include "io/run_messages.hpp"
#include "liggghts/deck_writer.hpp"
#include "liggghts/liggghts_log.hpp"
#include "output_directory.hpp"
#include "protocols/penetration_run.hpp"

namespace malt::sim {
namespace {

constexpr const char* kDeck = "in.penetration";
constexpr const char* kLog = "log.liggghts";
constexpr const char* kResumeLog = "log.resume";   // a resumed run's (the first run's log stays)
constexpr const char* kScene = "scene.toml";       // the scene, kept for --resume
constexpr const char* kScreen = "screen.txt";
constexpr const char* kForces = "force.dat";
// The progress line at most once per this wall time [s] (as our engine's).
constexpr double kProgressEverySeconds = 2.0;
// How long mpirun gets to take its ranks down after SIGTERM [s].
constexpr double kStopGraceSeconds = 10.0;

std::atomic<bool> g_stop{false};
extern "C" void on_liggghts_signal(int) { g_stop.store(true); }

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

void report(const std::string& message) { std::fprintf(stderr, "malt-sim: %s\n", message.c_str()); }

// Each substitute refused by its key, with what the deck would do instead.
bool substitutes_allowed(const std::vector<LiggghtsSubstitute>& subs, bool allowed) {
  if (subs.empty() || allowed) return true;
  for (const LiggghtsSubstitute& s : subs)
    std::fprintf(stderr, "malt-sim: %s%s: %s has no LIGGGHTS 3.8 model; the deck would use %s. Give "
                 "--allow-substitutes to run with it, or set %s = false\n", s.where.c_str(), s.key.c_str(),
                 s.paper.c_str(), s.substitute.c_str(), s.key.c_str());
  return false;
}

// The programs, each with the Debian package that has it.
bool find_programs(std::string& mpirun, std::string& liggghts) {
  mpirun = find_in_path("mpirun");
  liggghts = find_in_path("liggghts");
  if (mpirun.empty())
    report("mpirun is not in PATH: install Open MPI (Debian: apt-get install openmpi-bin)");
  if (liggghts.empty())
    report("liggghts is not in PATH: install LIGGGHTS 3.8 (Debian: apt-get install liggghts)");
  return !mpirun.empty() && !liggghts.empty();
}

// "liggghts (LIGGGHTS-PUBLIC 3.8.0, 2 MPI ranks; substitutes: effects.rolling=epsd2)": the
// header's engine field, so that every reader of run.lcm sees what ran.
std::string engine_label(const std::string& version, int ranks, const std::vector<LiggghtsSubstitute>& subs) {
  std::string label = "liggghts (" + (version.empty() ? std::string("version unknown") : version) + ", " +
                      std::to_string(ranks) + " MPI rank" + (ranks == 1 ? "" : "s");
  if (!subs.empty()) {
    label += "; substitutes:";
    for (std::size_t i = 0; i < subs.size(); ++i) label += (i ? ", " : " ") + subs[i].key + "=" + subs[i].model;
  }
  return label + ")";
}

/// The run's files and what it learned from LIGGGHTS while it ran.
struct Watch {
  const Scene& scene;
  PenetrationRun& run;
  LiveStream& stream;
  GrowingFile log;
  GrowingFile forces;
  LiggghtsLog seen;
  std::vector<Sample> pending;  ///< force samples waiting for the bed's measures (the header needs them)
  std::string error;            ///< a force file or log that cannot be read: the run stops
  long forces_line{0};
  long last_step{-1};  ///< of the last force sample: restart files before the newest complete one can go
};

// New log lines and force samples; samples are published once the bed is known.
void read_new_output(Watch& w) {
  std::vector<std::string> lines;
  std::string e;
  if (!w.log.new_lines(lines, e)) {
    if (w.error.empty()) w.error = e;
    return;
  }
  for (const std::string& l : lines) w.seen.feed(l);
  if (!w.forces.new_lines(lines, e)) {
    if (w.error.empty()) w.error = e;
    return;
  }
  for (const std::string& l : lines) {
    bool is_sample = false;
    LiggghtsForce f;
    if (!parse_liggghts_force_line(l, w.forces.path(), ++w.forces_line, is_sample, f, e)) {
      if (w.error.empty()) w.error = e;
      return;
    }
    if (is_sample) w.pending.push_back(liggghts_sample(w.scene, f));
    if (is_sample) w.last_step = f.step;
  }
  if (!w.seen.bed_measured) return;
  RunState& st = w.run.state();
  set_liggghts_bed(st, w.seen.packing, w.seen.surface);
  for (const Sample& s : w.pending) {
    st.samples.push_back(s);
    w.stream.sample(w.run, st.samples.back());
  }
  w.pending.clear();
}

/// The progress line: LIGGGHTS's phase and step, its speed and, while
/// penetrating, the depth and an ETA from the deck's step count.
class Progress {
 public:
  explicit Progress(const LiggghtsDeckPlan& plan, const Scene& scene) : plan_(plan), scene_(scene) {}
  void print_if_due(const Watch& w) {
    if (seconds_since(last_) < kProgressEverySeconds) return;
    const double dt = seconds_since(last_);
    last_ = Clock::now();
    const LiggghtsLog& s = w.seen;
    if (s.step < 0) return;
    if (s.phase != phase_) {  // penetrate counts steps from 0: a new phase starts the speed again
      phase_ = s.phase;
      step_ = s.step;
      return;
    }
    const double rate = s.step > step_ ? static_cast<double>(s.step - step_) / dt : rate_;
    step_ = s.step;
    rate_ = rate;
    char eta[96] = "";
    if (phase_ == "penetrate" && rate > 0) {
      const double depth = w.run.state().samples.empty() ? -scene_.penetration.start_gap
                                                           : w.run.state().samples.back().depth;
      std::snprintf(eta, sizeof eta, ", depth %.2f/%.2f mm, ETA %.0f s", depth * 1e3,
                    scene_.penetration.target_depth * 1e3,
                    static_cast<double>(plan_.penetration_steps - s.step) / rate);
    }
    std::fprintf(stderr, "[%s] liggghts step %ld, %ld grains, %.0f steps/s%s\n", phase_.c_str(), s.step, s.atoms,
                 rate, eta);
  }

 private:
  const LiggghtsDeckPlan& plan_;
  const Scene& scene_;
  Clock::time_point last_{Clock::now()};
  std::string phase_;
  long step_{0};
  double rate_{0};
};

// run.json: what ran, with which substitutes, and how it ended.
bool write_run_json(const std::string& dir, const std::vector<std::string>& argv, const LiggghtsRunOptions& lo,
                    const std::vector<LiggghtsSubstitute>& subs, const std::string& bed, long resumed_step,
                    const Watch& w,
                    const std::string& status,
                    const std::string& message, double wall, std::string& error) {
  nlohmann::json j;
  j["engine"] = "liggghts";
  j["version"] = w.seen.version;
  j["ranks"] = lo.ranks;
  j["hostfile"] = lo.hostfile;
  j["command"] = argv;
  j["deck"] = dir + "/" + kDeck;
  j["bed"] = bed;  // "": LIGGGHTS rained and settled its own
  if (resumed_step >= 0) j["resumed_from_step"] = resumed_step;  // this process began at restart.STEP
  j["substitutes"] = nlohmann::json::array();
  for (const LiggghtsSubstitute& s : subs)
    j["substitutes"].push_back({{"key", s.key}, {"paper", s.paper}, {"model", s.model}, {"substitute", s.substitute}});
  j["status"] = status;
  j["message"] = message;
  j["samples"] = w.run.state().samples.size();
  j["grains"] = w.seen.atoms;
  j["packing_fraction"] = w.seen.bed_measured ? nlohmann::json(w.seen.packing) : nlohmann::json();
  j["surface_height_m"] = w.seen.bed_measured ? nlohmann::json(w.seen.surface) : nlohmann::json();
  j["wall_time_s"] = wall;
  return write_file_atomically(dir + "/run.json", j.dump(2) + "\n", error);
}

// What LIGGGHTS said when it failed: its ERROR lines, else the end of its screen output.
void show_failure(const Watch& w, const std::string& dir) {
  if (!w.seen.errors.empty()) {
    for (const std::string& e : w.seen.errors) std::fprintf(stderr, "  %s\n", e.c_str());
  } else {
    GrowingFile screen(dir + "/" + kScreen);
    std::vector<std::string> lines;
    std::string e;
    screen.new_lines(lines, e);
    const std::size_t from = lines.size() > 20 ? lines.size() - 20 : 0;
    std::fprintf(stderr, "  (no ERROR line in %s/%s; the end of %s/%s:)\n", dir.c_str(), kLog, dir.c_str(), kScreen);
    for (std::size_t i = from; i < lines.size(); ++i) std::fprintf(stderr, "  %s\n", lines[i].c_str());
  }
  std::fprintf(stderr, "  deck: %s/%s, log: %s/%s\n", dir.c_str(), kDeck, dir.c_str(), kLog);
}

// --resume PATH: the run folder (PATH itself, or the folder of a file in it).
std::string resumed_folder(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) return path;
  const std::string parent = std::filesystem::path(path).parent_path().string();
  return parent.empty() ? "." : parent;
}

// Before a resumed run starts: the newest complete restart file, the bed's
// measures from the first run's log, force.dat cut back to that restart.
bool prepare_resume(const std::string& dir, const std::string& forces, long& step, LiggghtsLog& first,
                    std::string& error) {
  step = resumable_restart_step(dir, forces, error);
  if (step < 0) return false;
  std::string text;
  if (!read_input_file(dir + "/" + kLog, "LIGGGHTS log", InputKind::regular_file, text, error)) return false;
  std::size_t at = 0;
  while (at < text.size()) {
    std::size_t end = text.find('\n', at);
    if (end == std::string::npos) end = text.size();
    first.feed(text.substr(at, end - at));
    at = end + 1;
  }
  if (!first.bed_measured) {
    error = dir + "/" + kLog + ": no \"MALT bed: psi = ..., surface = ... m\" line: the first run never reached "
            "the penetration; run the scene again from its start";
    return false;
  }
  return keep_forces_up_to(forces, step, error);
}

}  // namespace

ExitCode run_liggghts(const RunnerOptions& opt, const LiggghtsRunOptions& lo) {
  const bool resuming = !opt.resume_path.empty();
  if (opt.prepare_only) {
    report("--engine liggghts has no prepare: malt-sim prepare makes a bed for it (--bed)");
    return ExitCode::bad_input;
  }
  if (opt.out_given && opt.out_dir.empty()) {
    report("--out: an empty output directory name (\".\" is the working directory)");
    return ExitCode::bad_input;
  }
  if (lo.ranks < 1) {
    report("--ranks must be at least 1");
    return ExitCode::bad_input;
  }
  std::error_code ec;
  if (!lo.hostfile.empty() && !std::filesystem::is_regular_file(lo.hostfile, ec)) {
    report("--hostfile " + lo.hostfile + ": no such file");
    return ExitCode::bad_input;
  }
  // Resumed: the folder's own copy of the scene, and the folder itself.
  const std::string resume_dir = resuming ? resumed_folder(opt.resume_path) : "";
  if (resuming && !opt.bed_path.empty()) {
    report("--bed with --resume: the restart file holds the grains");
    return ExitCode::bad_input;
  }
  if (resuming && opt.out_given && !std::filesystem::equivalent(opt.out_dir, resume_dir, ec)) {
    report("--resume " + opt.resume_path + " writes into its run's folder " + resume_dir +
           "; --out cannot move a LIGGGHTS run");
    return ExitCode::bad_input;
  }
  const std::string scene_path = resuming ? resume_dir + "/" + kScene : opt.scene_path;
  Scene scene;
  std::string scene_text, error;
  if (!read_scene_text(scene_path, scene_text, error) || !parse_scene(scene_text, scene_path, scene, error)) {
    report(error + (resuming ? " (the scene a LIGGGHTS run keeps in its folder for --resume)" : ""));
    return ExitCode::bad_input;
  }
  if (scene.repose.present) {
    report(scene_path + ": has a [repose] section: it is a sand pile, which the LIGGGHTS engine does not run");
    return ExitCode::bad_input;
  }
  if (resuming)
    scene.output.directory = resume_dir;
  else if (opt.out_given)
    scene.output.directory = opt.out_dir;
  if (!opt.lcm_url.empty()) scene.output.lcm_url = opt.lcm_url;
  const std::vector<LiggghtsSubstitute> subs = liggghts_substitutes(scene);
  if (!substitutes_allowed(subs, lo.allow_substitutes)) return ExitCode::bad_input;
  std::string mpirun, liggghts;
  if (!find_programs(mpirun, liggghts)) return ExitCode::failed;

  OutputDirectory directory;  // created and locked before anything is written into it; held to the end
  if (!directory.open(scene.output.directory, "malt-sim run --engine liggghts", error)) {
    report(error);
    return directory.in_use() ? ExitCode::in_use : ExitCode::failed;
  }
  const std::string dir = directory.path();
  std::filesystem::remove(directory.file("run.json"), ec);  // written last: a run.json says the run ended
  std::filesystem::remove(directory.file(kResumeLog), ec);
  long resumed_step = -1;
  LiggghtsLog first_run;
  LiggghtsDeckPlan plan;
  std::unique_ptr<PenetrationRun> bed_run;
  if (resuming) {
    if (!prepare_resume(dir, directory.file(kForces), resumed_step, first_run, error)) {
      report(error);
      return ExitCode::failed;
    }
    plan = liggghts_deck_plan(scene);
  } else {
    // An earlier run's output in the folder would be read as this run's.
    for (const char* name : {kLog, kScreen, kForces, "bed.data", "bed_as_read.txt"})
      std::filesystem::remove(directory.file(name), ec);
    for (long step : liggghts_restart_steps(dir))
      std::filesystem::remove(directory.file("restart." + std::to_string(step)), ec);
    // --bed: our prepared bed, checked against the scene as for our engine, becomes bed.data.
    LiggghtsBed bed;
    if (!opt.bed_path.empty()) {
      std::string bytes;
      bed_run = std::make_unique<PenetrationRun>(scene);
      if (!read_checkpoint_file(opt.bed_path, bytes, error) ||
          !open_prepared_bed(bytes, opt.bed_path, scene, *bed_run, error)) {
        report("bed " + opt.bed_path + " cannot be used for " + scene.name + ": " + error);
        return ExitCode::bad_input;
      }
      bed = {&bed_run->world().particles(), bed_run->state().bed.packing_fraction,
             bed_run->state().bed.surface_height};
    }
    if (!write_liggghts_deck(scene, dir, plan, error, bed_run ? &bed : nullptr)) {
      report(error);
      return ExitCode::bad_input;
    }
    // The scene as given, for --resume (a study's run folder holds it already).
    const bool same = std::filesystem::equivalent(scene_path, directory.file(kScene), ec);
    if (!same && !write_file_atomically(directory.file(kScene), scene_text, error)) {
      report(error);
      return ExitCode::failed;
    }
  }
  LiveStream stream;
  if (!stream.open(scene.output.lcm_url, engine_label("", lo.ranks, subs))) {
    report("cannot open LCM URL '" + scene.output.lcm_url + "'");
    return ExitCode::bad_input;
  }

  std::vector<std::string> argv{mpirun, "-np", std::to_string(lo.ranks)};
  if (!lo.hostfile.empty()) {
    argv.push_back("--hostfile");
    argv.push_back(std::filesystem::absolute(lo.hostfile, ec).string());
  }
  for (const std::string& a : lo.mpirun_args) argv.push_back(a);
  argv.push_back(liggghts);
  // Not -screen none: LIGGGHTS 3.8's insertion writes to the screen unchecked
  // and crashes without one; the screen goes to screen.txt.
  if (resuming) {
    char measures[64];
    for (const char* a : {"-in", kLiggghtsResumeDeck, "-log", kResumeLog, "-echo", "none"}) argv.push_back(a);
    argv.insert(argv.end(), {"-var", "restart_file", "restart." + std::to_string(resumed_step)});
    std::snprintf(measures, sizeof measures, "%.17g", first_run.packing);
    argv.insert(argv.end(), {"-var", "psi0", measures});
    std::snprintf(measures, sizeof measures, "%.17g", first_run.surface);
    argv.insert(argv.end(), {"-var", "zsurf0", measures});
  } else {
    for (const char* a : {"-in", kDeck, "-log", kLog, "-echo", "none"}) argv.push_back(a);
  }
  if (!opt.quiet) {
    std::string line;
    for (const std::string& a : argv) line += " " + a;
    std::fprintf(stderr, "malt-sim: %s: running in %s:%s\n", scene.name.c_str(), dir.c_str(), line.c_str());
  }

  PenetrationRun run(scene);  // no grains: a carrier for the header and the samples
  Watch w{scene, run, stream, GrowingFile(directory.file(resuming ? kResumeLog : kLog)), GrowingFile(directory.file(kForces)), {}, {},
          {}, 0};
  g_stop.store(false);
  std::signal(SIGINT, on_liggghts_signal);
  std::signal(SIGTERM, on_liggghts_signal);
  const auto wall0 = Clock::now();
  ChildProcess child;
  if (!child.start(argv, dir, directory.file(kScreen), error)) {
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    report("cannot start mpirun: " + error);
    return ExitCode::failed;
  }
  Progress progress(plan, scene);
  bool interrupted = false;
  while (!child.ended()) {
    if (g_stop.load() || !w.error.empty()) {
      interrupted = g_stop.load();
      child.stop(kStopGraceSeconds);
      break;
    }
    const long last_step = w.last_step;
    read_new_output(w);
    if (w.last_step != last_step) remove_stale_restarts(dir, w.last_step);
    stream.set_engine(engine_label(w.seen.version, lo.ranks, subs));
    if (!opt.quiet) progress.print_if_due(w);
    std::this_thread::sleep_for(std::chrono::duration<double>(lo.poll_s));
  }
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  read_new_output(w);  // what it wrote before it ended
  remove_stale_restarts(dir, w.last_step);
  if (!w.seen.bed_measured && !w.pending.empty() && w.error.empty())
    w.error = dir + "/" + kLog + ": force samples but no \"MALT bed: psi = ..., surface = ... m\" line";
  const std::string engine = engine_label(w.seen.version, lo.ranks, subs);
  stream.set_engine(engine);
  const double wall = seconds_since(wall0);
  run.state().phase = Phase::done;

  int status = run_end_status::complete;
  std::string state = "complete", message;
  ExitCode rc = ExitCode::done;
  if (interrupted) {
    status = run_end_status::interrupted;
    state = "interrupted";
    message = "interrupted: LIGGGHTS stopped (" + child.status() + "); resume with malt-sim run --engine liggghts "
              "--resume " + dir;
    rc = ExitCode::interrupted;
  } else if (!w.error.empty()) {
    status = run_end_status::failed;
    state = "failed";
    message = w.error;
    rc = ExitCode::failed;
  } else if (!child.succeeded() || !w.seen.errors.empty()) {
    status = run_end_status::failed;
    state = "failed";
    message = "LIGGGHTS failed (mpirun " + child.status() + ")" +
              (w.seen.errors.empty() ? "" : ": " + w.seen.errors.front());
    rc = ExitCode::failed;
  } else if (const std::string short_of = liggghts_shortfall(scene, run.state().samples); !short_of.empty()) {
    status = run_end_status::failed;
    state = "incomplete";
    message = short_of;
    rc = ExitCode::failed;
  }
  if (!write_results(run, dir, status, wall, message, error, engine) ||
      !write_run_json(dir, argv, lo, subs, opt.bed_path, resumed_step, w, state, message, wall, error)) {
    report(error);
    return ExitCode::failed;
  }
  stream.end(run, status, wall, message);
  const RunState& st = run.state();
  if (rc == ExitCode::done) {
    std::printf("run %s on %s: %ld grains, packing %.3f, surface at %.2f mm, %zu samples to %.1f mm in %.1f s "
                "wall\nwrote %s/run.lcm and %s/samples.csv\n", run_id_of(scene).c_str(), engine.c_str(),
                w.seen.atoms, st.bed.packing_fraction, st.bed.surface_height * 1e3, st.samples.size(),
                scene.penetration.target_depth * 1e3, wall, dir.c_str(), dir.c_str());
  } else if (rc == ExitCode::interrupted) {
    report(message + "; wrote " + dir + "/run.lcm (marked interrupted)");
  } else {
    report(message);
    if (state == "failed") show_failure(w, dir);
    std::fprintf(stderr, "  wrote %s/run.lcm (marked %s, not complete)\n", dir.c_str(), state.c_str());
  }
  return rc;
}

}  // namespace malt::sim
