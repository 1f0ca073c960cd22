// Processing time of one frame in the node core, per call: p50, p99, max
// over N frames. A benchmark, not a test: it prints numbers and asserts
// nothing.
//   node_frame_time [N]      (default 200000)
// Three lines:
//   node_frame_time        DEPTH in to its FORCE out (decode, checks, Eq. 4,
//                          FORCE encode), identifier off (the default);
//   node_frame_time_id     the same DEPTH frames with the identifier on;
//   node_measured_time     one MEASURED_FORCE frame (decode, counter, one
//                          identifier update() with the default 9 z0 points),
//                          each after the DEPTH it belongs to, on a push from
//                          the surface down at the DEPTH frame's 10 µm
//                          resolution, with the SOIL_ESTIMATE tick running at
//                          its default period (untimed) so that the update's
//                          outlier gate predicts as it does on a node.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "can/codec.hpp"
#include "node/node_core.hpp"

namespace {

using clock_type = std::chrono::steady_clock;

double elapsed_ns(clock_type::time_point t0, clock_type::time_point t1) {
  return std::chrono::duration<double, std::nano>(t1 - t0).count();
}

void report(const char* name, std::vector<double> ns, long extra, const char* extra_name, double clock_p50) {
  std::sort(ns.begin(), ns.end());
  auto pct = [&](double q) { return ns[static_cast<std::size_t>(q * static_cast<double>(ns.size() - 1))]; };
  std::printf("%s frames=%zu %s=%ld p50_ns=%.0f p99_ns=%.0f max_ns=%.0f clock_p50_ns=%.0f\n", name, ns.size(), extra_name,
              extra, pct(0.5), pct(0.99), ns.back(), clock_p50);
}

}  // namespace

int main(int argc, char** argv) {
  const long n = argc > 1 ? std::atol(argv[1]) : 200000;
  if (n < 1) return 2;
  malt::Modeld model;
  malt::Soil soil;
  soil.cohesion = 800;
  malt::Modeld::configure(soil, malt::Intruder{}, malt::Options{}, model);

  // The clock's own cost, measured the same way, so the reader can subtract it.
  std::vector<double> empty(static_cast<std::size_t>(n));
  for (long i = 0; i < n; ++i) {
    const auto t0 = clock_type::now();
    const auto t1 = clock_type::now();
    empty[static_cast<std::size_t>(i)] = elapsed_ns(t0, t1);
  }
  std::sort(empty.begin(), empty.end());
  const double clock_p50 = empty[empty.size() / 2];

  // DEPTH -> FORCE, identifier off.
  malt::node::NodeConfig cfg;
  malt::node::NodeCore core(cfg);
  core.install_model(model, 1);
  std::vector<malt::can::Frame> frames(64);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    malt::can::encode_depth(malt::can::DepthMsg{0.001 * static_cast<double>(i), 0.05, true, static_cast<std::uint8_t>(i & 15)},
                            frames[i]);
    frames[i].id = cfg.ids.depth_id;
  }
  std::vector<double> ns(static_cast<std::size_t>(n));
  long forces = 0;
  for (long i = 0; i < n; ++i) {
    const malt::can::Frame& f = frames[static_cast<std::size_t>(i) % frames.size()];
    const auto t0 = clock_type::now();
    const malt::node::Outputs out = core.on_frame(f, i * 1000);
    const auto t1 = clock_type::now();
    forces += out.count;
    ns[static_cast<std::size_t>(i)] = elapsed_ns(t0, t1);
  }
  report("node_frame_time", ns, forces, "forces", clock_p50);

  // DEPTH, then its MEASURED_FORCE, 1 ms apart on the node's clock; a push
  // of 0.2 m (20,000 pairs), then the identifier is configured afresh.
  malt::node::NodeConfig id_cfg;
  id_cfg.identifier.enabled = true;
  malt::node::NodeCore id_core(id_cfg);
  id_core.install_model(model, 1);
  constexpr int kPush = 20000;
  std::vector<malt::can::Frame> depth(kPush), measured(kPush);
  for (int i = 0; i < kPush; ++i) {
    const double z = 1e-5 * static_cast<double>(i + 1);
    const auto counter = static_cast<std::uint8_t>(i & 15);
    malt::can::encode_depth(malt::can::DepthMsg{z, 0.05, true, counter}, depth[static_cast<std::size_t>(i)]);
    depth[static_cast<std::size_t>(i)].id = id_cfg.ids.depth_id;
    malt::can::encode_measured_force(malt::can::MeasuredForceMsg{model.force(z).force, counter},
                                     measured[static_cast<std::size_t>(i)]);
    measured[static_cast<std::size_t>(i)].id = id_cfg.ids.measured_force_id;
  }
  std::vector<double> depth_ns(static_cast<std::size_t>(n)), measured_ns(static_cast<std::size_t>(n));
  long id_forces = 0;
  malt::node::Micros now = 0;
  for (long i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i % kPush);
    if (k == 0 && !id_core.configure_identifier(soil, malt::Intruder{}, malt::Options{}).ok()) return 1;
    now += 1000;
    auto t0 = clock_type::now();
    const malt::node::Outputs out = id_core.on_frame(depth[k], now);
    auto t1 = clock_type::now();
    id_forces += out.count;
    depth_ns[static_cast<std::size_t>(i)] = elapsed_ns(t0, t1);
    t0 = clock_type::now();
    id_core.on_frame(measured[k], now);
    t1 = clock_type::now();
    measured_ns[static_cast<std::size_t>(i)] = elapsed_ns(t0, t1);
    if (i % 5 == 4) id_core.tick(now);  // the node's 5 ms tick
  }
  const malt::node::Counters& c = id_core.counters();
  report("node_frame_time_id", depth_ns, id_forces, "forces", clock_p50);
  report("node_measured_time", measured_ns, static_cast<long>(c.measured_ok), "accepted", clock_p50);
  std::printf("node_measured_time soil_estimates=%u unpaired=%u\n", c.soil_estimates_out, c.measured_unpaired);
  return forces == n && id_forces == n && c.measured_ok == static_cast<std::uint32_t>(n) ? 0 : 1;
}
