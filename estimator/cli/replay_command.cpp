#include "cli/replay_command.hpp"

#include <cmath>
#include <cstdio>
#include <memory>
#include <random>

#include "atomic_file.hpp"
#include "can/codec.hpp"
#include "can/param_sequence.hpp"
#include "node/node_core.hpp"
#include "node/node_config.hpp"
#include "output_directory.hpp"
#include "replay/hil.hpp"
#include "replay/replay_files.hpp"
#include "replay/replay_engine.hpp"
#include "replay/replay_input.hpp"
#include "replay/replay_report.hpp"

namespace malt::cli {
namespace {

struct ReplayArgs {
  std::string input;
  std::string config;
  std::string out_dir{"out/replay"};
  std::string on_error{"skip"};
  double speed{0};
  std::string hil_interface;
  std::string hil_send{"outputs"};
  std::string run_id;
  double max_gap_s{static_cast<double>(replay::kDefaultMaxGap) * 1e-6};
};

/// The replay's files, and (for the HIL stage) the frames it will send.
class ReplayOutputs : public replay::ReplayFiles {
 public:
  ReplayOutputs(bool keep_for_hil, const std::string& hil_send) : keep_(keep_for_hil), send_(hil_send) {}
  bool bus(const can::LogFrame& f) override {
    const bool from_node = f.interface == replay::EngineOptions{}.interface;
    if (keep_ && (send_ == "all" || (send_ == "outputs") == from_node)) hil_frames.push_back(f);
    return ReplayFiles::bus(f);
  }
  std::vector<can::LogFrame> hil_frames;

 private:
  bool keep_;
  std::string send_;
};

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// Hardware in the loop, onto a real interface at recorded timing:
//  outputs: the replayed node's answers, to feed a controller under test;
//  inputs:  the recorded DEPTH/PARAM frames, to drive a real node (its answers captured);
//  all:     both.
int run_hil_stage(const ReplayArgs& a, const node::FileConfig& cfg, const std::vector<can::LogFrame>& frames,
                  const std::string& base) {
  replay::HilOptions hil;
  hil.interface = a.hil_interface;
  hil.speed = a.speed > 0 ? a.speed : 1.0;
  replay::HilResult captured;
  std::string error;
  if (!replay::run_hil(frames, hil, captured, error)) {
    std::fprintf(stderr, "malt replay: HIL on %s: %s\n", a.hil_interface.c_str(), error.c_str());
    return 1;
  }
  std::string log;
  for (const auto& f : captured.bus) log += can::format_candump_line(f) + "\n";
  if (!write_file_atomically(base + "hil_capture.log", log, error)) {
    std::fprintf(stderr, "malt replay: %s\n", error.c_str());
    return 1;
  }
  std::printf("HIL on %s: sent %ld of %zu frames (%ld lost to a full queue), bus capture of %zu frames in %shil_capture.log\n",
              a.hil_interface.c_str(), captured.sent, frames.size(), captured.lost, captured.bus.size(), base.c_str());
  const replay::LatencyStats lat = replay::depth_to_force_latency(captured.bus, cfg.node.ids);
  if (lat.depth_frames > 0)
    std::printf("HIL latency DEPTH -> FORCE: %ld of %ld answered, p50 %.0f us, p99 %.0f us, max %.0f us\n", lat.answered,
                lat.depth_frames, lat.p50_us, lat.p99_us, lat.max_us);
  return 0;
}

int run_replay_command(const ReplayArgs& a) {
  if (a.on_error != "skip" && a.on_error != "fatal") {
    std::fprintf(stderr, "malt replay: --on-error must be skip or fatal\n");
    return 2;
  }
  if (a.hil_send != "outputs" && a.hil_send != "inputs" && a.hil_send != "all") {
    std::fprintf(stderr, "malt replay: --hil-send must be outputs, inputs or all\n");
    return 2;
  }
  if (!(std::isfinite(a.max_gap_s) && a.max_gap_s > 0 &&
        a.max_gap_s <= static_cast<double>(replay::kLargestMaxGap) * 1e-6)) {
    std::fprintf(stderr, "malt replay: --max-gap must be a number of seconds in (0, %.0f]\n",
                 static_cast<double>(replay::kLargestMaxGap) * 1e-6);
    return 2;
  }
  const auto max_gap = static_cast<can::Micros>(std::llround(a.max_gap_s * 1e6));
  const replay::OnError policy = a.on_error == "fatal" ? replay::OnError::fatal : replay::OnError::skip;
  node::FileConfig cfg;
  std::string error;
  if (!a.config.empty() && !node::load_node_config(a.config, cfg, error)) {
    std::fprintf(stderr, "malt replay: %s\n", error.c_str());
    return 2;
  }
  replay::Input input;
  const bool lcm = ends_with(a.input, ".lcm");
  const bool read = lcm ? replay::read_dem_lcm(a.input, cfg.node.ids, a.run_id, policy, input, error, max_gap)
                        : replay::read_candump(a.input, cfg.node.ids, policy, input, error, max_gap);
  if (!read) {
    std::fprintf(stderr, "malt replay: %s\n", error.c_str());
    return 1;
  }
  // A DEM log's model comes from its run header. Without a usable one (none,
  // or damaged) the node's default model would give plausible-looking but
  // meaningless numbers: refuse, unless --config names the model to use.
  if (lcm && !input.dem.present && a.config.empty()) {
    for (const auto& issue : input.issues)
      std::fprintf(stderr, "malt replay: %s: %s\n", issue.where.c_str(), issue.what.c_str());
    std::fprintf(stderr, "malt replay: %s: %s, so the model cannot come from the run; give --config NODE.toml to "
                 "replay it against a configured model\n", a.input.c_str(),
                 input.damaged_headers > 0 ? "the run header is damaged (it does not decode)"
                                           : "no run header for the replayed run");
    return 2;
  }
  // A DEM log names its own bed and intruder; --config overrides it.
  if (input.dem.present && a.config.empty()) {
    cfg.soil = input.dem.soil;
    cfg.intruder = input.dem.intruder;
    cfg.options = input.dem.options;
    std::printf("model from the header of DEM run '%s' (modified model)\n", input.dem.run_id.c_str());
  }
  Modeld model;
  const ConfigResult cr = Modeld::configure(cfg.soil, cfg.intruder, cfg.options, model);
  if (!cr.ok()) {
    std::fprintf(stderr, "malt replay: the model rejects %s (%s)\n", field_name(cr.field),
                 a.config.empty() ? "run header" : a.config.c_str());
    return 2;
  }
  for (const auto& issue : input.issues) std::fprintf(stderr, "malt replay: %s: %s\n", issue.where.c_str(), issue.what.c_str());
  if (!input.complete) {
    std::fprintf(stderr, "malt replay: stopped at the first bad input (--on-error fatal)\n");
    return 1;
  }
  replay::EngineOptions opt;
  opt.node = cfg.node;
  opt.speed = a.hil_interface.empty() ? a.speed : 0;  // HIL paces on the real bus below
  opt.max_gap = max_gap;
  opt.soil = cfg.soil;  // the soil identifier's (identifier.enabled), configured as malt-can-node does
  opt.intruder = cfg.intruder;
  opt.model_options = cfg.options;
  OutputDirectory out_dir;  // created and locked: one writer at a time
  if (!out_dir.open(a.out_dir, "malt replay", error)) {
    std::fprintf(stderr, "malt replay: %s\n", error.c_str());
    return 1;
  }
  const std::string base = out_dir.path() + "/";
  // bus.log, estimates.lcm and pairs.csv are streamed to disk as the replay
  // makes them; the reports are written once it is done.
  ReplayOutputs outputs(!a.hil_interface.empty(), a.hil_send);
  if (!outputs.open(out_dir.path(), error)) {
    std::fprintf(stderr, "malt replay: %s\n", error.c_str());
    return 1;
  }
  const replay::Result result = replay::run_replay(input.frames, model, cfg.param_set_id, opt, outputs);
  if (cfg.node.identifier.enabled && !result.identifier_on)
    std::fprintf(stderr, "malt replay: the soil identifier refuses this model: %s (%s); replayed without it\n",
                 status_name(result.identifier_config.status),
                 result.identifier_config.field != Field::none ? field_name(result.identifier_config.field)
                                                               : identifier_setting_name(result.identifier_config.setting));
  const replay::Comparison cmp = replay::compare(result);
  const std::string text = replay::report_text(a.input, input, result, cmp);
  std::fputs(text.c_str(), stdout);
  if (!outputs.commit(error) || !write_file_atomically(base + "report.txt", text, error) ||
      !write_file_atomically(base + "report.json", replay::report_json(a.input, input, result, cmp), error)) {
    std::fprintf(stderr, "malt replay: %s\n", error.c_str());
    return 1;
  }
  std::printf("wrote %sbus.log, estimates.lcm, report.txt, report.json, pairs.csv\n", base.c_str());
  if (!a.hil_interface.empty()) return run_hil_stage(a, cfg, outputs.hil_frames, base);
  return 0;
}

// ---- example logs -----------------------------------------------------

struct ExampleCase {
  const char* name;
  const char* what;
  double noise;        // relative noise on the load cell
  int drop_every;      // drop every n-th DEPTH (0: none)
  int jump_at;         // skip counters here (-1: none)
  int corrupt_every;   // flip a data bit every n-th DEPTH (0: none)
  int pause_at;        // a 0.5 s gap before this DEPTH (-1: none)
  bool other_traffic;  // other ECUs' frames (11- and 29-bit, RTR), DROPCOUNT and comment lines
  int param_at;        // a PARAM set (cohesion +800 Pa) before this DEPTH (-1: none)
  bool live_answers;   // the log was recorded on a live node's bus: its FORCE answers are in it
};

constexpr ExampleCase kCases[] = {
    {"clean", "model-made load cell (k = 1.1), no faults", 0.0, 0, -1, 0, -1, false, -1, false},
    {"noise", "2 % Gaussian noise on the load cell", 0.02, 0, -1, 0, -1, false, -1, false},
    {"dropouts", "every 7th DEPTH frame lost on the bus", 0.02, 7, -1, 0, -1, false, -1, false},
    {"counter_jumps", "the counter jumps by 3 once", 0.02, 0, 40, 0, -1, false, -1, false},
    {"corrupted", "every 11th DEPTH frame corrupted (bad CRC)", 0.02, 0, -1, 11, -1, false, -1, false},
    {"timeouts", "a 0.5 s silence mid-penetration (stale)", 0.02, 0, -1, 0, 60, false, -1, false},
    {"bus_traffic", "other ECUs on the bus (11/29-bit, RTR), drop-count and comment lines", 0.02, 0, -1, 0, -1, true, -1,
     false},
    {"param_change", "a new parameter set mid-penetration (cohesion +800 Pa)", 0.02, 0, -1, 0, -1, false, 50, false},
    {"live_recording", "recorded on a live node's bus: its FORCE answers 200-400 us after DEPTH", 0.02, 0, -1, 0,
     -1, false, -1, true},
};

std::string example_log(const ExampleCase& c, const node::FileConfig& cfg, const Modeld& model) {
  std::mt19937_64 rng(42);
  std::normal_distribution<double> gauss(0, 1);
  std::uniform_int_distribution<int> answer_delay(200, 400);
  std::string out = std::string("# MALT-RT replay example '") + c.name + "': " + c.what + "\n";
  can::Micros t = 1700000000000000;
  std::uint8_t counter = 0;
  const can::IdConfig& ids = cfg.node.ids;
  auto line_at = [&](can::Micros when, const can::Frame& f) {
    out += can::format_candump_line(can::LogFrame{when, "can0", f}) + "\n";
  };
  auto line = [&](const can::Frame& f) { line_at(t, f); };
  node::NodeCore live(cfg.node);  // the node that answered on the recorded bus
  live.install_model(model, cfg.param_set_id);
  bool changed_in = false;
  Modeld changed;
  for (int i = 1; i <= 100; ++i) {
    const double z = 0.0005 * i;  // 50 mm/s at 100 Hz
    if (i == c.pause_at) t += 500000;
    if (i == c.jump_at) counter = static_cast<std::uint8_t>((counter + 3) & 15);
    if (i == c.param_at) {
      Soil soil = cfg.soil;
      soil.cohesion += 800;  // Pa: the default bed is dry
      float v[can::kParamFieldCount + 1] = {};
      can::param_values(soil, cfg.intruder, cfg.options, v);
      can::Frame seq[can::kParamSequenceFrames];
      const int n = can::encode_param_sequence(ids, 7, v, seq);
      for (int k = 0; k < n; ++k) line_at(t - 5000 + 100 * k, seq[k]);
      Modeld::configure(soil, cfg.intruder, cfg.options, changed);
      changed_in = true;
    }
    if (c.other_traffic && i % 10 == 0) {
      out += "; candump -L style comment: an ECU burst follows\n";
      out += "DROPCOUNT: dropped 2 CAN frames on 'can0' socket (total drops " + std::to_string(i / 5) + ")\n";
      can::Frame engine;  // an engine ECU's 11-bit frame
      engine.id = 0x0CF;
      engine.dlc = 8;
      for (int k = 0; k < 8; ++k) engine.data[k] = static_cast<std::uint8_t>(i + k);
      line_at(t - 3000, engine);
      can::Frame eec1;  // a J1939 EEC1-like 29-bit frame
      eec1.id = 0x0CF00400;
      eec1.extended = true;
      eec1.dlc = 8;
      line_at(t - 2000, eec1);
      can::Frame rtr;  // a remote request
      rtr.id = 0x123;
      rtr.rtr = true;
      rtr.dlc = 0;
      line_at(t - 1000, rtr);
    }
    const Modeld& truth = changed_in ? changed : model;
    can::Frame load;
    can::encode_measured_force(can::MeasuredForceMsg{truth.force(z).force / 1.1 * (1 + c.noise * gauss(rng)), counter},
                               load);
    can::address_tx(ids, can::Message::measured_force, load);
    line(load);
    can::Frame d;
    can::encode_depth(can::DepthMsg{z, 0.05, true, counter}, d);
    can::address_tx(ids, can::Message::depth, d);
    counter = static_cast<std::uint8_t>((counter + 1) & 15);
    if (c.corrupt_every > 0 && i % c.corrupt_every == 0) d.data[1] ^= 0x04;
    if (!(c.drop_every > 0 && i % c.drop_every == 0)) {
      line(d);
      if (c.live_answers) {
        const node::Outputs answers = live.on_frame(d, t);
        const can::Micros when = t + answer_delay(rng);
        for (int k = 0; k < answers.count; ++k) line_at(when, answers.frames[k]);
      }
    }
    t += 10000;
  }
  return out;
}

int run_examples(const std::string& dir) {
  std::string error;
  OutputDirectory out_dir;  // created and locked: one writer at a time
  if (!out_dir.open(dir, "malt replay-examples", error)) {
    std::fprintf(stderr, "malt replay-examples: %s\n", error.c_str());
    return 1;
  }
  // The node's default configuration, so that `malt replay LOG` without
  // --config predicts with the model the load cell was made from.
  const node::FileConfig defaults;
  Modeld model;
  Modeld::configure(defaults.soil, defaults.intruder, defaults.options, model);
  for (const ExampleCase& c : kCases) {
    const std::string path = out_dir.file(std::string(c.name) + ".log");
    if (!write_file_atomically(path, example_log(c, defaults, model), error)) {
      std::fprintf(stderr, "malt replay-examples: %s\n", error.c_str());
      return 1;
    }
    std::printf("%-14s %s  (%s)\n", c.name, path.c_str(), c.what);
  }
  return 0;
}

}  // namespace

void add_replay_command(CLI::App& app) {
  auto a = std::make_shared<ReplayArgs>();
  CLI::App* cmd = app.add_subcommand("replay", "Replay a candump log or a DEM LCM log through the node core");
  cmd->add_option("input", a->input, "candump -l/-L log, or an LCM log (.lcm) of DEM runs")->required();
  cmd->add_option("--config", a->config, "Node configuration (TOML); default: the node's defaults");
  cmd->add_option("--out", a->out_dir, "Output folder")->capture_default_str();
  cmd->add_option("--on-error", a->on_error, "Bad input lines: skip (report and go on) or fatal")->capture_default_str();
  cmd->add_option("--run", a->run_id, "LCM input: the DEM run to replay (default: the first)");
  cmd->add_option("--speed", a->speed, "0: as fast as possible, 1: recorded timing, k: k times faster")->capture_default_str();
  cmd->add_option("--max-gap", a->max_gap_s,
                  "A timestamp jump of more than this [s], either way, is a discontinuity: reported, and the clock "
                  "resynchronises (the node sees a silence of this length)")
      ->capture_default_str();
  cmd->add_option("--hil", a->hil_interface, "Also put frames onto this CAN interface at recorded timing and capture the bus");
  cmd->add_option("--hil-send", a->hil_send,
                  "HIL: 'outputs' (the replayed node's answers, for a controller under test), 'inputs' (the recorded "
                  "DEPTH/PARAM frames, for a real node) or 'all'")
      ->capture_default_str();
  cmd->callback([a]() {
    const int rc = run_replay_command(*a);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

void add_replay_examples_command(CLI::App& app) {
  auto dir = std::make_shared<std::string>("out/replay-examples");
  CLI::App* cmd = app.add_subcommand("replay-examples", "Write example candump logs: noise, dropouts, jumps, corruption, timeouts");
  cmd->add_option("--out", *dir, "Output folder")->capture_default_str();
  cmd->callback([dir]() {
    const int rc = run_examples(*dir);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace malt::cli
