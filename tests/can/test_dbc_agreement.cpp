// The DBC in msgs/can and the codec's signal table must say the same thing.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "can/dbc.hpp"
#include "can/ids.hpp"
#include "can/signals.hpp"

namespace {
std::vector<malt::can::DbcMessage> load() {
  std::ifstream in(MALT_DBC_PATH);
  std::stringstream ss;
  ss << in.rdbuf();
  std::vector<malt::can::DbcMessage> msgs;
  std::string error;
  EXPECT_TRUE(malt::can::parse_dbc(ss.str(), msgs, error)) << error;
  return msgs;
}
}  // namespace

TEST(DbcAgreement, EveryCodecSignalIsInTheDbcWithTheSameLayoutAndScaling) {
  const auto msgs = load();
  ASSERT_EQ(msgs.size(), 6u);
  const malt::can::IdConfig ids;  // the DBC shows the default 11-bit ids
  std::size_t n = 0;
  const malt::can::Signal* table = malt::can::signal_table(&n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& s = table[i];
    const malt::can::DbcMessage* msg = nullptr;
    for (const auto& m : msgs)
      if (m.name == malt::can::message_name(s.message)) msg = &m;
    ASSERT_NE(msg, nullptr) << malt::can::message_name(s.message);
    EXPECT_EQ(msg->id, malt::can::id_of(ids, s.message)) << msg->name;
    EXPECT_EQ(msg->dlc, malt::can::message_dlc(s.message));
    const auto* d = msg->find(s.name);
    ASSERT_NE(d, nullptr) << msg->name << "." << s.name << " missing in the DBC";
    EXPECT_EQ(d->start, s.start) << s.name;
    EXPECT_EQ(d->length, s.length) << s.name;
    EXPECT_TRUE(d->little_endian) << s.name;
    EXPECT_EQ(d->is_float, s.is_float) << s.name;
    if (!s.is_float) {
      EXPECT_EQ(d->is_signed, s.is_signed) << s.name;
    }
    EXPECT_DOUBLE_EQ(d->factor, s.factor) << s.name;
    EXPECT_DOUBLE_EQ(d->offset, s.offset) << s.name;
    EXPECT_DOUBLE_EQ(d->min, s.min) << s.name;
    EXPECT_DOUBLE_EQ(d->max, s.max) << s.name;
    EXPECT_EQ(d->unit, s.unit) << s.name;
    EXPECT_EQ(d->mux, s.mux) << s.name;
  }
}

TEST(DbcAgreement, TheDbcHasNoSignalTheCodecIgnores) {
  for (const auto& m : load()) {
    for (const auto& d : m.signals) {
      bool found = false;
      std::size_t n = 0;
      const malt::can::Signal* table = malt::can::signal_table(&n);
      for (std::size_t i = 0; i < n; ++i)
        found = found || (m.name == malt::can::message_name(table[i].message) && d.name == table[i].name);
      EXPECT_TRUE(found) << m.name << "." << d.name << " is in the DBC but not in the codec";
    }
  }
}

TEST(DbcAgreement, ParserRejectsAMalformedLineWithItsNumber) {
  std::vector<malt::can::DbcMessage> msgs;
  std::string error;
  EXPECT_FALSE(malt::can::parse_dbc("VERSION \"\"\nBO_ 768 DEPTH: 8 X\n SG_ Depth : 0|24@1- (bad\n", msgs, error));
  EXPECT_NE(error.find("line 3"), std::string::npos);
}
