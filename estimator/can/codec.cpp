#include "can/codec.hpp"

#include <cstring>

#include "can/crc8.hpp"

namespace malt::can {
namespace {

// Signals by name, looked up once per call site (a function-local static:
// initialised on first use, no heap) instead of searching the table per frame.
#define MALT_SIGNAL(m, name) ([]() noexcept -> const Signal& { static const Signal* s = find_signal(m, name); return *s; }())

double get(const Frame& f, const Signal& s) noexcept { return decode_signal(f.data, s); }
std::uint64_t raw(const Frame& f, const Signal& s) noexcept { return get_raw(f.data, s); }
bool put(Frame& f, const Signal& s, double v) noexcept { return encode_signal(f.data, s, v); }
void put_raw(Frame& f, const Signal& s, std::uint64_t v) noexcept { set_raw(f.data, s, v); }

void start(Frame& f) noexcept {
  f.dlc = 8;
  f.rtr = false;
  std::memset(f.data, 0, sizeof f.data);
}

void seal(Frame& f) noexcept { f.data[7] = crc8_j1850(f.data, 7); }

DecodeError check(const Frame& f) noexcept {
  if (f.rtr) return DecodeError::rtr;
  if (f.dlc != 8) return DecodeError::dlc;
  if (crc8_j1850(f.data, 7) != f.data[7]) return DecodeError::crc;
  return DecodeError::none;
}

}  // namespace

const char* decode_error_name(DecodeError e) noexcept {
  switch (e) {
    case DecodeError::none: return "none";
    case DecodeError::rtr: return "remote frame";
    case DecodeError::dlc: return "wrong DLC";
    case DecodeError::crc: return "bad CRC";
    case DecodeError::not_available: return "value not available";
  }
  return "?";
}

void encode_depth(const DepthMsg& m, Frame& f) noexcept {
  start(f);
  put(f, MALT_SIGNAL(Message::depth, "Depth"), m.depth);
  put(f, MALT_SIGNAL(Message::depth, "Velocity"), m.velocity);
  put_raw(f, MALT_SIGNAL(Message::depth, "VelocityValid"), m.velocity_valid ? 1 : 0);
  put_raw(f, MALT_SIGNAL(Message::depth, "Counter"), m.counter & 0x0FU);
  seal(f);
}

DecodeError decode_depth(const Frame& f, DepthMsg& out) noexcept {
  const DecodeError e = check(f);
  if (e != DecodeError::none) return e;
  if (raw(f, MALT_SIGNAL(Message::depth, "Depth")) == 0x800000U) return DecodeError::not_available;
  out.depth = get(f, MALT_SIGNAL(Message::depth, "Depth"));
  out.velocity = get(f, MALT_SIGNAL(Message::depth, "Velocity"));
  out.velocity_valid = raw(f, MALT_SIGNAL(Message::depth, "VelocityValid")) != 0;
  out.counter = static_cast<std::uint8_t>(raw(f, MALT_SIGNAL(Message::depth, "Counter")));
  return DecodeError::none;
}

void encode_measured_force(const MeasuredForceMsg& m, Frame& f) noexcept {
  start(f);
  put(f, MALT_SIGNAL(Message::measured_force, "MeasuredForce"), m.force);
  put_raw(f, MALT_SIGNAL(Message::measured_force, "Counter"), m.counter & 0x0FU);
  seal(f);
}

DecodeError decode_measured_force(const Frame& f, MeasuredForceMsg& out) noexcept {
  const DecodeError e = check(f);
  if (e != DecodeError::none) return e;
  if (raw(f, MALT_SIGNAL(Message::measured_force, "MeasuredForce")) == 0xFFFFFFU) return DecodeError::not_available;
  out.force = get(f, MALT_SIGNAL(Message::measured_force, "MeasuredForce"));
  out.counter = static_cast<std::uint8_t>(raw(f, MALT_SIGNAL(Message::measured_force, "Counter")));
  return DecodeError::none;
}

namespace {
constexpr double kDegree = 3.14159265358979323846 / 180.0;
constexpr std::uint64_t kNoEstimate = 2047;  // FrictionAngle raw code
}  // namespace

bool encode_soil_estimate(const SoilEstimateMsg& m, Frame& f) noexcept {
  start(f);
  bool exact = true;
  if (m.valid) {
    exact = put(f, MALT_SIGNAL(Message::soil_estimate, "FrictionAngle"), m.friction_angle / kDegree);
    exact = put(f, MALT_SIGNAL(Message::soil_estimate, "FrictionAngleSigma"), m.friction_angle_sigma / kDegree) && exact;
    exact = put(f, MALT_SIGNAL(Message::soil_estimate, "Cohesion"), m.bulk_cohesion) && exact;
    exact = put(f, MALT_SIGNAL(Message::soil_estimate, "CohesionSigma"), m.bulk_cohesion_sigma) && exact;
  } else {
    put_raw(f, MALT_SIGNAL(Message::soil_estimate, "FrictionAngle"), kNoEstimate);
  }
  put_raw(f, MALT_SIGNAL(Message::soil_estimate, "FailureMode"), m.failure_mode & 1U);
  put_raw(f, MALT_SIGNAL(Message::soil_estimate, "EstimateStatus"), m.flags & 0x7FU);
  put_raw(f, MALT_SIGNAL(Message::soil_estimate, "Counter"), m.counter & 0x0FU);
  seal(f);
  return exact;
}

DecodeError decode_soil_estimate(const Frame& f, SoilEstimateMsg& out) noexcept {
  const DecodeError e = check(f);
  if (e != DecodeError::none) return e;
  out.valid = raw(f, MALT_SIGNAL(Message::soil_estimate, "FrictionAngle")) != kNoEstimate;
  out.friction_angle = out.valid ? get(f, MALT_SIGNAL(Message::soil_estimate, "FrictionAngle")) * kDegree : 0.0;
  out.friction_angle_sigma = get(f, MALT_SIGNAL(Message::soil_estimate, "FrictionAngleSigma")) * kDegree;
  out.bulk_cohesion = get(f, MALT_SIGNAL(Message::soil_estimate, "Cohesion"));
  out.bulk_cohesion_sigma = get(f, MALT_SIGNAL(Message::soil_estimate, "CohesionSigma"));
  out.failure_mode = static_cast<std::uint8_t>(raw(f, MALT_SIGNAL(Message::soil_estimate, "FailureMode")));
  out.flags = static_cast<std::uint8_t>(raw(f, MALT_SIGNAL(Message::soil_estimate, "EstimateStatus")));
  out.counter = static_cast<std::uint8_t>(raw(f, MALT_SIGNAL(Message::soil_estimate, "Counter")));
  return DecodeError::none;
}

void encode_force(const ForceMsg& m, Frame& f, bool* saturated) noexcept {
  start(f);
  bool exact = put(f, MALT_SIGNAL(Message::force, "Force"), m.force);
  exact = put(f, MALT_SIGNAL(Message::force, "Friction"), m.friction) && exact;
  exact = put(f, MALT_SIGNAL(Message::force, "Cohesion"), m.cohesion) && exact;
  std::uint8_t status = m.status;
  if (!exact) status = static_cast<std::uint8_t>(status | force_saturated);
  put_raw(f, MALT_SIGNAL(Message::force, "ForceStatus"), status & 0x0FU);
  put_raw(f, MALT_SIGNAL(Message::force, "Counter"), m.counter & 0x0FU);
  seal(f);
  if (saturated != nullptr) *saturated = !exact;
}

DecodeError decode_force(const Frame& f, ForceMsg& out) noexcept {
  const DecodeError e = check(f);
  if (e != DecodeError::none) return e;
  out.force = get(f, MALT_SIGNAL(Message::force, "Force"));
  out.friction = get(f, MALT_SIGNAL(Message::force, "Friction"));
  out.cohesion = get(f, MALT_SIGNAL(Message::force, "Cohesion"));
  out.status = static_cast<std::uint8_t>(raw(f, MALT_SIGNAL(Message::force, "ForceStatus")));
  out.counter = static_cast<std::uint8_t>(raw(f, MALT_SIGNAL(Message::force, "Counter")));
  return DecodeError::none;
}

void encode_status(const StatusMsg& m, Frame& f) noexcept {
  start(f);
  put_raw(f, MALT_SIGNAL(Message::status, "State"), static_cast<std::uint8_t>(m.state));
  put_raw(f, MALT_SIGNAL(Message::status, "ParamResult"), m.param_result);
  put_raw(f, MALT_SIGNAL(Message::status, "Counter"), m.counter & 0x0FU);
  put_raw(f, MALT_SIGNAL(Message::status, "ParamSetId"), m.param_set_id);
  put_raw(f, MALT_SIGNAL(Message::status, "CrcErrors"), m.crc_errors);
  put_raw(f, MALT_SIGNAL(Message::status, "SequenceErrors"), m.sequence_errors);
  put_raw(f, MALT_SIGNAL(Message::status, "DlcErrors"), m.dlc_errors);
  put_raw(f, MALT_SIGNAL(Message::status, "RangeErrors"), m.range_errors);
  seal(f);
}

DecodeError decode_status(const Frame& f, StatusMsg& out) noexcept {
  const DecodeError e = check(f);
  if (e != DecodeError::none) return e;
  out.state = static_cast<NodeState>(raw(f, MALT_SIGNAL(Message::status, "State")));
  out.param_result = static_cast<std::uint8_t>(raw(f, MALT_SIGNAL(Message::status, "ParamResult")));
  out.counter = static_cast<std::uint8_t>(raw(f, MALT_SIGNAL(Message::status, "Counter")));
  out.param_set_id = static_cast<std::uint16_t>(raw(f, MALT_SIGNAL(Message::status, "ParamSetId")));
  out.crc_errors = static_cast<std::uint8_t>(raw(f, MALT_SIGNAL(Message::status, "CrcErrors")));
  out.sequence_errors = static_cast<std::uint8_t>(raw(f, MALT_SIGNAL(Message::status, "SequenceErrors")));
  out.dlc_errors = static_cast<std::uint8_t>(raw(f, MALT_SIGNAL(Message::status, "DlcErrors")));
  out.range_errors = static_cast<std::uint8_t>(raw(f, MALT_SIGNAL(Message::status, "RangeErrors")));
  return DecodeError::none;
}

void encode_param(const ParamMsg& m, Frame& f) noexcept {
  start(f);
  put_raw(f, MALT_SIGNAL(Message::param, "ParamIndex"), m.index);
  put_raw(f, MALT_SIGNAL(Message::param, "SetIdLow"), m.set_id_low);
  if (m.index == kParamBegin) {
    put_raw(f, MALT_SIGNAL(Message::param, "SetId"), m.set_id);
    put_raw(f, MALT_SIGNAL(Message::param, "FormatVersion"), m.version);
    put_raw(f, MALT_SIGNAL(Message::param, "FieldCount"), m.field_count);
  } else if (m.index == kParamCommit) {
    put_raw(f, MALT_SIGNAL(Message::param, "SetIdCommit"), m.set_id);
    put_raw(f, MALT_SIGNAL(Message::param, "SetCrc16"), m.crc16);
  } else {
    std::uint32_t bits;
    std::memcpy(&bits, &m.value, sizeof bits);
    // float32 at bit 16, little-endian (DBC SIG_VALTYPE_ 1)
    for (int i = 0; i < 4; ++i) f.data[2 + i] = static_cast<std::uint8_t>(bits >> (8 * i));
  }
  seal(f);
}

DecodeError decode_param(const Frame& f, ParamMsg& out) noexcept {
  const DecodeError e = check(f);
  if (e != DecodeError::none) return e;
  out.index = static_cast<std::uint8_t>(raw(f, MALT_SIGNAL(Message::param, "ParamIndex")));
  out.set_id_low = static_cast<std::uint8_t>(raw(f, MALT_SIGNAL(Message::param, "SetIdLow")));
  if (out.index == kParamBegin) {
    out.set_id = static_cast<std::uint16_t>(raw(f, MALT_SIGNAL(Message::param, "SetId")));
    out.version = static_cast<std::uint8_t>(raw(f, MALT_SIGNAL(Message::param, "FormatVersion")));
    out.field_count = static_cast<std::uint8_t>(raw(f, MALT_SIGNAL(Message::param, "FieldCount")));
  } else if (out.index == kParamCommit) {
    out.set_id = static_cast<std::uint16_t>(raw(f, MALT_SIGNAL(Message::param, "SetIdCommit")));
    out.crc16 = static_cast<std::uint16_t>(raw(f, MALT_SIGNAL(Message::param, "SetCrc16")));
  } else {
    std::uint32_t bits = 0;
    for (int i = 3; i >= 0; --i) bits = (bits << 8) | f.data[2 + i];
    std::memcpy(&out.value, &bits, sizeof bits);
  }
  return DecodeError::none;
}

}  // namespace malt::can
