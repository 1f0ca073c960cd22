// Codec round trips, CRC, scaling and rejection of malformed frames.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "can/codec.hpp"
#include "can/crc8.hpp"
#include "can/ids.hpp"

using namespace malt::can;

TEST(Crc, CheckValues) {
  const char* s = "123456789";
  EXPECT_EQ(crc8_j1850(reinterpret_cast<const std::uint8_t*>(s), 9), 0x4B);
  EXPECT_EQ(crc16_ccitt(reinterpret_cast<const std::uint8_t*>(s), 9), 0x29B1);
}

TEST(Codec, DepthRoundTripAtResolution) {
  for (double z : {-1.0, 0.0, 0.00001, 0.0123456, 1.5, 83.0}) {
    DepthMsg in{z, -0.05, true, 7};
    Frame f;
    encode_depth(in, f);
    DepthMsg out;
    ASSERT_EQ(decode_depth(f, out), DecodeError::none);
    EXPECT_NEAR(out.depth, z, 0.5e-5);
    EXPECT_NEAR(out.velocity, -0.05, 0.5e-3);
    EXPECT_TRUE(out.velocity_valid);
    EXPECT_EQ(out.counter, 7);
  }
}

TEST(Codec, DepthSaturatesWithoutHittingTheNotAvailableCode) {
  Frame f;
  encode_depth(DepthMsg{-1000.0, 0, false, 0}, f);
  DepthMsg out;
  ASSERT_EQ(decode_depth(f, out), DecodeError::none);
  EXPECT_NEAR(out.depth, -83.88607, 1e-9);
  // The reserved raw value is rejected.
  set_raw(f.data, *find_signal(Message::depth, "Depth"), 0x800000);
  f.data[7] = crc8_j1850(f.data, 7);
  EXPECT_EQ(decode_depth(f, out), DecodeError::not_available);
}

TEST(Codec, ForceRoundTripAndSaturationFlag) {
  Frame f;
  bool saturated = true;
  encode_force(ForceMsg{123.5, 100.0, 23.5, 0, 3}, f, &saturated);
  EXPECT_FALSE(saturated);
  ForceMsg out;
  ASSERT_EQ(decode_force(f, out), DecodeError::none);
  EXPECT_DOUBLE_EQ(out.force, 123.5);
  EXPECT_DOUBLE_EQ(out.friction, 100.0);
  EXPECT_DOUBLE_EQ(out.cohesion, 23.5);
  EXPECT_EQ(out.counter, 3);
  encode_force(ForceMsg{1e6, 1e6, 0, 0, 0}, f, &saturated);
  EXPECT_TRUE(saturated);
  ASSERT_EQ(decode_force(f, out), DecodeError::none);
  EXPECT_DOUBLE_EQ(out.force, 32767.5);
  EXPECT_TRUE(out.status & force_saturated);
}

TEST(Codec, StatusAndParamRoundTrip) {
  Frame f;
  StatusMsg s{NodeState::stale, 13, 9, 4095, 1, 2, 3, 255};
  encode_status(s, f);
  StatusMsg o;
  ASSERT_EQ(decode_status(f, o), DecodeError::none);
  EXPECT_EQ(o.state, NodeState::stale);
  EXPECT_EQ(o.param_result, 13);
  EXPECT_EQ(o.param_set_id, 4095);
  EXPECT_EQ(o.range_errors, 255);
  ParamMsg p;
  p.index = 8;
  p.set_id_low = 0x42;
  p.value = 29.75f;
  encode_param(p, f);
  ParamMsg q;
  ASSERT_EQ(decode_param(f, q), DecodeError::none);
  EXPECT_EQ(q.index, 8);
  EXPECT_EQ(q.set_id_low, 0x42);
  EXPECT_EQ(q.value, 29.75f);
  // The float lands where the DBC says (bit 16, Intel float32).
  EXPECT_EQ(decode_signal(f.data, *find_signal(Message::param, "TipHalfAngle")), 29.75);
}

TEST(Codec, MalformedFramesAreRejected) {
  Frame f;
  encode_depth(DepthMsg{0.01, 0, false, 1}, f);
  DepthMsg out;
  Frame short_frame = f;
  short_frame.dlc = 7;
  EXPECT_EQ(decode_depth(short_frame, out), DecodeError::dlc);
  Frame remote = f;
  remote.rtr = true;
  EXPECT_EQ(decode_depth(remote, out), DecodeError::rtr);
  for (int byte = 0; byte < 8; ++byte) {
    Frame bad = f;
    bad.data[byte] ^= 0x10;
    EXPECT_EQ(decode_depth(bad, out), DecodeError::crc) << byte;
  }
}

TEST(Ids, J1939IdsCarryPriorityPgnAndSourceAddress) {
  IdConfig c;
  c.j1939 = true;
  c.priority = 3;
  c.source_address = 0x42;
  Frame f;
  address_tx(c, Message::force, f);
  EXPECT_TRUE(f.extended);
  EXPECT_EQ(f.id, (3U << 26) | (0xFF11U << 8) | 0x42U);
  EXPECT_EQ(pgn_of(f.id), 0xFF11U);
  Frame depth;
  depth.extended = true;
  depth.id = (6U << 26) | (0xFF10U << 8) | 0x21U;
  EXPECT_EQ(classify_rx(c, depth), Message::depth);
  c.peer_address = 0x22;
  EXPECT_FALSE(classify_rx(c, depth).has_value());
  depth.extended = false;
  EXPECT_FALSE(classify_rx(IdConfig{}, depth).has_value());
}
