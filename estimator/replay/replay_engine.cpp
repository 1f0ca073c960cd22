#include "replay/replay_engine.hpp"

#include <chrono>
#include <thread>

#include "can/codec.hpp"

namespace malt::replay {
namespace {

/// Keeps the outputs in the Result (small replays, tests).
class MemorySink : public Sink {
 public:
  explicit MemorySink(Result& r) : r_(r) {}
  bool bus(const can::LogFrame& frame) override {
    r_.bus.push_back(frame);
    return true;
  }
  bool pair(const Pair& pair) override {
    r_.pairs.push_back(pair);
    return true;
  }

 private:
  Result& r_;
};

}  // namespace

Result run_replay(const std::vector<can::LogFrame>& input, const Modeld& initial_model, std::uint16_t set_id,
                  const EngineOptions& options) {
  Result r;
  MemorySink sink(r);
  const Result streamed = run_replay(input, initial_model, set_id, options, sink);
  std::vector<can::LogFrame> bus = std::move(r.bus);
  std::vector<Pair> pairs = std::move(r.pairs);
  r = streamed;
  r.bus = std::move(bus);
  r.pairs = std::move(pairs);
  return r;
}

Result run_replay(const std::vector<can::LogFrame>& input, const Modeld& initial_model, std::uint16_t set_id,
                  const EngineOptions& options, Sink& sink) {
  Result r;
  node::NodeCore core(options.node);
  core.install_model(initial_model, set_id);
  if (options.node.identifier.enabled) {  // as malt-can-node does at start
    r.identifier_config = core.configure_identifier(options.soil, options.intruder, options.model_options);
    r.identifier_on = r.identifier_config.ok();
  }
  r.configured_soil = options.soil;
  r.configured_bulk_cohesion = initial_model.configured() ? initial_model.coefficients().bulk_cohesion : 0.0;
  if (input.empty()) return r;
  const can::IdConfig& ids = options.node.ids;
  const can::Frame soil_probe = [&] {
    can::Frame f;
    can::address_tx(ids, can::Message::soil_estimate, f);
    return f;
  }();
  auto note_soil = [&](const can::LogFrame& f, SoilEstimates& seen) {
    if (f.frame.extended != soil_probe.extended ||
        (ids.j1939 ? can::pgn_of(f.frame.id) != can::pgn_of(soil_probe.id) : f.frame.id != soil_probe.id))
      return;
    can::SoilEstimateMsg m;
    if (can::decode_soil_estimate(f.frame, m) != can::DecodeError::none) {
      ++seen.undecodable;
      return;
    }
    ++seen.frames;
    seen.last = m;
    seen.last_time = f.time;
  };
  const can::Micros period = options.tick_period > 0 ? options.tick_period : 5000;
  can::Micros next_tick = input.front().time;
  double recorded = -1;
  const auto wall_start = std::chrono::steady_clock::now();
  const can::Micros t0 = input.front().time;

  auto put = [&](const can::LogFrame& f) {
    if (r.stopped) return;
    ++r.bus_frames;
    if (!sink.bus(f)) r.stopped = true;
  };
  auto emit = [&](const node::Outputs& out, can::Micros t, const can::DepthMsg* answered_depth) {
    for (int i = 0; i < out.count; ++i) {
      put(can::LogFrame{t, options.interface, out.frames[i]});
      note_soil(can::LogFrame{t, options.interface, out.frames[i]}, r.replayed_soil);
      can::ForceMsg fm;
      if (out.frames[i].id != can::id_of(ids, can::Message::force) ||
          can::decode_force(out.frames[i], fm) != can::DecodeError::none)
        continue;
      if (fm.status & can::force_stale) ++r.stale_forces;
      if (fm.status != 0) ++r.flagged_forces;
      if (answered_depth != nullptr && !(fm.status & can::force_stale)) {
        ++r.answered;
        const Pair p{t, answered_depth->depth, fm.force, recorded, fm.status};
        if (p.recorded >= 0) {
          r.compared_recorded.push_back(p.recorded);
          r.compared_predicted.push_back(p.predicted);
        }
        ++r.pair_count;
        if (!r.stopped && !sink.pair(p)) r.stopped = true;
      }
    }
  };
  // Ticks up to `until`, never through more than max_gap of silence: the
  // clock jumps the rest (a forged or damaged timestamp cannot make it step
  // through years 5 ms at a time).
  auto tick_until = [&](can::Micros until) {
    if (until - next_tick > options.max_gap) {
      ++r.clock_jumps;
      const can::Micros skipped = (until - options.max_gap - next_tick) / period + 1;
      next_tick += skipped * period;
    }
    for (; next_tick <= until && !r.stopped; next_tick += period) emit(core.tick(next_tick), next_tick, nullptr);
  };

  for (const can::LogFrame& in : input) {
    if (r.stopped) break;
    if (options.speed > 0) {  // pacing only: outputs use recorded time, never the wall clock
      const auto due = wall_start + std::chrono::microseconds(static_cast<long long>(
                                        static_cast<double>(in.time - t0) / options.speed));
      std::this_thread::sleep_until(due);
    }
    tick_until(in.time);
    put(in);  // inputs keep their recorded interface; the node's answers go on options.interface
    note_soil(in, r.recorded_soil);
    const auto kind = can::classify_rx(ids, in.frame);
    can::MeasuredForceMsg measured;
    if (!kind && in.frame.id == can::id_of(ids, can::Message::measured_force) &&
        in.frame.extended == ids.j1939 && can::decode_measured_force(in.frame, measured) == can::DecodeError::none) {
      recorded = measured.force;
    }
    can::DepthMsg depth;
    const bool is_depth = kind && *kind == can::Message::depth &&
                          can::decode_depth(in.frame, depth) == can::DecodeError::none;
    if (kind && *kind == can::Message::depth) ++r.depth_frames;
    emit(core.on_frame(in.frame, in.time), in.time, is_depth ? &depth : nullptr);
    node::ParamRequest req;
    if (core.take_param_request(req)) {  // configured at once: deterministic
      Modeld m;
      const ConfigResult cr = Modeld::configure(req.soil, req.intruder, req.options, m);
      core.complete_param_request(req, cr, m);
    }
  }
  // Let the node see the silence after the last frame (stale handling).
  if (!r.stopped) tick_until(input.back().time + 2 * options.node.depth_timeout);
  r.counters = core.counters();
  r.recorded_latency = depth_to_force_latency(input, ids);
  return r;
}

}  // namespace malt::replay
