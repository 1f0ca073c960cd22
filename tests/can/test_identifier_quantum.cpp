// The force quanta the identifier's synthetic runs round to
// (tests/firmware/identifier_synth.hpp) are the DBC's: MEASURED_FORCE and FORCE.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "can/dbc.hpp"
#include "identifier_synth.hpp"

TEST(IdentifierQuantum, SynthRoundsToTheDbcForceScales) {
  std::ifstream in(MALT_DBC_PATH);
  std::stringstream ss;
  ss << in.rdbuf();
  std::vector<malt::can::DbcMessage> msgs;
  std::string error;
  ASSERT_TRUE(malt::can::parse_dbc(ss.str(), msgs, error)) << error;
  const malt::can::DbcSignal* measured = nullptr;
  const malt::can::DbcSignal* force = nullptr;
  for (const auto& m : msgs) {
    if (m.name == "MEASURED_FORCE") measured = m.find("MeasuredForce");
    if (m.name == "FORCE") force = m.find("Force");
  }
  ASSERT_NE(measured, nullptr);
  ASSERT_NE(force, nullptr);
  EXPECT_DOUBLE_EQ(measured->factor, malt_test::kMeasuredForceQuantum);
  EXPECT_DOUBLE_EQ(force->factor, malt_test::kForceFrameQuantum);
}
