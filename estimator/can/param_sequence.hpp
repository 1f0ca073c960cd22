// The sender's side of PARAM: a soil/intruder/options set as the frame
// sequence the node accepts (begin, 17 fields, commit with CRC-16). What a
// machine controller or a configuration tool sends; replay examples and
// tests use it too.
#pragma once
#include <cstdint>

#include "can/frame.hpp"
#include "can/ids.hpp"
#include "malt/params.hpp"

namespace malt::can {

constexpr int kParamSequenceFrames = 19;

/// The 17 PARAM field values, v[1..17] (bus units: degrees for angles).
void param_values(const Soil& s, const Intruder& t, const Options& o, float* v) noexcept;

/// Writes the sequence for fields v[1..17] into out[0..18]; returns 19.
int encode_param_sequence(const IdConfig& ids, std::uint16_t set_id, const float* v, Frame* out) noexcept;

}  // namespace malt::can
