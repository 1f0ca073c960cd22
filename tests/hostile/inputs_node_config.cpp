// Hostile inputs (issue 19, item 11): node configurations that used to
// start a node that misbehaved are refused with file:line and key: two
// messages on one id or PGN, and an interface name the kernel would cut to
// a different interface's.
#include <gtest/gtest.h>

#include <string>

#include "can/socketcan.hpp"
#include "node/node_config.hpp"

namespace {
using malt::node::FileConfig;
using malt::node::parse_node_config;

std::string refusal(const std::string& text) {
  FileConfig c;
  std::string error;
  EXPECT_FALSE(parse_node_config(text, "node.toml", c, error)) << "accepted:\n" << text;
  return error;
}
bool starts_with(const std::string& s, const std::string& head) { return s.rfind(head, 0) == 0; }

TEST(InputsNodeConfig, ClashingElevenBitIdsAreRefused) {
  std::string e = refusal("[can]\ndepth_id = 0x301\n");  // = the default force_id
  EXPECT_TRUE(starts_with(e, "node.toml:2: can.depth_id = 0x301 is also can.force_id: each message needs its own id"))
      << e;
  e = refusal("[can]\nforce_id = 0x310\nstatus_id = 0x303\n");  // = the default param_id
  EXPECT_TRUE(starts_with(e, "node.toml:3: can.status_id = 0x303 is also can.param_id")) << e;
  // The load cell's fixed MEASURED_FORCE id counts too.
  e = refusal("[can]\n\nparam_id = 0x304\n");
  EXPECT_TRUE(starts_with(e, "node.toml:3: can.param_id = 0x304 is also MEASURED_FORCE (fixed)")) << e;
}

TEST(InputsNodeConfig, ClashingPgnsAreRefused) {
  const std::string e = refusal("[can]\nid_format = \"j1939\"\n[j1939]\ndepth_pgn = 0xFF20\nstatus_pgn = 0xFF13\n");
  EXPECT_TRUE(starts_with(e, "node.toml:5: j1939.status_pgn = 0xFF13 is also j1939.param_pgn: each message needs its "
                             "own PGN"))
      << e;
  // In 11-bit mode the J1939 section is not used: its PGNs may be anything.
  FileConfig c;
  std::string error;
  EXPECT_TRUE(parse_node_config("[j1939]\nstatus_pgn = 0xFF13\n", "node.toml", c, error)) << error;
}

// strncpy into ifr_name cut "vcan0-but-much-longer" to 15 characters: a
// different interface, perhaps one that exists.
TEST(InputsNodeConfig, AnInterfaceNameLongerThanTheKernelTakesIsRefused) {
  std::string e = refusal("[can]\ninterface = \"vcan0_and_more_16\"\n");
  EXPECT_TRUE(starts_with(e, "node.toml:2: can.interface must be 1 to 15 characters (IFNAMSIZ - 1), got 17")) << e;
  e = refusal("[can]\ninterface = \"\"\n");
  EXPECT_TRUE(starts_with(e, "node.toml:2: can.interface must be 1 to 15 characters")) << e;
  FileConfig c;
  std::string error;
  EXPECT_TRUE(parse_node_config("[can]\ninterface = \"can_fifteen_chr\"\n", "node.toml", c, error)) << error;
  // The socket wrapper refuses it too (HIL and the latency probe use it
  // without a configuration file), and says retrying cannot help.
  malt::can::SocketCanBus bus;
  EXPECT_FALSE(bus.open("vcan0_and_more_16", {}, error));
  EXPECT_NE(error.find("must be 1 to 15 characters"), std::string::npos) << error;
  EXPECT_EQ(bus.last_failure(), malt::can::OpenFailure::fatal);
}

}  // namespace
