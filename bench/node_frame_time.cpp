// Processing time of one DEPTH frame in the node core (decode, checks,
// Eq. 4, FORCE encode), per call: p50, p99, max over N frames. A benchmark,
// not a test: it prints numbers and asserts nothing.
//   node_frame_time [N]      (default 200000)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "can/codec.hpp"
#include "node/node_core.hpp"

int main(int argc, char** argv) {
  const long n = argc > 1 ? std::atol(argv[1]) : 200000;
  malt::node::NodeConfig cfg;
  malt::Modeld model;
  malt::Soil soil;
  soil.cohesion = 800;
  malt::Modeld::configure(soil, malt::Intruder{}, malt::Options{}, model);
  malt::node::NodeCore core(cfg);
  core.install_model(model, 1);
  std::vector<malt::can::Frame> frames(64);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    malt::can::encode_depth(malt::can::DepthMsg{0.001 * static_cast<double>(i), 0.05, true, static_cast<std::uint8_t>(i & 15)},
                            frames[i]);
    frames[i].id = 0x300;
  }
  std::vector<double> ns(static_cast<std::size_t>(n));
  long forces = 0;
  using clock = std::chrono::steady_clock;
  for (long i = 0; i < n; ++i) {
    const malt::can::Frame& f = frames[static_cast<std::size_t>(i) % frames.size()];
    const auto t0 = clock::now();
    const malt::node::Outputs out = core.on_frame(f, i * 1000);
    const auto t1 = clock::now();
    forces += out.count;
    ns[static_cast<std::size_t>(i)] = std::chrono::duration<double, std::nano>(t1 - t0).count();
  }
  // The clock's own cost, measured the same way, so the reader can subtract it.
  std::vector<double> empty(static_cast<std::size_t>(n));
  for (long i = 0; i < n; ++i) {
    const auto t0 = clock::now();
    const auto t1 = clock::now();
    empty[static_cast<std::size_t>(i)] = std::chrono::duration<double, std::nano>(t1 - t0).count();
  }
  std::sort(ns.begin(), ns.end());
  std::sort(empty.begin(), empty.end());
  auto pct = [](const std::vector<double>& v, double q) { return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))]; };
  std::printf("node_frame_time frames=%ld forces=%ld p50_ns=%.0f p99_ns=%.0f max_ns=%.0f clock_p50_ns=%.0f\n", n, forces,
              pct(ns, 0.5), pct(ns, 0.99), ns.back(), pct(empty, 0.5));
  return forces == n ? 0 : 1;
}
