#include "replay/replay_engine.hpp"

#include <chrono>
#include <thread>

#include "can/codec.hpp"

namespace malt::replay {

Result run_replay(const std::vector<can::LogFrame>& input, const Modeld& initial_model, std::uint16_t set_id,
                  const EngineOptions& options) {
  Result r;
  node::NodeCore core(options.node);
  core.install_model(initial_model, set_id);
  if (input.empty()) return r;
  const can::IdConfig& ids = options.node.ids;
  can::Micros next_tick = input.front().time;
  double recorded = -1;
  const auto wall_start = std::chrono::steady_clock::now();
  const can::Micros t0 = input.front().time;

  auto emit = [&](const node::Outputs& out, can::Micros t, const can::DepthMsg* answered_depth) {
    for (int i = 0; i < out.count; ++i) {
      r.bus.push_back(can::LogFrame{t, options.interface, out.frames[i]});
      can::ForceMsg fm;
      if (out.frames[i].id != can::id_of(ids, can::Message::force) ||
          can::decode_force(out.frames[i], fm) != can::DecodeError::none)
        continue;
      if (fm.status & can::force_stale) ++r.stale_forces;
      if (fm.status != 0) ++r.flagged_forces;
      if (answered_depth != nullptr && !(fm.status & can::force_stale)) {
        ++r.answered;
        r.pairs.push_back(Pair{t, answered_depth->depth, fm.force, recorded, fm.status});
      }
    }
  };

  for (const can::LogFrame& in : input) {
    if (options.speed > 0) {  // pacing only: outputs use recorded time, never the wall clock
      const auto due = wall_start + std::chrono::microseconds(static_cast<long long>(
                                        static_cast<double>(in.time - t0) / options.speed));
      std::this_thread::sleep_until(due);
    }
    for (; next_tick <= in.time; next_tick += options.tick_period) emit(core.tick(next_tick), next_tick, nullptr);
    r.bus.push_back(in);  // inputs keep their recorded interface; the node's answers go on options.interface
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
  const can::Micros end = input.back().time + 2 * options.node.depth_timeout;
  for (; next_tick <= end; next_tick += options.tick_period) emit(core.tick(next_tick), next_tick, nullptr);
  r.counters = core.counters();
  r.recorded_latency = depth_to_force_latency(input, ids);
  return r;
}

}  // namespace malt::replay
