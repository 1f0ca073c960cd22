#include "cli/validate_command.hpp"

#include <lcm/lcm-cpp.hpp>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "atomic_file.hpp"
#include "cli/number_option.hpp"
#include "channels.hpp"
#include "cli/scripts_dir.hpp"
#include "lcmlog/event_log.hpp"
#include "malt_rt/validation_result_t.hpp"
#include "output_directory.hpp"
#include "validate/report.hpp"
#include "validate/sources.hpp"
#include "validate/study.hpp"
#include "validate/study_report.hpp"
#include "validate/synthetic.hpp"
#include "validate/validator.hpp"

namespace malt::cli {
namespace {

// Accepted option values (NaN, Inf, negative and absurd values are errors).
constexpr double kLiveMaxSeconds = 600.0;                         // listen_live's overall limit
const NumberRange kRunsRange{0, 1e6, false, true, ""};             // 0: until idle
const NumberRange kIdleRange{0, kLiveMaxSeconds, true, false, " s"};
/// k = F_model / F_DEM > 0: k <= 0 made negative or infinite forces that
/// validate accepted; 1e-3 to 1e3 spans any plausible model error.
const NumberRange kSynthK{1e-3, 1e3, false, false, ""};
/// Relative Gaussian noise: at 0.2 a negative DEM force needs a 5-sigma draw.
const NumberRange kSynthNoise{0, 0.2, false, false, ""};
/// Per run; 16 runs of 10,000 samples make a 23 MB log, held in memory while written.
const NumberRange kSynthSamples{2, 10000, false, true, ""};
const NumberRange kSynthRate{0, 1e6, false, false, " messages/s"};
constexpr int kNoRunsExit = 3;  ///< `malt validate` read no usable run (docs/validation.md)

struct ValidateArgs {
  std::vector<std::string> logs;  ///< --log, repeatable: read in turn into one set of runs
  std::string url;
  std::string runs{"0"};
  std::string idle_timeout{"5"};
  std::string out_dir{"out/validation"};
  std::string publish;
  bool plot{false};
  std::string study_report;             ///< folder for study.md etc.; "" = none
  std::string anova_terms{"paper"};     ///< paper | pairwise
  std::string sums_of_squares{"2"};     ///< 1 | 2 | 3
  bool no_figures{false};               ///< skip scripts/plot_study.py
};

/// python3 with matplotlib is there to draw the study's figures.
bool have_matplotlib() { return std::system("/usr/bin/python3 -c 'import matplotlib' > /dev/null 2>&1") == 0; }

/// `--study-report DIR`: the study read like the paper's Tables 4-6
/// (docs/validation.md, "Reading a study like the paper's tables").
int write_study_report(const ValidateArgs& a, const validate::RunCollector& collector, const std::string& source) {
  validate::StudyReportOptions options;
  options.all_pairwise = a.anova_terms == "pairwise";
  options.sums = a.sums_of_squares == "1"   ? validate::SumsOfSquares::type1
                 : a.sums_of_squares == "3" ? validate::SumsOfSquares::type3
                                            : validate::SumsOfSquares::type2;
  if (collector.runs().empty()) {
    std::fprintf(stderr, "malt validate: --study-report: %s holds no runs (no dem_run_header_t on %s)\n",
                 source.c_str(), channels::dem_header);
    return kNoRunsExit;
  }
  validate::Diagnostics scratch;  // validate_run's notes are in the collector's diagnostics already
  const validate::Study study = validate::build_study(collector.runs(), scratch);
  if (study.complete_runs() == 0) {
    std::fprintf(stderr,
                 "malt validate: --study-report: none of the %zu runs in %s is complete (ended with status 0 and "
                 "fitted); no study written\n",
                 study.runs.size(), source.c_str());
    return kNoRunsExit;
  }
  std::string error;
  OutputDirectory dir;
  if (!dir.open(a.study_report, "malt validate --study-report", error)) {
    std::fprintf(stderr, "malt validate: %s\n", error.c_str());
    return 1;
  }
  const auto& diag = collector.diagnostics();
  if (!write_file_atomically(dir.file("study.md"), validate::study_markdown(study, diag, options), error) ||
      !write_file_atomically(dir.file("groups.csv"), validate::study_groups_csv(study), error) ||
      !write_file_atomically(dir.file("runs.csv"), validate::study_runs_csv(study), error) ||
      !write_file_atomically(dir.file("anova.csv"), validate::study_anova_csv(study, options), error) ||
      !write_file_atomically(dir.file("curves.csv"), validate::study_curves_csv(study), error)) {
    std::fprintf(stderr, "malt validate: %s\n", error.c_str());
    return 1;
  }
  std::printf("study: %zu runs (%zu complete) in %zu groups; wrote %s/study.md, groups.csv, runs.csv, anova.csv, "
              "curves.csv\n",
              study.runs.size(), study.complete_runs(), study.groups.size(), dir.path().c_str());
  const std::string cmd = std::string("/usr/bin/python3 '") + scripts_dir() + "/plot_study.py' '" + dir.path() + "'";
  if (a.no_figures) {
    std::printf("study: figures not drawn (--no-figures); to draw them: %s\n", cmd.c_str());
  } else if (!have_matplotlib()) {
    std::printf("study: figures not drawn (no /usr/bin/python3 with matplotlib); to draw them: %s\n", cmd.c_str());
  } else if (std::system(cmd.c_str()) != 0) {
    std::fprintf(stderr, "malt validate: plotting the study failed (%s)\n", cmd.c_str());
  }
  return 0;
}

std::int64_t now_us() {
  return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

bool publish_results(const std::string& url, const std::vector<validate::RunResult>& results) {
  lcm::LCM bus(url);
  if (!bus.good()) return false;
  for (const validate::RunResult& r : results) {
    malt_rt::validation_result_t msg{};
    msg.utime = now_us();
    msg.run_id = r.run_id;
    msg.model_variant = validate::variant_name(r.variant);
    msg.k = r.fit.k;
    msg.r_squared = r.fit.r_squared;
    msg.abs_k_minus_1 = std::fabs(r.fit.k - 1.0);
    msg.samples_used = static_cast<std::int32_t>(r.fit.samples);
    msg.status = r.ok ? 0 : 1;
    msg.message = r.message;
    if (bus.publish(channels::validation, &msg) != 0) return false;
  }
  return true;
}

int run_validate(const ValidateArgs& a) {
  if (a.logs.empty() == a.url.empty()) {
    std::fprintf(stderr, "malt validate: give --log FILE (one or more) or --url URL\n");
    return 2;
  }
  if (!a.study_report.empty() && absolute_directory(a.study_report) == absolute_directory(a.out_dir)) {
    std::fprintf(stderr, "malt validate: --study-report needs a folder of its own, not --out's (%s)\n",
                 a.out_dir.c_str());
    return 2;
  }
  std::string error;
  double runs = 0, idle_timeout = 0;
  if (!checked_number("--runs", a.runs, kRunsRange, runs, error) ||
      !checked_number("--idle-timeout", a.idle_timeout, kIdleRange, idle_timeout, error)) {
    std::fprintf(stderr, "malt validate: %s\n", error.c_str());
    return 2;
  }
  validate::RunCollector collector;
  bool ok = true;
  if (a.logs.empty())
    ok = validate::listen_live(validate::LiveOptions{a.url, static_cast<int>(runs), idle_timeout, kLiveMaxSeconds},
                               collector, &error);
  for (const std::string& log : a.logs) ok = ok && validate::read_log(log, collector, &error);
  if (!ok) {
    std::fprintf(stderr, "malt validate: %s\n", error.c_str());
    return 1;
  }
  collector.finish();
  std::vector<validate::RunResult> results;
  for (const validate::Run* run : collector.runs()) {
    const auto r = validate::validate_run(*run, collector.diagnostics());
    results.insert(results.end(), r.begin(), r.end());
  }
  std::printf("%-48s %-10s %8s %6s %5s\n", "run", "variant", "k", "R2", "n");
  for (const auto& r : results) {
    if (r.ok)
      std::printf("%-48.48s %-10s %8.4f %6.3f %5zu%s\n", r.run_id.c_str(), validate::variant_name(r.variant),
                  r.fit.k, r.fit.r_squared, r.fit.samples,
                  r.substitutes.empty() ? "" : ("  substitutes: " + r.substitutes).c_str());
    else
      std::printf("%-48.48s %-10s rejected: %s\n", r.run_id.c_str(), validate::variant_name(r.variant), r.message.c_str());
  }
  std::string without_runs;  // the variants no run could be used for
  for (auto v : {validate::Variant::unmodified, validate::Variant::modified}) {
    const auto s = validate::summarize(results, v);
    std::printf("|k-1| %-10s = %s\n", validate::variant_name(v), validate::summary_text(s, "+-").c_str());
    if (s.runs == 0)
      without_runs = without_runs.empty() ? "the " + std::string(validate::variant_name(v)) + " model" : "either model";
  }
  const auto& diag = collector.diagnostics();
  if (diag.total() > 0) {
    std::fprintf(stderr, "malt validate: %lld input problems:\n", static_cast<long long>(diag.total()));
    for (const auto& kv : diag.counts()) std::fprintf(stderr, "  %-28s %lld\n", kv.first.c_str(), static_cast<long long>(kv.second));
    std::size_t shown = 0;
    for (const auto& m : diag.messages())
      if (++shown <= 20) std::fprintf(stderr, "  - %s\n", m.c_str());
  }
  OutputDirectory out_dir;  // created and locked: one writer at a time
  if (!out_dir.open(a.out_dir, "malt validate", error)) {
    std::fprintf(stderr, "malt validate: %s\n", error.c_str());
    return 1;
  }
  const std::string base = out_dir.path() + "/";
  if (!write_file_atomically(base + "validation.md", validate::results_markdown(results, diag), error) ||
      !write_file_atomically(base + "validation.csv", validate::results_csv(results), error) ||
      !write_file_atomically(base + "curves.csv", validate::curves_csv(collector.runs()), error)) {
    std::fprintf(stderr, "malt validate: %s\n", error.c_str());
    return 1;
  }
  std::printf("wrote %svalidation.md, validation.csv, curves.csv\n", base.c_str());
  if (a.plot) {
    const std::string cmd = std::string("/usr/bin/python3 '") + scripts_dir() + "/plot_validation.py' '" + base +
                            "curves.csv' '" + base + "validation.png'";
    if (std::system(cmd.c_str()) != 0) std::fprintf(stderr, "malt validate: plotting failed (%s)\n", cmd.c_str());
  }
  if (!a.study_report.empty()) {
    std::string source = a.url;
    for (const std::string& log : a.logs) source += (source.empty() ? "" : ", ") + log;
    const int rc = write_study_report(a, collector, source);
    if (rc != 0) return rc;
  }
  if (!a.publish.empty() && !publish_results(a.publish, results)) {
    std::fprintf(stderr, "malt validate: could not publish results to %s\n", a.publish.c_str());
    return 1;
  }
  if (!without_runs.empty()) {  // the reports say why; the verdict is "nothing validated"
    std::fprintf(stderr, "malt validate: no runs: no usable run for %s (%zu runs read, %zu results)\n",
                 without_runs.c_str(), collector.runs().size(), results.size());
    return kNoRunsExit;
  }
  return 0;
}

struct SynthArgs {
  std::string out;
  std::string url;
  std::string k{"1.3"};
  std::string noise{"0.02"};
  unsigned seed{1};
  std::string samples{"50"};
  bool faults{false};
  std::string rate_hz{"0"};
};

int run_synth(const SynthArgs& a) {
  if (a.out.empty() == a.url.empty()) {
    std::fprintf(stderr, "malt synth: give exactly one of --out FILE or --url URL\n");
    return 2;
  }
  std::string error;
  double k = 0, noise = 0, samples = 0, rate = 0;
  if (!checked_number("--k", a.k, kSynthK, k, error) || !checked_number("--noise", a.noise, kSynthNoise, noise, error) ||
      !checked_number("--samples", a.samples, kSynthSamples, samples, error) ||
      !checked_number("--rate", a.rate_hz, kSynthRate, rate, error)) {
    std::fprintf(stderr, "malt synth: %s\n", error.c_str());
    return 2;
  }
  validate::SyntheticOptions opt;
  opt.k_true = k;
  opt.noise = noise;
  opt.seed = a.seed;
  opt.samples_per_run = static_cast<int>(samples);
  opt.faults = a.faults;
  const auto stream = validate::synthetic_stream(validate::small_condition_set(), opt);
  if (!a.out.empty()) {
    lcmlog::EventLogWriter writer;
    if (!writer.open(a.out)) {
      std::fprintf(stderr, "malt synth: %s\n", writer.error().c_str());
      return 1;
    }
    for (const auto& m : stream) writer.write(m.utime, m.channel, m.bytes.data(), m.bytes.size());
    if (!writer.commit()) {
      std::fprintf(stderr, "malt synth: %s\n", writer.error().c_str());
      return 1;
    }
    std::printf("wrote %zu events to %s\n", stream.size(), a.out.c_str());
    return 0;
  }
  lcm::LCM bus(a.url);
  if (!bus.good()) {
    std::fprintf(stderr, "malt synth: cannot open LCM URL '%s'\n", a.url.c_str());
    return 1;
  }
  for (const auto& m : stream) {
    bus.publish(m.channel, m.bytes.data(), static_cast<unsigned>(m.bytes.size()));
    if (rate > 0) std::this_thread::sleep_for(std::chrono::duration<double>(1.0 / rate));
  }
  std::printf("published %zu messages to %s\n", stream.size(), a.url.c_str());
  return 0;
}

}  // namespace

void add_validate_command(CLI::App& app) {
  auto a = std::make_shared<ValidateArgs>();
  CLI::App* cmd = app.add_subcommand("validate", "k and R^2 (Eq. 10) of DEM runs against the model");
  cmd->add_option("--log", a->logs, "Read runs from this LCM log file (repeat it for several: one set of runs)");
  cmd->add_option("--url", a->url, "Listen live on this LCM URL (udpm://..., memq://)");
  cmd->add_option("--runs", a->runs, "Live: stop after this many runs ended (0: at the idle timeout)")
      ->capture_default_str()
      ->type_name("INT");
  cmd->add_option("--idle-timeout", a->idle_timeout, "Live: stop after this many seconds without a message, (0, 600] [s]")
      ->capture_default_str()
      ->type_name("NUMBER");
  cmd->add_option("--out", a->out_dir, "Output folder (validation.md, validation.csv, curves.csv)")->capture_default_str();
  cmd->add_option("--publish", a->publish, "Publish validation_result_t on MALT_VALIDATION at this LCM URL");
  cmd->add_flag("--plot", a->plot, "Also write validation.png (log-log F_p against depth, DEM and model)");
  cmd->add_option("--study-report", a->study_report,
                  "Also read the runs as a study like the paper's Tables 4-6 into this folder (study.md, groups.csv, "
                  "runs.csv, anova.csv, curves.csv, figures)");
  cmd->add_option("--anova-terms", a->anova_terms,
                  "Study ANOVA terms: paper (shape+cohesion+type+friction+type:friction) or pairwise (all estimable)")
      ->capture_default_str()
      ->check(CLI::IsMember({"paper", "pairwise"}));
  cmd->add_option("--sums-of-squares", a->sums_of_squares, "Study ANOVA sums of squares: type 1, 2 or 3")
      ->capture_default_str()
      ->check(CLI::IsMember({"1", "2", "3"}));
  cmd->add_flag("--no-figures", a->no_figures, "Study: do not run scripts/plot_study.py");
  cmd->callback([a]() {
    const int rc = run_validate(*a);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

void add_synth_command(CLI::App& app) {
  auto a = std::make_shared<SynthArgs>();
  CLI::App* cmd = app.add_subcommand("synth", "Synthetic DEM runs from the model with a known k (F_DEM = F_model/k)");
  cmd->add_option("--out", a->out, "Write an LCM log file");
  cmd->add_option("--url", a->url, "Publish live on this LCM URL");
  cmd->add_option("--k", a->k, "True k = F_model / F_DEM, in [0.001, 1000]")->capture_default_str()->type_name("NUMBER");
  cmd->add_option("--noise", a->noise, "Relative Gaussian noise on F_DEM, in [0, 0.2]")
      ->capture_default_str()
      ->type_name("NUMBER");
  cmd->add_option("--seed", a->seed, "Random seed")->capture_default_str();
  cmd->add_option("--samples", a->samples, "Samples per run, 2 to 10000")->capture_default_str()->type_name("INT");
  cmd->add_flag("--faults", a->faults, "Add corrupt, duplicate, orphan, unknown and rejected input");
  cmd->add_option("--rate", a->rate_hz, "Live: messages per second, in [0, 1e6] (0: as fast as possible)")
      ->capture_default_str()
      ->type_name("NUMBER");
  cmd->callback([a]() {
    const int rc = run_synth(*a);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace malt::cli
