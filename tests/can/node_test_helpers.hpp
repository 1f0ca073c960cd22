// Frames a test machine would send the node.
#pragma once
#include <cstring>

#include "can/codec.hpp"
#include "can/crc8.hpp"
#include "can/ids.hpp"
#include "can/param_sequence.hpp"
#include "node/node_core.hpp"

namespace node_test {

inline malt::can::Frame depth_frame(double z, std::uint8_t counter, const malt::can::IdConfig& ids = {}) {
  malt::can::Frame f;
  malt::can::encode_depth(malt::can::DepthMsg{z, 0.05, true, counter}, f);
  f.id = malt::can::id_of(ids, malt::can::Message::depth);
  f.extended = ids.j1939;
  return f;
}

/// The 17 PARAM field values of a soil/intruder (bus units: degrees).
inline void param_values(const malt::Soil& s, const malt::Intruder& t, const malt::Options& o, float* v) {
  malt::can::param_values(s, t, o, v);
}

/// The whole PARAM sequence: begin, 17 fields, commit (19 frames), 11-bit ids.
inline int param_frames(std::uint16_t set_id, const float* v, malt::can::Frame* out, bool corrupt_crc = false) {
  using namespace malt::can;
  const int n = encode_param_sequence(IdConfig{}, set_id, v, out);
  if (corrupt_crc) {  // a commit whose CRC-16 does not match the fields
    ParamMsg commit;
    decode_param(out[n - 1], commit);
    commit.crc16 = static_cast<std::uint16_t>(commit.crc16 ^ 1);
    encode_param(commit, out[n - 1]);
  }
  return n;
}

}  // namespace node_test
