// The real-SocketCAN test's two halves, run on the host:
//   node_scenario make-input IN.log     canplayer input for the guest
//   node_scenario check DUMP.log        judges what candump saw in the guest
// The scenario: valid DEPTH frames, one bad CRC, one wrong DLC, one repeated
// counter, one DEPTH lost on the way (the next, a counter step of 2, must be
// answered: the node's default max_counter_delta), one counter jump of 4
// (rejected), a PARAM set (tooth_count 2, set id 9), then a pause long
// enough to go stale, then fresh DEPTH frames. The first 40 DEPTH frames
// are each followed, 2 ms later, by the load cell's MEASURED_FORCE (the
// model's force, to the frame's 0.1 N): the node's soil identifier must
// answer with SOIL_ESTIMATE frames. The node runs with the guest's
// node.toml (depth timeout 200 ms, stale FORCE every 100 ms, the default
// counter rule, identifier enabled with a 100 ms estimate period).
#include <cmath>
#include <deque>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "can/candump.hpp"
#include "can/codec.hpp"
#include "can/crc8.hpp"
#include "malt/malt.hpp"
#include "../can/node_test_helpers.hpp"

using namespace malt;

namespace {
constexpr can::Micros kStart = 1000000;
constexpr can::Micros kStep = 10000;  // 100 Hz DEPTH
// The node's accepted counter step (node::kDefaultMaxCounterDelta; the
// guest's node.toml leaves it at its default).
constexpr int kMaxCounterDelta = 2;
constexpr std::uint32_t kMeasuredForceId = 0x304, kSoilEstimateId = 0x305;
constexpr int kMeasuredSamples = 40;  // one per DEPTH 1..40 mm

Modeld reference_model(std::uint16_t teeth) {
  Soil soil;
  soil.cohesion = 800;
  Intruder tool;
  tool.tooth_count = teeth;
  Modeld m;
  Modeld::configure(soil, tool, Options{}, m);
  return m;
}

int make_input(const std::string& path) {
  std::ofstream out(path);
  can::Micros t = kStart;
  std::uint8_t counter = 0;
  auto emit = [&](const can::Frame& f) {
    out << can::format_candump_line(can::LogFrame{t, "vcan0", f}) << "\n";
    t += kStep;
  };
  auto depth = [&](double z) {
    emit(node_test::depth_frame(z, counter));
    counter = static_cast<std::uint8_t>((counter + 1) & 15);
  };
  const Modeld truth = reference_model(1);
  for (int i = 1; i <= kMeasuredSamples; ++i) {
    depth(0.001 * i);
    can::Frame load;  // 2 ms after its DEPTH, before the next
    can::encode_measured_force(can::MeasuredForceMsg{truth.force(0.001 * i).force, static_cast<std::uint8_t>((i - 1) & 15)},
                               load);
    load.id = kMeasuredForceId;
    out << can::format_candump_line(can::LogFrame{t - kStep + 2000, "vcan0", load}) << "\n";
  }
  can::Frame bad = node_test::depth_frame(0.041, counter);
  bad.data[7] ^= 0xFF;  // bad CRC
  emit(bad);
  can::Frame short_frame = node_test::depth_frame(0.041, counter);
  short_frame.dlc = 6;  // wrong DLC
  emit(short_frame);
  depth(0.041);
  can::Frame repeat = node_test::depth_frame(0.042, static_cast<std::uint8_t>((counter + 15) & 15));  // repeated counter
  emit(repeat);
  for (int i = 42; i <= 60; ++i) {
    if (i == 45) {  // lost on the bus: never sent, its counter skipped
      counter = static_cast<std::uint8_t>((counter + 1) & 15);
      continue;
    }
    if (i == 55) counter = static_cast<std::uint8_t>((counter + 3) & 15);  // a jump of 4: rejected
    depth(0.001 * i);
  }
  // PARAM: same soil and tool with two teeth, set id 9.
  Soil soil;
  soil.cohesion = 800;
  Intruder tool;
  tool.tooth_count = 2;
  float v[18];
  node_test::param_values(soil, tool, Options{}, v);
  can::Frame params[19];
  const int n = node_test::param_frames(9, v, params);
  for (int i = 0; i < n; ++i) emit(params[i]);
  t += 300000;  // time for the worker to configure
  for (int i = 61; i <= 70; ++i) depth(0.001 * i);
  t += 1000000;  // stale: 1 s without DEPTH
  for (int i = 71; i <= 80; ++i) depth(0.001 * i);
  std::printf("wrote %s\n", path.c_str());
  return 0;
}

int check(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    std::fprintf(stderr, "check: cannot open %s\n", path.c_str());
    return 1;
  }
  std::vector<can::LogFrame> frames;
  std::string line, why;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    can::LogFrame f;
    const auto kind = can::parse_candump_line(line, f, why);
    if (kind == can::LineKind::error) {
      std::fprintf(stderr, "check: %s:%d: %s\n", path.c_str(), number, why.c_str());
      return 1;
    }
    if (kind == can::LineKind::frame) frames.push_back(f);
  }
  int failures = 0;
  auto expect = [&](bool ok, const std::string& what) {
    if (!ok) {
      std::fprintf(stderr, "check FAILED: %s\n", what.c_str());
      ++failures;
    }
  };
  const Modeld one = reference_model(1), two = reference_model(2);
  int depth_frames = 0, answered = 0, stale_forces = 0, doubled = 0, unanswered_valid = 0;
  bool param_seen = false;
  can::StatusMsg last_status{};
  bool have_status = false;
  // Each valid DEPTH is answered by one non-stale FORCE, in order. Matched
  // first in, first out rather than "before the next DEPTH": under software
  // emulation the next DEPTH may reach the bus before the answer does.
  struct Pending {
    double depth;
    bool after_param;
  };
  std::deque<Pending> pending;
  bool have_counter = false;
  std::uint8_t last_counter = 0;
  int estimates = 0, estimate_counter_breaks = 0;
  can::SoilEstimateMsg last_estimate{};
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const can::Frame& f = frames[i].frame;
    if (f.id == 0x303) param_seen = true;
    if (f.id == kSoilEstimateId) {  // CRC checked by the decoder; counter from 0, +1 each
      can::SoilEstimateMsg e;
      if (can::decode_soil_estimate(f, e) != can::DecodeError::none) {
        expect(false, "a SOIL_ESTIMATE frame does not decode (line " + std::to_string(i + 1) + ")");
        continue;
      }
      if (e.counter != (estimates & 15)) ++estimate_counter_breaks;
      ++estimates;
      last_estimate = e;
      continue;
    }
    if (f.id == 0x302) have_status = can::decode_status(f, last_status) == can::DecodeError::none || have_status;
    if (f.id == 0x301) {
      can::ForceMsg fm;
      if (can::decode_force(f, fm) != can::DecodeError::none) {
        expect(false, "a FORCE frame does not decode");
        continue;
      }
      if (fm.status & can::force_stale) {
        ++stale_forces;
        continue;
      }
      if (pending.empty()) {
        expect(false, "a FORCE (" + std::to_string(fm.force) + " N, line " + std::to_string(i + 1) + ") with no valid DEPTH to answer");
        continue;
      }
      const Pending p = pending.front();
      pending.pop_front();
      ++answered;
      const double expected = (p.after_param ? two : one).force(p.depth).force;
      const bool close = std::fabs(fm.force - expected) <= 0.5;
      if (p.after_param && close) ++doubled;
      expect(close, "FORCE " + std::to_string(fm.force) + " N for depth " + std::to_string(p.depth) + " m, expected " +
                        std::to_string(expected));
      continue;
    }
    if (f.id != 0x300) continue;
    ++depth_frames;
    can::DepthMsg d;
    if (can::decode_depth(f, d) != can::DecodeError::none) continue;  // rejected: no answer expected
    // The counter rule (docs/can-node.md): a repeat is rejected; a step of
    // 1..kMaxCounterDelta is accepted; a larger one is rejected and the
    // expectation follows it. (No pause in the scenario restarts a sequence
    // with a new counter, so staleness needs no rule here.)
    const int step = (d.counter - last_counter) & 15;
    if (have_counter && step == 0) continue;
    if (have_counter && step > kMaxCounterDelta) {
      last_counter = d.counter;
      continue;
    }
    have_counter = true;
    last_counter = d.counter;
    pending.push_back(Pending{d.depth, param_seen});
  }
  unanswered_valid = static_cast<int>(pending.size());
  std::printf("check: %d DEPTH frames, %d answered, %d stale FORCE frames, %d after the new parameter set\n",
              depth_frames, answered, stale_forces, doubled);
  expect(depth_frames == 82, "expected 82 DEPTH frames on the bus, saw " + std::to_string(depth_frames));
  expect(answered == 78, "expected 78 answered DEPTH frames, saw " + std::to_string(answered));
  expect(unanswered_valid == 0, std::to_string(unanswered_valid) + " valid DEPTH frames got no FORCE");
  expect(stale_forces >= 5, "expected >= 5 stale-flagged FORCE frames during the 1 s pause");
  expect(doubled == 20, "expected 20 forces from the two-tooth parameter set, saw " + std::to_string(doubled));
  expect(have_status, "no STATUS frame seen");
  expect(last_status.crc_errors == 1 && last_status.dlc_errors == 1 && last_status.sequence_errors == 2,
         "STATUS counters crc/dlc/sequence = " + std::to_string(last_status.crc_errors) + "/" +
             std::to_string(last_status.dlc_errors) + "/" + std::to_string(last_status.sequence_errors) +
             ", expected 1/1/2 (the repeat and the jump; the lost frame is not an error)");
  // The soil identifier: a few estimates over the 400 ms of load-cell data
  // (100 ms period), none after it; the last near the configured soil.
  const Soil configured = [] {
    Soil soil;
    soil.cohesion = 800;
    return soil;
  }();
  constexpr double kDeg = 3.14159265358979323846 / 180.0;
  std::printf("check: %d SOIL_ESTIMATE frames, last phi %.2f deg (+- %.2f), C' %.0f Pa (+- %.0f), flags 0x%02X\n",
              estimates, last_estimate.friction_angle / kDeg, last_estimate.friction_angle_sigma / kDeg,
              last_estimate.bulk_cohesion, last_estimate.bulk_cohesion_sigma, last_estimate.flags);
  expect(estimates >= 3 && estimates <= 6, "expected 3 to 6 SOIL_ESTIMATE frames, saw " + std::to_string(estimates));
  expect(estimate_counter_breaks == 0, "SOIL_ESTIMATE counter not 0, 1, 2, ...");
  expect(last_estimate.valid && std::fabs(last_estimate.friction_angle - configured.friction_angle) < 1.0 * kDeg,
         "last SOIL_ESTIMATE phi " + std::to_string(last_estimate.friction_angle / kDeg) + " deg, expected " +
             std::to_string(configured.friction_angle / kDeg) + " +- 1");
  expect(last_status.param_set_id == 9, "STATUS param set id " + std::to_string(last_status.param_set_id) + ", expected 9");
  return failures == 0 ? 0 : 1;
}
/// The same scenario through NodeCore on a virtual clock (5 ms ticks, the
/// parameter set configured at once): what the guest should see, without a VM.
int simulate(const std::string& in_path, const std::string& out_path) {
  node::NodeConfig cfg;
  cfg.depth_timeout = 200000;
  cfg.stale_force_period = 100000;
  cfg.identifier.enabled = true;
  cfg.identifier.estimate_period = 100000;
  Soil soil;
  soil.cohesion = 800;
  node::NodeCore core(cfg);
  core.install_model(reference_model(1), 0);
  if (!core.configure_identifier(soil, Intruder{}, Options{}).ok()) return 1;
  std::ifstream in(in_path);
  std::ofstream out(out_path);
  std::string line, why;
  can::Micros next_tick = 0;
  auto emit = [&](const node::Outputs& o, can::Micros t) {
    for (int i = 0; i < o.count; ++i) out << can::format_candump_line(can::LogFrame{t, "vcan0", o.frames[i]}) << "\n";
  };
  can::LogFrame f;
  while (std::getline(in, line)) {
    if (can::parse_candump_line(line, f, why) != can::LineKind::frame) continue;
    for (; next_tick <= f.time; next_tick += 5000) emit(core.tick(next_tick), next_tick);
    out << line << "\n";
    emit(core.on_frame(f.frame, f.time), f.time);
    node::ParamRequest req;
    if (core.take_param_request(req)) {
      Modeld m;
      const ConfigResult r = Modeld::configure(req.soil, req.intruder, req.options, m);
      core.complete_param_request(req, r, m);
    }
  }
  for (can::Micros end = next_tick + 300000; next_tick <= end; next_tick += 5000) emit(core.tick(next_tick), next_tick);
  return 0;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc == 4 && std::string(argv[1]) == "simulate") return simulate(argv[2], argv[3]);
  if (argc == 3 && std::string(argv[1]) == "make-input") return make_input(argv[2]);
  if (argc == 3 && std::string(argv[1]) == "check") return check(argv[2]);
  std::fprintf(stderr, "usage: node_scenario make-input IN.log | check DUMP.log | simulate IN.log OUT.log\n");
  return 2;
}
