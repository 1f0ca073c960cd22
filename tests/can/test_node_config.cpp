// The node's TOML configuration: defaults, every section, and errors that
// name the key and the line.
#include <gtest/gtest.h>

#include "node/node_config.hpp"

using malt::node::FileConfig;
using malt::node::parse_node_config;

namespace {
std::string parse_error(const std::string& text) {
  FileConfig c;
  std::string error;
  EXPECT_FALSE(parse_node_config(text, "node.toml", c, error)) << text;
  return error;
}
}  // namespace

TEST(NodeConfig, FullFileParses) {
  const std::string text = R"(
[can]
interface = "can1"
id_format = "j1939"
[j1939]
priority = 3
source_address = 0x42
depth_pgn = 0xFF20
[timing]
depth_timeout_ms = 50
status_period_ms = 200
stale_policy = "stop"
[process]
lock_memory = true
realtime_priority = 40
lcm_url = "memq://"
[soil]
friction_angle_deg = 25.0
cohesion = 200
grain_friction = 0.2
[intruder]
shape = "triangular_prism"
tip_half_angle_deg = 45
base_half_width = 0.0375
prism_length = 0.075
tooth_count = 5
[model]
failure_mode = "punching"
accuracy = "fast"
param_set_id = 12
)";
  FileConfig c;
  std::string error;
  ASSERT_TRUE(parse_node_config(text, "node.toml", c, error)) << error;
  EXPECT_EQ(c.process.interface, "can1");
  EXPECT_TRUE(c.node.ids.j1939);
  EXPECT_EQ(c.node.ids.priority, 3);
  EXPECT_EQ(c.node.ids.source_address, 0x42);
  EXPECT_EQ(c.node.ids.depth_pgn, 0xFF20);
  EXPECT_EQ(c.node.depth_timeout, 50000);
  EXPECT_EQ(c.node.stale_policy, malt::node::StalePolicy::stop);
  EXPECT_TRUE(c.process.lock_memory);
  EXPECT_NEAR(c.soil.friction_angle, 25 * malt::limits::deg, 1e-12);
  EXPECT_EQ(c.intruder.shape, malt::Shape::triangular_prism);
  EXPECT_EQ(c.intruder.tooth_count, 5);
  EXPECT_EQ(c.options.failure_mode, malt::FailureMode::punching);
  EXPECT_EQ(c.options.accuracy, malt::Accuracy::fast);
  EXPECT_EQ(c.param_set_id, 12);
}

TEST(NodeConfig, EmptyFileGivesDefaults) {
  FileConfig c;
  std::string error;
  ASSERT_TRUE(parse_node_config("", "node.toml", c, error)) << error;
  EXPECT_EQ(c.process.interface, "vcan0");
  EXPECT_EQ(c.node.ids.depth_id, 0x300u);
}

TEST(NodeConfig, ErrorsNameTheKeyAndTheLine) {
  EXPECT_EQ(parse_error("[timing]\n\ndepth_timeout_ms = -5\n").rfind("node.toml:3: timing.depth_timeout_ms", 0), 0u);
  EXPECT_NE(parse_error("[can]\ndepth_id = 0x800\n").find("node.toml:2: can.depth_id must be in"), std::string::npos);
  EXPECT_NE(parse_error("[can]\nid_format = \"j1938\"\n").find("can.id_format must be one of standard, j1939"),
            std::string::npos);
  EXPECT_NE(parse_error("[soil]\nfriction_angle_deg = \"steep\"\n").find("node.toml:2: soil.friction_angle_deg must be a number"),
            std::string::npos);
  EXPECT_NE(parse_error("[soil]\nfriction_angle_deg = nan\n").find("soil.friction_angle_deg"), std::string::npos);
  EXPECT_NE(parse_error("[intruder]\ntip_half_angle_deg = 90\n").find("node.toml:2: intruder.tip_half_angle_deg"),
            std::string::npos);
  EXPECT_NE(parse_error("[intruder]\ntooth_cnt = 3\n").find("node.toml:2: intruder.tooth_cnt is not a known key"),
            std::string::npos);
  EXPECT_NE(parse_error("[can\ninterface = 1\n").find("node.toml:1:"), std::string::npos);  // syntax error
  EXPECT_NE(parse_error("[# not a table\n").find("node.toml:1:"), std::string::npos);  // found by the fuzzer
  EXPECT_NE(parse_error("[process]\nreconnect_min_s = 2\nreconnect_max_s = 1\n").find("process.reconnect_max_s"),
            std::string::npos);
}

TEST(NodeConfig, TheCounterStepIsReadAndBounded) {
  FileConfig c;
  std::string error;
  ASSERT_TRUE(parse_node_config("[can]\nmax_counter_delta = 4\n", "node.toml", c, error)) << error;
  EXPECT_EQ(c.node.max_counter_delta, 4);
  ASSERT_TRUE(parse_node_config("", "node.toml", c, error)) << error;
  EXPECT_EQ(c.node.max_counter_delta, malt::node::kDefaultMaxCounterDelta);
  EXPECT_EQ(parse_error("[can]\nmax_counter_delta = 0\n").rfind("node.toml:2: can.max_counter_delta must be in [1, 7]", 0),
            0U);
  EXPECT_EQ(parse_error("[can]\nmax_counter_delta = 8\n").rfind("node.toml:2: can.max_counter_delta must be in [1, 7]", 0),
            0U);
}

TEST(NodeConfig, TheModelHasTheFinalWord) {
  // Each value is in range alone, but punching with cohesion needs μ_gg > 0.
  const std::string e =
      parse_error("[soil]\ncohesion = 100\ngrain_friction = 0\n[model]\nfailure_mode = \"punching\"\n");
  EXPECT_NE(e.find("soil.grain_friction"), std::string::npos);
}

TEST(NodeConfig, TheShippedExampleParses) {
  malt::node::FileConfig c;
  std::string error;
  ASSERT_TRUE(malt::node::load_node_config(MALT_EXAMPLE_CONFIG, c, error)) << error;
  EXPECT_EQ(c.process.interface, "can0");
  EXPECT_EQ(c.soil.cohesion, 800.0);
}
