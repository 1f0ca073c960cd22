#include "can/param_sequence.hpp"

#include <cstring>

#include "can/codec.hpp"
#include "can/crc8.hpp"
#include "malt/limits.hpp"

namespace malt::can {

void param_values(const Soil& s, const Intruder& t, const Options& o, float* v) noexcept {
  v[1] = static_cast<float>(s.friction_angle / limits::deg);
  v[2] = static_cast<float>(s.grain_density);
  v[3] = static_cast<float>(s.packing_fraction);
  v[4] = static_cast<float>(s.gravity);
  v[5] = static_cast<float>(s.cohesion);
  v[6] = static_cast<float>(s.grain_friction);
  v[7] = static_cast<float>(t.shape);
  v[8] = static_cast<float>(t.tip_half_angle / limits::deg);
  v[9] = static_cast<float>(t.base_half_width);
  v[10] = static_cast<float>(t.prism_length);
  v[11] = static_cast<float>(t.body_length);
  v[12] = static_cast<float>(t.interface_friction);
  v[13] = static_cast<float>(t.tooth_count);
  v[14] = static_cast<float>(o.failure_mode);
  v[15] = static_cast<float>(o.cohesion_rule);
  v[16] = o.interface_friction ? 1.0f : 0.0f;
  v[17] = static_cast<float>(o.accuracy);
}

int encode_param_sequence(const IdConfig& ids, std::uint16_t set_id, const float* v, Frame* out) noexcept {
  int n = 0;
  auto push = [&](const ParamMsg& p) {
    encode_param(p, out[n]);
    address_tx(ids, Message::param, out[n]);
    ++n;
  };
  ParamMsg begin;
  begin.index = kParamBegin;
  begin.set_id_low = static_cast<std::uint8_t>(set_id & 0xFF);
  begin.set_id = set_id;
  begin.version = kParamFormatVersion;
  begin.field_count = kParamFieldCount;
  push(begin);
  std::uint8_t bytes[4 * kParamFieldCount];  // the commit's CRC-16 covers the raw float32 fields
  for (int i = 1; i <= kParamFieldCount; ++i) {
    ParamMsg p;
    p.index = static_cast<std::uint8_t>(i);
    p.set_id_low = begin.set_id_low;
    p.value = v[i];
    push(p);
    std::uint32_t bits;
    std::memcpy(&bits, &v[i], 4);
    for (int b = 0; b < 4; ++b) bytes[4 * (i - 1) + b] = static_cast<std::uint8_t>(bits >> (8 * b));
  }
  ParamMsg commit;
  commit.index = kParamCommit;
  commit.set_id_low = begin.set_id_low;
  commit.set_id = set_id;
  commit.crc16 = crc16_ccitt(bytes, sizeof bytes);
  push(commit);
  return n;
}

}  // namespace malt::can
