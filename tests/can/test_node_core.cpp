// NodeCore behaviour: one FORCE per valid DEPTH, stale handling, every
// rejection counted with the last good state kept, PARAM sets swapped whole.
#include <gtest/gtest.h>

#include <cmath>

#include "node_test_helpers.hpp"

using namespace malt;
using namespace malt::node;
using node_test::depth_frame;

namespace {
struct NodeFixture : ::testing::Test {
  NodeConfig config;
  Modeld model;
  void SetUp() override {
    Soil soil;
    soil.cohesion = 800;
    ASSERT_TRUE(Modeld::configure(soil, Intruder{}, Options{}, model).ok());
  }
  NodeCore make() {
    NodeCore core(config);
    core.install_model(model, 7);
    return core;
  }
  static can::ForceMsg force_of(const Outputs& out, int i = 0) {
    can::ForceMsg m;
    EXPECT_EQ(can::decode_force(out.frames[i], m), can::DecodeError::none);
    return m;
  }
  static can::StatusMsg status_of(const Outputs& out) {
    can::StatusMsg s;
    for (int i = 0; i < out.count; ++i)
      if (out.frames[i].id == 0x302) {
        EXPECT_EQ(can::decode_status(out.frames[i], s), can::DecodeError::none);
      }
    return s;
  }
};
}  // namespace

TEST_F(NodeFixture, EachValidDepthGivesOneForceInTheSameCall) {
  NodeCore core = make();
  for (int i = 0; i < 20; ++i) {
    const double z = 0.002 * (i + 1);
    const Outputs out = core.on_frame(depth_frame(z, static_cast<std::uint8_t>(i & 15)), 1000 * i);
    ASSERT_EQ(out.count, 1);
    EXPECT_EQ(out.frames[0].id, 0x301u);
    const auto f = force_of(out);
    EXPECT_NEAR(f.force, model.force(std::round(z * 1e5) / 1e5).force, 0.25 + 1e-9);
    EXPECT_NEAR(f.friction + f.cohesion, f.force, 0.5 + 1e-9);
    EXPECT_EQ(f.counter, i & 15);
    EXPECT_EQ(f.status, 0);
  }
  EXPECT_EQ(core.counters().depth_ok, 20u);
}

TEST_F(NodeFixture, WrongDlcBadCrcAndNotAvailableAreRejectedAndCounted) {
  NodeCore core = make();
  ASSERT_EQ(core.on_frame(depth_frame(0.01, 0), 0).count, 1);
  can::Frame bad = depth_frame(0.02, 1);
  bad.dlc = 6;
  EXPECT_EQ(core.on_frame(bad, 1000).count, 0);
  bad = depth_frame(0.02, 1);
  bad.data[2] ^= 1;
  EXPECT_EQ(core.on_frame(bad, 2000).count, 0);
  bad = depth_frame(0.02, 1);
  can::set_raw(bad.data, *can::find_signal(can::Message::depth, "Depth"), 0x800000);
  bad.data[7] = can::crc8_j1850(bad.data, 7);
  EXPECT_EQ(core.on_frame(bad, 3000).count, 0);
  EXPECT_EQ(core.counters().dlc_errors, 1u);
  EXPECT_EQ(core.counters().crc_errors, 1u);
  EXPECT_EQ(core.counters().range_errors, 1u);
  // The last good state is kept and the sequence continues.
  EXPECT_DOUBLE_EQ(core.last_depth(), 0.01);
  EXPECT_EQ(core.on_frame(depth_frame(0.02, 1), 4000).count, 1);
  // STATUS reports the counters.
  const auto s = status_of(core.tick(5000));
  EXPECT_EQ(s.dlc_errors, 1);
  EXPECT_EQ(s.crc_errors, 1);
  EXPECT_EQ(s.range_errors, 1);
  EXPECT_EQ(s.state, can::NodeState::running);
  EXPECT_EQ(s.param_set_id, 7);
}

TEST_F(NodeFixture, CounterRepeatAndJumpAreRejectedThenTheSequenceResumes) {
  NodeCore core = make();
  ASSERT_EQ(core.on_frame(depth_frame(0.01, 3), 0).count, 1);
  EXPECT_EQ(core.on_frame(depth_frame(0.011, 3), 1000).count, 0);  // repeat
  EXPECT_EQ(core.on_frame(depth_frame(0.012, 6), 2000).count, 0);  // jump 3 -> 6
  EXPECT_EQ(core.on_frame(depth_frame(0.013, 7), 3000).count, 1);  // follows the new counter
  EXPECT_EQ(core.counters().sequence_errors, 2u);
  EXPECT_EQ(core.on_frame(depth_frame(0.014, 8), 4000).count, 1);
  EXPECT_EQ(core.on_frame(depth_frame(0.015, 9), 5000).count, 1);
  EXPECT_EQ(core.on_frame(depth_frame(0.015, 10), 6000).count, 1);
  // wrap 15 -> 0
  NodeCore wrap = make();
  EXPECT_EQ(wrap.on_frame(depth_frame(0.01, 15), 0).count, 1);
  EXPECT_EQ(wrap.on_frame(depth_frame(0.01, 0), 1000).count, 1);
}

// Issue 18, item 6: one lost frame on the bus must not also cost the next,
// fresh and valid, sample. The default accepts a step of 2 and counts the
// lost frame; a repeat is still rejected.
TEST_F(NodeFixture, ASingleLostFrameCostsOnlyItselfAndIsCounted) {
  ASSERT_EQ(config.max_counter_delta, 2);
  NodeCore core = make();
  ASSERT_EQ(core.on_frame(depth_frame(0.010, 4), 0).count, 1);
  // counter 5 lost on the bus
  const Outputs out = core.on_frame(depth_frame(0.012, 6), 2000);
  ASSERT_EQ(out.count, 1);  // the fresh sample is used
  EXPECT_NEAR(force_of(out).force, model.force(0.012).force, 0.25 + 1e-9);
  EXPECT_EQ(core.counters().lost_frames, 1u);
  EXPECT_EQ(core.counters().sequence_errors, 0u);
  EXPECT_EQ(core.on_frame(depth_frame(0.013, 7), 3000).count, 1);
  EXPECT_EQ(core.on_frame(depth_frame(0.0131, 7), 3500).count, 0);  // repeat = reject
  EXPECT_EQ(core.counters().sequence_errors, 1u);
  // Two lost in a row (step 3) is beyond the default: rejected, and the
  // expectation follows it.
  EXPECT_EQ(core.on_frame(depth_frame(0.016, 10), 6000).count, 0);
  EXPECT_EQ(core.counters().sequence_errors, 2u);
  EXPECT_EQ(core.on_frame(depth_frame(0.017, 11), 7000).count, 1);
  EXPECT_EQ(core.counters().lost_frames, 1u);
  EXPECT_EQ(core.counters().depth_ok, 4u);
}

TEST_F(NodeFixture, TheAcceptedCounterStepIsConfigurable) {
  // 1: the strict rule, every gap rejected.
  config.max_counter_delta = 1;
  NodeCore strict = make();
  ASSERT_EQ(strict.on_frame(depth_frame(0.010, 0), 0).count, 1);
  EXPECT_EQ(strict.on_frame(depth_frame(0.012, 2), 2000).count, 0);
  EXPECT_EQ(strict.counters().sequence_errors, 1u);
  EXPECT_EQ(strict.counters().lost_frames, 0u);
  // 4: up to three lost in a row, each counted, across the 15 -> 0 wrap.
  config.max_counter_delta = 4;
  NodeCore loose = make();
  ASSERT_EQ(loose.on_frame(depth_frame(0.010, 13), 0).count, 1);
  EXPECT_EQ(loose.on_frame(depth_frame(0.014, 1), 4000).count, 1);  // 14, 15, 0 lost
  EXPECT_EQ(loose.counters().lost_frames, 3u);
  EXPECT_EQ(loose.on_frame(depth_frame(0.019, 6), 9000).count, 0);   // step 5
  EXPECT_EQ(loose.on_frame(depth_frame(0.019, 6), 9500).count, 0);   // and its repeat
  EXPECT_EQ(loose.counters().sequence_errors, 2u);
  EXPECT_EQ(loose.counters().lost_frames, 3u);
}

TEST_F(NodeFixture, AboveTheSurfaceIsFlaggedOutsideTheModel) {
  NodeCore core = make();
  // 83 m is within the DBC but the model holds past the body: fine, flagged outside model.
  config.depth_timeout = 100000;
  const Outputs out = core.on_frame(depth_frame(-0.5, 0), 0);
  ASSERT_EQ(out.count, 1);
  EXPECT_TRUE(force_of(out).status & can::force_outside_model);
  EXPECT_EQ(force_of(out).force, 0.0);
}

TEST_F(NodeFixture, StaleDepthFlagsForcesWhenPolicyIsFlag) {
  config.stale_policy = StalePolicy::flag;
  config.depth_timeout = 100000;
  config.stale_force_period = 50000;
  NodeCore core = make();
  core.on_frame(depth_frame(0.03, 0), 0);
  EXPECT_EQ(core.state(50000), can::NodeState::running);
  Outputs out = core.tick(150001);
  EXPECT_EQ(core.state(150001), can::NodeState::stale);
  int stale_forces = 0;
  for (int i = 0; i < out.count; ++i)
    if (out.frames[i].id == 0x301) {
      ++stale_forces;
      EXPECT_TRUE(force_of(out, i).status & can::force_stale);
      EXPECT_GT(force_of(out, i).force, 0.0);  // the last good value, flagged
    }
  EXPECT_EQ(stale_forces, 1);
  EXPECT_EQ(core.counters().timeouts, 1u);
  EXPECT_EQ(status_of(out).state, can::NodeState::stale);
  // Within the period no second stale FORCE; after it, one more.
  out = core.tick(160000);
  EXPECT_EQ(out.count, 0);
  out = core.tick(200002);
  ASSERT_GE(out.count, 1);
  // A fresh DEPTH (any counter after stale) clears it.
  out = core.on_frame(depth_frame(0.031, 9), 210000);
  ASSERT_EQ(out.count, 1);
  EXPECT_FALSE(force_of(out).status & can::force_stale);
  EXPECT_EQ(core.state(210000), can::NodeState::running);
}

TEST_F(NodeFixture, StaleDepthStopsForcesWhenPolicyIsStop) {
  config.stale_policy = StalePolicy::stop;
  NodeCore core = make();
  core.on_frame(depth_frame(0.03, 0), 0);
  for (Micros t = 100001; t < 1000000; t += 5000) {
    const Outputs out = core.tick(t);
    for (int i = 0; i < out.count; ++i) EXPECT_NE(out.frames[i].id, 0x301u);
  }
  EXPECT_EQ(core.counters().timeouts, 1u);
}

TEST_F(NodeFixture, StatusHeartbeatEveryPeriod) {
  config.status_period = 100000;
  NodeCore core = make();
  int statuses = 0;
  for (Micros t = 0; t <= 1000000; t += 5000) {
    const Outputs out = core.tick(t);
    for (int i = 0; i < out.count; ++i) statuses += out.frames[i].id == 0x302 ? 1 : 0;
  }
  EXPECT_EQ(statuses, 11);
  EXPECT_EQ(core.state(0), can::NodeState::init);
}

TEST_F(NodeFixture, ParamSetIsSwappedInWholeAfterConfiguration) {
  NodeCore core = make();
  Soil soil;
  soil.friction_angle = 25 * limits::deg;
  Intruder tool;
  tool.shape = Shape::triangular_prism;
  tool.tooth_count = 3;
  float v[18];
  node_test::param_values(soil, tool, Options{}, v);
  can::Frame frames[19];
  const int n = node_test::param_frames(42, v, frames);
  for (int i = 0; i < n; ++i) EXPECT_EQ(core.on_frame(frames[i], i).count, 0);
  ParamRequest req;
  ASSERT_TRUE(core.take_param_request(req));
  EXPECT_FALSE(core.take_param_request(req));
  EXPECT_EQ(req.set_id, 42);
  EXPECT_EQ(req.intruder.tooth_count, 3);
  EXPECT_NEAR(req.soil.friction_angle, 25 * limits::deg, 1e-6);
  // Until the driver completes it, the old model answers.
  const double old_force = core.on_frame(depth_frame(0.02, 0), 100).count ? core.last_force().force : -1;
  Modeld fresh;
  const ConfigResult r = Modeld::configure(req.soil, req.intruder, req.options, fresh);
  core.complete_param_request(req, r, fresh);
  EXPECT_EQ(core.param_set_id(), 42);
  EXPECT_EQ(core.on_frame(depth_frame(0.02, 1), 200).count, 1);
  EXPECT_NE(core.last_force().force, old_force);
  EXPECT_DOUBLE_EQ(core.last_force().force, fresh.force(0.02).force);
  EXPECT_EQ(core.counters().param_accepted, 1u);
}

TEST_F(NodeFixture, RejectedParamSetKeepsTheOldModelAndReportsWhy) {
  NodeCore core = make();
  Intruder flat;
  flat.tip_half_angle = 89.5 * limits::deg;  // beyond the model's 89° limit
  float v[18];
  node_test::param_values(Soil{}, flat, Options{}, v);
  can::Frame frames[19];
  const int n = node_test::param_frames(5, v, frames);
  for (int i = 0; i < n; ++i) core.on_frame(frames[i], i);
  ParamRequest req;
  ASSERT_TRUE(core.take_param_request(req));
  Modeld m;
  const ConfigResult r = Modeld::configure(req.soil, req.intruder, req.options, m);
  ASSERT_FALSE(r.ok());
  core.complete_param_request(req, r, m);
  EXPECT_EQ(core.param_set_id(), 7);
  EXPECT_EQ(core.last_param_result(), param_model_rejected_base + static_cast<int>(Field::tip_half_angle));
  EXPECT_EQ(core.counters().param_rejected, 1u);
  core.on_frame(depth_frame(0.02, 0), 100);
  EXPECT_DOUBLE_EQ(core.last_force().force, model.force(0.02).force);
}

TEST_F(NodeFixture, CorruptOrIncompleteParamSetsNeverReachConfiguration) {
  NodeCore core = make();
  float v[18];
  node_test::param_values(Soil{}, Intruder{}, Options{}, v);
  can::Frame frames[19];
  int n = node_test::param_frames(9, v, frames, /*corrupt_crc=*/true);
  for (int i = 0; i < n; ++i) core.on_frame(frames[i], i);
  ParamRequest req;
  EXPECT_FALSE(core.take_param_request(req));
  EXPECT_EQ(core.last_param_result(), param_crc);
  n = node_test::param_frames(9, v, frames);
  for (int i = 0; i < n; ++i)
    if (i != 5) core.on_frame(frames[i], i);  // one field lost
  EXPECT_FALSE(core.take_param_request(req));
  EXPECT_EQ(core.last_param_result(), param_incomplete);
  EXPECT_EQ(core.counters().param_rejected, 2u);
  EXPECT_EQ(core.param_set_id(), 7);
}

TEST_F(NodeFixture, J1939IdsEndToEnd) {
  config.ids.j1939 = true;
  config.ids.source_address = 0x33;
  NodeCore core = make();
  const Outputs out = core.on_frame(depth_frame(0.02, 0, config.ids), 0);
  ASSERT_EQ(out.count, 1);
  EXPECT_TRUE(out.frames[0].extended);
  EXPECT_EQ(can::pgn_of(out.frames[0].id), 0xFF11u);
  EXPECT_EQ(out.frames[0].id & 0xFF, 0x33u);
  EXPECT_EQ(core.on_frame(depth_frame(0.02, 1), 10).count, 0);  // an 11-bit frame is not ours now
  EXPECT_EQ(core.counters().ignored, 1u);
}

TEST_F(NodeFixture, BusFaultIsReported) {
  NodeCore core = make();
  core.set_bus_fault(true);
  EXPECT_EQ(status_of(core.tick(0)).state, can::NodeState::bus_fault);
}
