#include "cli/study_runner.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <set>
#include <thread>

#include <nlohmann/json.hpp>

#include "atomic_file.hpp"
#include "channels.hpp"
#include "cli/child_process.hpp"
#include "cli/run_folder.hpp"
#include "cli/study_batch.hpp"
#include "liggghts/liggghts_resume.hpp"
#include "input_file.hpp"
#include "lcmlog/event_log.hpp"
#include "malt_rt/dem_run_header_t.hpp"
#include "output_directory.hpp"
#include "study/study_file.hpp"
#include "study/study_log.hpp"
#include "study/study_plan.hpp"

namespace malt::sim {
namespace {

/// φ of each type the study runs, as its runs carry it.
nlohmann::json repose_angles_used(const StudySpec& spec) {
  nlohmann::json j = nlohmann::json::object();
  for (char type : spec.types) j[std::string(1, type)] = repose_angle_deg(spec, type);
  return j;
}

// The cost printed before anything runs: ns per particle-step per core with
// all five effects on this 2-core AMD EPYC VM (docs/sim-performance.md,
// "After the redesign": 333 ns). The ETA replaces it by the rate measured
// once a task has finished. LIGGGHTS conditions are costed at the same
// figure per particle-step (per rank): no LIGGGHTS speed of these scenes is
// measured well enough to give them their own, and the measured rate takes
// over once one has finished anyway.
constexpr double kNsPerParticleStep = 333.0;
constexpr double kProgressEverySeconds = 2.0;
constexpr auto kPollInterval = std::chrono::milliseconds(100);

volatile std::sig_atomic_t g_stop = 0;
extern "C" void on_study_signal(int) { g_stop = 1; }

using Clock = std::chrono::steady_clock;

void report(const std::string& m) { std::fprintf(stderr, "malt-sim study: %s\n", m.c_str()); }

enum class TaskState { pending, running, done, failed, interrupted };

const char* state_name(TaskState s) {
  switch (s) {
    case TaskState::pending: return "not started";
    case TaskState::running: return "running";
    case TaskState::done: return "complete";
    case TaskState::failed: return "failed";
    case TaskState::interrupted: return "interrupted";
  }
  return "?";
}

/// A bed to prepare or a condition to run: one child process at a time.
struct Task {
  bool is_bed{false};
  bool liggghts{false};  ///< a condition sent to LIGGGHTS (run --engine liggghts)
  std::size_t index{0};  ///< into plan.beds or plan.runs
  std::string dir;
  TaskState state{TaskState::pending};
  bool finished_before{false};  ///< complete when this invocation started
  std::string why;              ///< of a failure
  pid_t pid{-1};
  Clock::time_point started;
  double cost{0};               ///< estimated particle-steps
};

std::string log_of(const Task& t) { return t.dir + "/log.txt"; }

const char* engine_name(bool liggghts) { return liggghts ? "liggghts" : "malt-sim"; }

/// The child's command line: this binary, one `prepare` or `run`.
std::vector<std::string> child_arguments(const Task& t, const StudyPlan& plan, const std::vector<Task>& beds,
                                         const StudyOptions& opt, bool stop_this_one, int threads) {
  std::vector<std::string> a = {"malt-sim"};
  if (t.liggghts) {
    // From its newest complete restart file if an interrupted LIGGGHTS run
    // left one, else from the scene on the bed; never --stop-after-steps (a
    // checkpoint.bin left by an earlier run on our engine is not its own).
    std::string none;
    if (resumable_restart_step(t.dir, t.dir + "/force.dat", none) >= 0)
      a.insert(a.end(), {"run", "--resume", t.dir, "--ranks", std::to_string(opt.ranks)});
    else
      a.insert(a.end(), {"run", t.dir + "/scene.toml", "--bed", beds[plan.runs[t.index].bed].dir + "/bed.bin",
                         "--ranks", std::to_string(opt.ranks), "--out", t.dir});
    const std::vector<std::string> rest = liggghts_run_arguments(opt);
    a.insert(a.end(), rest.begin(), rest.end());
    a.push_back("--quiet");
    return a;
  }
  if (t.is_bed) {
    a.insert(a.end(), {"prepare", t.dir + "/scene.toml"});
  } else {
    const std::string resume = checkpoint_to_resume(t.dir);
    if (!resume.empty()) {
      a.insert(a.end(), {"run", "--resume", resume});
    } else {
      a.insert(a.end(), {"run", t.dir + "/scene.toml", "--bed", beds[plan.runs[t.index].bed].dir + "/bed.bin"});
      if (stop_this_one) a.insert(a.end(), {"--stop-after-steps", std::to_string(opt.stop_one_after_steps)});
    }
    if (!opt.lcm_url.empty()) a.insert(a.end(), {"--lcm-url", opt.lcm_url});
  }
  a.insert(a.end(), {"--out", t.dir, "--quiet", "--threads", std::to_string(threads)});
  return a;
}

/// Starts the child with its output appended to DIR/log.txt (a live log of
/// each attempt, kept across resumes, so not an atomic file).
bool launch(Task& t, const std::vector<std::string>& args, std::string& error) {
  std::vector<char*> argv;
  for (const std::string& s : args) argv.push_back(const_cast<char*>(s.c_str()));
  argv.push_back(nullptr);
  const std::string log = log_of(t);
  const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) {
    error = log + ": cannot open: " + std::strerror(errno);
    return false;
  }
  const pid_t pid = ::fork();
  if (pid < 0) {
    error = std::string("fork: ") + std::strerror(errno);
    ::close(fd);
    return false;
  }
  if (pid == 0) {
    ::dup2(fd, 1);
    ::dup2(fd, 2);
    ::execv("/proc/self/exe", argv.data());
    std::fprintf(stderr, "malt-sim study: exec /proc/self/exe: %s\n", std::strerror(errno));
    ::_exit(127);
  }
  ::close(fd);
  t.pid = pid;
  t.state = TaskState::running;
  t.started = Clock::now();
  return true;
}

/// The step count of a finished run, from the summary line malt-sim run
/// prints last ("... 12345 steps in 6.7 s wall"); -1 if none.
long steps_from_log(const std::string& log) {
  std::string text, error;
  if (!read_input_file(log, "log", InputKind::regular_file, text, error)) return -1;
  const std::size_t at = text.rfind(" steps in ");
  if (at == std::string::npos) return -1;
  std::size_t from = at;
  while (from > 0 && std::isdigit(static_cast<unsigned char>(text[from - 1]))) --from;
  return from == at ? -1 : std::stol(text.substr(from, at - from));
}

/// "liggghts" or "malt-sim": the first word of the engine a finished run's
/// header names (a complete run is skipped whatever ran it, so the options
/// of this invocation need not say), or `assigned` if the log has none.
std::string engine_that_ran(const std::string& run_lcm, const std::string& assigned) {
  lcmlog::EventLogReader log;
  if (!log.open(run_lcm)) return assigned;
  lcmlog::Event e;
  while (log.next(e)) {
    if (e.channel != channels::dem_header) continue;
    malt_rt::dem_run_header_t h;
    if (h.decode(e.data.data(), 0, static_cast<int>(e.data.size())) < 0) break;
    return h.engine.rfind("liggghts", 0) == 0 ? "liggghts" : "malt-sim";
  }
  return assigned;
}

std::string fmt_seconds(double s) {
  char buf[32];
  if (s < 120) {
    std::snprintf(buf, sizeof buf, "%.0f s", s);
  } else if (s < 7200) {
    std::snprintf(buf, sizeof buf, "%.1f min", s / 60);
  } else {
    std::snprintf(buf, sizeof buf, "%.1f h", s / 3600);
  }
  return buf;
}

struct Study {
  const StudyOptions& opt;
  StudySpec spec;
  StudyPlan plan;
  std::string out;
  std::vector<Task> beds, runs;
  int jobs{1};
  bool stop_used{false};

  std::vector<Task*> all() {
    std::vector<Task*> v;
    for (Task& t : beds) v.push_back(&t);
    for (Task& t : runs) v.push_back(&t);
    return v;
  }

  /// A task whose inputs are ready: a bed, or a run whose bed is prepared.
  Task* next_ready() {
    for (Task& t : beds)
      if (t.state == TaskState::pending) return &t;
    for (Task& t : runs)
      if (t.state == TaskState::pending && beds[plan.runs[t.index].bed].state == TaskState::done) return &t;
    return nullptr;
  }

  void on_exit(Task& t, int status) {
    t.pid = -1;
    if (WIFEXITED(status) && WEXITSTATUS(status) == static_cast<int>(ExitCode::interrupted)) {
      t.state = TaskState::interrupted;
      return;
    }
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
      std::error_code ec;
      const bool ok = t.is_bed ? std::filesystem::is_regular_file(t.dir + "/bed.bin", ec)
                               : read_run_outcome(t.dir + "/run.lcm").status == 0;
      t.state = ok ? TaskState::done : TaskState::failed;
      if (!ok) t.why = "exited 0 without its result";
    } else {
      t.state = TaskState::failed;
      t.why = WIFEXITED(status) ? "exit status " + std::to_string(WEXITSTATUS(status))
                                : "killed by signal " + std::to_string(WTERMSIG(status));
    }
    if (t.state == TaskState::failed) {
      report((t.is_bed ? "bed " : "condition ") + std::string(t.is_bed ? plan.beds[t.index].label
                                                                        : plan.runs[t.index].label) +
             " failed (" + t.why + "); its log: " + log_of(t));
      if (t.is_bed)
        for (Task& r : runs)
          if (r.state == TaskState::pending && plan.runs[r.index].bed == t.index) {
            r.state = TaskState::failed;
            r.why = "its bed " + plan.beds[t.index].label + " failed (" + log_of(t) + ")";
          }
    }
  }

  void progress(Clock::time_point start, double done_cost) {
    int beds_done = 0, runs_done = 0, running = 0, failed = 0, interrupted = 0;
    double left = 0;
    for (Task* t : all()) {
      if (t->state == TaskState::done) (t->is_bed ? beds_done : runs_done)++;
      if (t->state == TaskState::running) ++running;
      if (t->state == TaskState::failed) ++failed;
      if (t->state == TaskState::interrupted) ++interrupted;
      if (t->state == TaskState::pending || t->state == TaskState::running) left += t->cost;
    }
    const double wall = std::chrono::duration<double>(Clock::now() - start).count();
    const double rate = done_cost > 0 && wall > 0 ? done_cost / wall
                                                  : jobs * 1e9 / (kNsPerParticleStep * opt.threads_per_job);
    std::fprintf(stderr,
                 "[study] beds %d/%zu, conditions %d/%zu done, %d running, %d failed%s; %.3g particle-steps/s "
                 "(%s); ETA %s\n",
                 beds_done, beds.size(), runs_done, runs.size(), running, failed,
                 interrupted ? (", " + std::to_string(interrupted) + " interrupted").c_str() : "", rate,
                 done_cost > 0 ? "measured" : "estimated", fmt_seconds(left / rate).c_str());
  }

  /// Runs every pending task, `jobs` at a time; returns when all ended or,
  /// after a signal, when every child has checkpointed and exited.
  bool run_all() {
    struct sigaction sa{};
    sa.sa_handler = on_study_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);
    const auto start = Clock::now();
    auto last_print = start;
    double done_cost = 0;
    bool forwarded = false, ok = true;
    for (;;) {
      if (g_stop && !forwarded) {
        for (Task* t : all())
          if (t->pid > 0) ::kill(t->pid, SIGTERM);
        forwarded = true;
        if (!opt.quiet) report("interrupted: the running conditions are checkpointing");
      }
      std::size_t running = 0;
      for (Task* t : all()) running += t->pid > 0 ? 1 : 0;
      while (!g_stop && running < static_cast<std::size_t>(jobs)) {
        Task* t = next_ready();
        if (t == nullptr) break;
        const bool stop_this = !t->is_bed && !t->liggghts && opt.stop_one_after_steps > 0 && !stop_used &&
                               checkpoint_to_resume(t->dir).empty();
        stop_used = stop_used || stop_this;
        // A bed that is the only task left to start and the only one running
        // gets every job's threads: its conditions wait for it, and the
        // result is the same bits on any thread count (docs/simulator.md).
        // Never while another child runs: spinning OpenMP threads of two
        // processes on the same cores slow both far more than twice.
        std::size_t beds_left = 0;
        for (const Task& b : beds) beds_left += b.state == TaskState::pending ? 1 : 0;
        const int threads = t->is_bed && running == 0 && beds_left == 1 ? opt.threads_per_job * jobs
                                                                          : opt.threads_per_job;
        std::string error;
        if (!launch(*t, child_arguments(*t, plan, beds, opt, stop_this, threads), error)) {
          report(error);
          t->state = TaskState::failed;
          t->why = error;
          ok = false;
          continue;
        }
        ++running;
      }
      if (running == 0) break;
      int status = 0;
      const pid_t pid = ::waitpid(-1, &status, WNOHANG);
      if (pid > 0) {
        for (Task* t : all())
          if (t->pid == pid) {
            on_exit(*t, status);
            if (t->state == TaskState::done) done_cost += t->cost;
          }
        continue;
      }
      std::this_thread::sleep_for(kPollInterval);
      if (!opt.quiet && std::chrono::duration<double>(Clock::now() - last_print).count() >= kProgressEverySeconds) {
        last_print = Clock::now();
        progress(start, done_cost);
      }
    }
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    return ok;
  }

  bool write_results(std::string& error) {
    nlohmann::json conditions = nlohmann::json::array(), bed_list = nlohmann::json::array();
    std::string csv = "condition,seed,status,run_dir,wall_s,steps,particles,failure_mode,log,engine\n";
    std::vector<std::string> logs;
    for (const Task& t : beds) {
      const PlannedBed& b = plan.beds[t.index];
      bed_list.push_back({{"bed", b.label}, {"status", state_name(t.state)}, {"dir", t.dir}, {"log", log_of(t)},
                          {"box_m", b.box}, {"height_m", b.height}, {"particles", b.particles}});
    }
    const char* mode = spec.measured_failure_mode ? "measured" : "table7";
    for (const Task& t : runs) {
      const PlannedRun& r = plan.runs[t.index];
      const RunOutcome o = read_run_outcome(t.dir + "/run.lcm");
      const bool complete = t.state == TaskState::done;
      if (complete) logs.push_back(t.dir + "/run.lcm");
      const long steps = complete ? steps_from_log(log_of(t)) : -1;
      const long particles = o.particles > 0 ? o.particles : plan.beds[r.bed].particles;
      const std::string engine = complete ? engine_that_ran(t.dir + "/run.lcm", engine_name(t.liggghts))
                                          : engine_name(t.liggghts);
      nlohmann::json j = {{"condition", r.label},
                          {"type", std::string(1, r.condition.type)},
                          {"cohesion", r.condition.cohesive ? "cohesive" : "dry"},
                          {"shape", describe(r.condition.shape).name},
                          {"theta_deg", r.condition.theta_deg},
                          {"mu_og", r.condition.mu_og},
                          {"seed", r.condition.seed},
                          {"bed", plan.beds[r.bed].label},
                          {"status", state_name(t.state)},
                          {"engine", engine},
                          {"run_dir", t.dir},
                          {"log", log_of(t)},
                          {"failure_mode", mode},
                          {"tip_height_m", r.tip_height},
                          {"target_depth_m", r.target_depth},
                          {"particles", particles}};
      if (!t.why.empty()) j["why"] = t.why;
      if (o.found) j["wall_s"] = o.wall_time;
      if (steps >= 0) j["steps"] = steps;
      conditions.push_back(j);
      char row[1024];
      std::snprintf(row, sizeof row, "%s,%u,%s,%s,%s,%s,%ld,%s,%s,%s\n", r.label.c_str(), r.condition.seed,
                    state_name(t.state), t.dir.c_str(), o.found ? std::to_string(o.wall_time).c_str() : "",
                    steps >= 0 ? std::to_string(steps).c_str() : "", particles, mode, log_of(t).c_str(),
                    engine.c_str());
      csv += row;
    }
    const nlohmann::json study = {{"study", spec.name},
                                  {"source", spec.source},
                                  {"failure_mode", mode},
                                  {"scale",
                                   {{"intruder_scale", spec.scale.intruder_scale},
                                    {"diameter_scale", spec.scale.diameter_scale},
                                    {"box_over_width", spec.scale.box_over_width},
                                    {"floor_over_width", spec.scale.floor_over_width},
                                    {"burial_margin", spec.scale.burial_margin},
                                    {"packing", spec.scale.packing}}},
                                  {"repose_angles_deg", repose_angles_used(spec)},
                                  {"log", out + "/study.lcm"},
                                  {"runs_in_log", logs.size()},
                                  {"beds", bed_list},
                                  {"conditions", conditions}};
    return merge_run_logs(logs, out + "/study.lcm", error) &&
           write_file_atomically(out + "/study.json", study.dump(2) + "\n", error) &&
           write_file_atomically(out + "/conditions.csv", csv, error);
  }
};

std::string directory_of(const std::string& path) {
  const std::filesystem::path p(path);
  return p.has_parent_path() ? p.parent_path().string() : ".";
}

/// The study, its selection and its plan; false (bad input) with a message.
bool load_plan(const StudyOptions& opt, StudySpec& spec, StudyPlan& plan, std::string& error) {
  if (!load_study(opt.study_path, spec, error)) return false;
  for (const std::string& s : opt.selects)
    if (!add_selection(s, spec.select, error)) return false;
  std::vector<StudyCondition> conditions;
  if (!select_conditions(spec, conditions, error)) return false;
  std::string base_text, base_source = "(default scene)";
  if (!spec.base_scene.empty()) {
    base_source = std::filesystem::path(spec.base_scene).is_absolute()
                      ? spec.base_scene
                      : directory_of(opt.study_path) + "/" + spec.base_scene;
    if (!read_scene_text(base_source, base_text, error)) {
      error = spec.source + ": study.base_scene: " + error;
      return false;
    }
  }
  return plan_study(spec, conditions, base_text, base_source, plan, error);
}

/// Whether these options send any condition to LIGGGHTS (--batch writes
/// LIGGGHTS jobs, so it does unless told otherwise).
bool wants_liggghts(const StudyOptions& opt) {
  return opt.engine == "liggghts" || !opt.liggghts_selects.empty() || (opt.engine.empty() && !opt.batch.empty());
}

/// Options that contradict each other or are out of range; "" when none.
std::string option_error(const StudyOptions& opt) {
  if (opt.threads_per_job < 1 || opt.jobs < 0 || opt.stop_one_after_steps < 0)
    return "--jobs must be >= 0 (0: one per core), --threads-per-job >= 1";
  if (!opt.engine.empty() && opt.engine != "malt-sim" && opt.engine != "liggghts")
    return "--engine must be malt-sim or liggghts (got " + opt.engine + ")";
  if (opt.engine == "malt-sim" && !opt.liggghts_selects.empty())
    return "--liggghts-select sends conditions to LIGGGHTS: not with --engine malt-sim";
  if (!opt.batch.empty() && opt.engine == "malt-sim")
    return "--batch writes LIGGGHTS jobs: not with --engine malt-sim (for our engine on a cluster node, run "
           "malt-sim study itself in one job)";
  if (!wants_liggghts(opt) && (opt.ranks != 1 || !opt.hostfile.empty() || !opt.mpirun_args.empty() ||
                               opt.allow_substitutes))
    return "--ranks, --hostfile, --mpirun-arg and --allow-substitutes are for conditions sent to LIGGGHTS "
           "(--engine liggghts, --liggghts-select or --batch)";
  if (opt.ranks < 1) return "--ranks must be at least 1";
  std::error_code ec;
  if (!opt.hostfile.empty() && !std::filesystem::is_regular_file(opt.hostfile, ec))
    return "--hostfile " + opt.hostfile + ": no such file";
  if (opt.batch.empty() && (opt.cpus_per_bed != 1 || !opt.time_limit.empty() || !opt.partition.empty()))
    return "--cpus-per-bed, --time-limit and --partition are for --batch";
  return opt.batch.empty() ? "" : batch_option_error(opt);
}

/// add_selection for one --liggghts-select: the same keys, values and
/// checks, with its messages and the selection's `where` naming the option
/// the user gave rather than --select.
bool add_liggghts_selection(const std::string& option, StudySelection& select, std::string& error) {
  if (!add_selection(option, select, error)) {
    if (error.rfind("--select ", 0) == 0) error = "--liggghts-" + error.substr(2);
    return false;
  }
  select.where[option.substr(0, option.find('='))] = "--liggghts-select " + option;
  return true;
}

/// Which of plan.runs go to LIGGGHTS: all of them with --engine liggghts
/// (or --batch) and no --liggghts-select; with --liggghts-select, those
/// that the study's own matching keeps once the --liggghts-select options
/// are added to its selection (a copy of the study, compared by label).
/// A --liggghts-select that keeps none of the study's conditions, alone or
/// with the others, is an error naming it.
bool choose_engines(const StudyOptions& opt, const StudySpec& spec, const StudyPlan& plan,
                    std::vector<bool>& on_liggghts, std::string& error) {
  on_liggghts.assign(plan.runs.size(), wants_liggghts(opt));
  if (opt.liggghts_selects.empty()) return true;
  const auto mark = [&](const std::vector<std::string>& selects, std::vector<bool>& kept) {
    StudySpec copy = spec;
    for (const std::string& s : selects)
      if (!add_liggghts_selection(s, copy.select, error)) return false;
    std::vector<StudyCondition> conditions;
    std::string none;  // an empty result is reported below, against the study's selection
    std::set<std::string> labels;
    if (select_conditions(copy, conditions, none))
      for (const StudyCondition& c : conditions) labels.insert(condition_label(c));
    bool any = false;
    kept.assign(plan.runs.size(), false);
    for (std::size_t i = 0; i < plan.runs.size(); ++i) {
      kept[i] = labels.count(plan.runs[i].label) > 0;
      any = any || kept[i];
    }
    if (!any)
      error = (selects.size() == 1 ? "--liggghts-select " + selects.front() + " keeps"
                                   : std::string("the --liggghts-select options together keep")) +
              " none of the study's " + std::to_string(plan.runs.size()) + " selected conditions";
    return any;
  };
  std::vector<bool> alone;
  for (const std::string& s : opt.liggghts_selects)
    if (!mark({s}, alone)) return false;
  return mark(opt.liggghts_selects, on_liggghts);
}

/// mpirun and liggghts in PATH when some condition is to run on LIGGGHTS
/// here: else every such condition would fail the same way, one log each.
bool liggghts_installed(const std::vector<Task>& runs) {
  bool needed = false;
  for (const Task& t : runs) needed = needed || (t.liggghts && t.state != TaskState::done);
  if (!needed) return true;
  bool ok = true;
  if (find_in_path("mpirun").empty()) {
    report("conditions go to LIGGGHTS, but mpirun is not in PATH (Debian: apt-get install openmpi-bin)");
    ok = false;
  }
  if (find_in_path("liggghts").empty()) {
    report("conditions go to LIGGGHTS, but liggghts is not in PATH (Debian: apt-get install liggghts)");
    ok = false;
  }
  return ok;
}

}  // namespace

std::vector<std::string> liggghts_run_arguments(const StudyOptions& opt) {
  std::vector<std::string> a = {"--engine", "liggghts"};
  if (!opt.hostfile.empty()) a.insert(a.end(), {"--hostfile", absolute_directory(opt.hostfile)});
  // One word each, with "=": an argument that starts with a dash would be
  // read as malt-sim's own option otherwise.
  for (const std::string& m : opt.mpirun_args) a.push_back("--mpirun-arg=" + m);
  if (opt.allow_substitutes) a.push_back("--allow-substitutes");
  if (!opt.lcm_url.empty()) a.insert(a.end(), {"--lcm-url", opt.lcm_url});
  return a;
}

ExitCode run_study(const StudyOptions& opt) {
  StudySpec spec;
  StudyPlan plan;
  std::string error;
  if (!load_plan(opt, spec, plan, error)) {
    report(error);
    return ExitCode::bad_input;
  }
  if (const std::string e = option_error(opt); !e.empty()) {
    report(e);
    return ExitCode::bad_input;
  }
  std::vector<bool> on_liggghts;
  if (!choose_engines(opt, spec, plan, on_liggghts, error)) {
    report(error);
    return ExitCode::bad_input;
  }
  std::size_t liggghts_count = 0;
  for (bool l : on_liggghts) liggghts_count += l ? 1 : 0;
  if (opt.lcm_url.rfind("file://", 0) == 0) {
    // Every child would open the same file for writing: the runs would
    // overwrite each other. The study's own log is the file to read.
    report("--lcm-url " + opt.lcm_url + ": a file:// URL cannot take several runs at once; the study writes "
           "every run into OUT/study.lcm (read it with malt validate --log), or publish on udpm://");
    return ExitCode::bad_input;
  }
  const unsigned cores = std::max(1U, std::thread::hardware_concurrency());
  Study s{opt, spec, plan, opt.out_dir.empty() ? "out/study/" + spec.name : opt.out_dir, {}, {}, 1, false};
  // A LIGGGHTS condition keeps --ranks cores busy, ours --threads-per-job.
  const int cores_per_job = std::max(opt.threads_per_job, liggghts_count > 0 ? opt.ranks : 1);
  s.jobs = opt.jobs > 0 ? opt.jobs : std::max(1, static_cast<int>(cores) / cores_per_job);

  for (std::size_t b = 0; b < plan.beds.size(); ++b) {
    Task t;
    t.is_bed = true;
    t.index = b;
    t.dir = s.out + "/beds/" + plan.beds[b].label;
    t.cost = plan.beds[b].cost;
    std::error_code ec;
    if (std::filesystem::is_regular_file(t.dir + "/bed.bin", ec)) t.state = TaskState::done;
    s.beds.push_back(t);
  }
  for (std::size_t r = 0; r < plan.runs.size(); ++r) {
    Task t;
    t.index = r;
    t.liggghts = on_liggghts[r];
    t.dir = s.out + "/runs/" + plan.runs[r].label;
    t.cost = plan.runs[r].cost;
    if (read_run_outcome(t.dir + "/run.lcm").status == 0) t.state = TaskState::done;
    t.finished_before = t.state == TaskState::done;
    s.runs.push_back(t);
  }
  double cost = 0, bed_cost = 0;
  std::size_t to_run = 0;
  for (Task* t : s.all())
    if (t->state != TaskState::done) {
      cost += t->cost;
      if (t->is_bed) bed_cost += t->cost;
      to_run += t->is_bed ? 0 : 1;
    }
  const double seconds = cost * kNsPerParticleStep * 1e-9 * opt.threads_per_job / s.jobs;
  std::printf("study %s: %zu conditions on %zu beds (%zu finished before, %zu to run), failure mode %s\n"
              "estimated cost: %.3g particle-steps (%.3g of them preparing beds); at %.0f ns per particle-step "
              "per core on %d job(s) of %d thread(s): about %s\n",
              spec.name.c_str(), plan.runs.size(), plan.beds.size(), plan.runs.size() - to_run, to_run,
              spec.measured_failure_mode ? "measured ([strain_rate] on)" : "Table 7 (A, B punching; C, D general)",
              cost, bed_cost, kNsPerParticleStep, s.jobs, opt.threads_per_job, fmt_seconds(seconds).c_str());
  if (liggghts_count > 0)
    std::printf("engines: %zu condition(s) on LIGGGHTS (%d MPI rank(s) each, beds prepared by malt-sim), %zu on "
                "malt-sim\n", liggghts_count, opt.ranks, plan.runs.size() - liggghts_count);
  if (opt.dry_run) {
    for (const PlannedBed& b : plan.beds)
      std::printf("  bed %s: box %.1f mm, height %.1f mm, %ld grains, %.3g particle-steps to prepare\n",
                  b.label.c_str(), b.box * 1e3, b.height * 1e3, b.particles, b.cost);
    // Every condition with its own estimate, so one that costs too much at
    // this scale is seen and left out by a selection, not dropped unseen.
    for (const Task& t : s.runs) {
      const PlannedRun& r = plan.runs[t.index];
      std::printf("  run %s on %s: target depth %.1f mm, %.3g particle-steps, about %s on one core\n",
                  r.label.c_str(), engine_name(t.liggghts), r.target_depth * 1e3, r.cost,
                  fmt_seconds(r.cost * kNsPerParticleStep * 1e-9).c_str());
    }
    return ExitCode::done;
  }

  // --batch runs nothing here: the cluster's nodes need them, this one need not.
  if (opt.batch.empty() && !liggghts_installed(s.runs)) return ExitCode::failed;
  OutputDirectory directory;  // the study's own folder; each child locks its subfolder
  if (!directory.open(s.out, "malt-sim study", error)) {
    report(error);
    return directory.in_use() ? ExitCode::in_use : ExitCode::failed;
  }
  // Each folder's scene.toml: one another study (or an edited study file)
  // made differently is refused, so a resume never mixes two studies.
  for (Task* t : s.all()) {
    const std::string& text = t->is_bed ? plan.beds[t->index].scene_text : plan.runs[t->index].scene_text;
    std::string old, e;
    std::error_code ec;
    if (std::filesystem::exists(t->dir + "/scene.toml", ec) &&
        read_input_file(t->dir + "/scene.toml", "scene file", InputKind::regular_file, old, e) && old != text) {
      report(t->dir + "/scene.toml differs from the scene this study makes for it (the study file or its base "
             "scene changed since it was written): use another --out, or remove that folder to run it again");
      return ExitCode::bad_input;
    }
    if (t->state != TaskState::done && !write_run_scene(t->dir, text, error)) {
      report(error);
      return ExitCode::failed;
    }
  }
  if (!opt.batch.empty()) {
    // The scenes above are the ones a later malt-sim study on this folder
    // checks against; the scripts only run them.
    StudyBatch batch{spec.name, absolute_directory(s.out), {}, {}};
    for (const PlannedBed& b : plan.beds) batch.beds.push_back(b.label);
    for (const Task& t : s.runs)
      batch.runs.push_back({plan.runs[t.index].label, plan.beds[plan.runs[t.index].bed].label, t.liggghts,
                            t.state == TaskState::done});
    if (!write_study_batch(opt, batch, error)) {
      report(error);
      return ExitCode::failed;
    }
    return ExitCode::done;
  }

  const bool launched_all = s.run_all();
  if (!s.write_results(error)) {
    report(error);
    return ExitCode::failed;
  }
  int done = 0, failed = 0, left = 0;
  for (const Task& t : s.runs) {
    done += t.state == TaskState::done ? 1 : 0;
    failed += t.state == TaskState::failed ? 1 : 0;
    left += t.state == TaskState::interrupted || t.state == TaskState::pending ? 1 : 0;
  }
  for (const Task& t : s.beds) failed += t.state == TaskState::failed ? 1 : 0;
  std::printf("study %s: %d/%zu conditions complete, %d failed, %d interrupted or not started\n"
              "wrote %s/study.lcm (%d runs), %s/study.json and %s/conditions.csv\n",
              spec.name.c_str(), done, s.runs.size(), failed, left, s.out.c_str(), done, s.out.c_str(),
              s.out.c_str());
  if (g_stop) {
    std::printf("interrupted: run the same command again to resume\n");
    return ExitCode::interrupted;
  }
  if (failed > 0 || !launched_all) return ExitCode::failed;
  return left > 0 ? ExitCode::interrupted : ExitCode::done;
}

}  // namespace malt::sim
