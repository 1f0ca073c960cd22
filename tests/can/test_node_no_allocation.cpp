// The node's steady-state work (DEPTH in, FORCE out, ticks, STATUS, PARAM
// assembly and the model swap, MEASURED_FORCE into the soil identifier and
// SOIL_ESTIMATE out) touches no heap: counted, asserted zero.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "node_test_helpers.hpp"

namespace {
std::atomic<long> g_allocations{0};
std::atomic<bool> g_counting{false};
}  // namespace

extern "C" void* __libc_malloc(std::size_t);
void* operator new(std::size_t n) {
  if (g_counting) ++g_allocations;
  if (void* p = __libc_malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
extern "C" void* malloc(std::size_t n) {
  if (g_counting) ++g_allocations;
  return __libc_malloc(n);
}

TEST(NodeNoAllocation, SteadyStateLoopWork) {
  using namespace malt;
  node::NodeConfig cfg;
  cfg.identifier.enabled = true;
  cfg.identifier.estimate_period = 4000;
  Modeld model;
  ASSERT_TRUE(Modeld::configure(Soil{}, Intruder{}, Options{}, model).ok());
  node::NodeCore core(cfg);
  core.install_model(model, 1);
  ASSERT_TRUE(core.configure_identifier(Soil{}, Intruder{}, Options{}).ok());
  float v[18];
  node_test::param_values(Soil{}, Intruder{}, Options{}, v);
  can::Frame params[19];
  const int n = node_test::param_frames(2, v, params);
  can::Frame depths[16];
  can::Frame loads[16];
  for (int i = 0; i < 16; ++i) {
    depths[i] = node_test::depth_frame(0.001 * i, static_cast<std::uint8_t>(i));
    can::encode_measured_force(can::MeasuredForceMsg{10.0 * i, static_cast<std::uint8_t>(i)}, loads[i]);
    can::address_tx(cfg.ids, can::Message::measured_force, loads[i]);
  }
  long forces = 0;
  g_allocations = 0;
  g_counting = true;
  for (int round = 0; round < 50; ++round) {
    for (int i = 0; i < 16; ++i) {
      forces += core.on_frame(depths[i], round * 16000 + i * 1000).count;
      core.on_frame(loads[i], round * 16000 + i * 1000 + 100);
      forces += core.tick(round * 16000 + i * 1000 + 500).count;
    }
  }
  for (int i = 0; i < n; ++i) core.on_frame(params[i], 900000);
  node::ParamRequest req;
  const bool pending = core.take_param_request(req);
  Modeld fresh;
  const ConfigResult r = Modeld::configure(req.soil, req.intruder, req.options, fresh);
  core.complete_param_request(req, r, fresh);
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 0);
  EXPECT_TRUE(pending);
  EXPECT_GT(forces, 800);
  EXPECT_EQ(core.param_set_id(), 2);
  EXPECT_EQ(core.counters().measured_ok, 800u);
  EXPECT_GT(core.counters().soil_estimates_out, 100u);
}
