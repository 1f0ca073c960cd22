#include "can/signals.hpp"

#include <cmath>
#include <cstring>

namespace malt::can {
namespace {

constexpr Message D = Message::depth, F = Message::force, S = Message::status, P = Message::param,
                  M = Message::measured_force, E = Message::soil_estimate;

// clang-format off
// The single source of the node's scaling. Keep in step with msgs/can/malt_node.dbc
// (a test enforces it). Byte order is Intel for every signal.
constexpr Signal kSignals[] = {
  // DEPTH (machine -> node)
  {D, "Depth",         0, 24, true,  false, 1e-5,  0, -83.88607, 83.88607, "m",   -1},  // raw -2^23 = not available
  {D, "Velocity",     24, 16, true,  false, 1e-3,  0, -32.767, 32.767,     "m/s", -1},
  {D, "VelocityValid",40,  1, false, false, 1,     0, 0, 1,                "",    -1},
  {D, "Counter",      48,  4, false, false, 1,     0, 0, 15,               "",    -1},
  {D, "CRC",          56,  8, false, false, 1,     0, 0, 255,              "",    -1},
  // FORCE (node -> machine)
  {F, "Force",         0, 16, false, false, 0.5,   0, 0, 32767.5,          "N",   -1},
  {F, "Friction",     16, 16, false, false, 0.5,   0, 0, 32767.5,          "N",   -1},
  {F, "Cohesion",     32, 16, false, false, 0.5,   0, 0, 32767.5,          "N",   -1},
  {F, "ForceStatus",  48,  4, false, false, 1,     0, 0, 15,               "",    -1},
  {F, "Counter",      52,  4, false, false, 1,     0, 0, 15,               "",    -1},
  {F, "CRC",          56,  8, false, false, 1,     0, 0, 255,              "",    -1},
  // STATUS heartbeat (node -> machine)
  {S, "State",         0,  3, false, false, 1,     0, 0, 7,                "",    -1},
  {S, "ParamResult",   3,  5, false, false, 1,     0, 0, 31,               "",    -1},
  {S, "Counter",       8,  4, false, false, 1,     0, 0, 15,               "",    -1},
  {S, "ParamSetId",   12, 12, false, false, 1,     0, 0, 4095,             "",    -1},
  {S, "CrcErrors",    24,  8, false, false, 1,     0, 0, 255,              "",    -1},
  {S, "SequenceErrors",32, 8, false, false, 1,     0, 0, 255,              "",    -1},
  {S, "DlcErrors",    40,  8, false, false, 1,     0, 0, 255,              "",    -1},
  {S, "RangeErrors",  48,  8, false, false, 1,     0, 0, 255,              "",    -1},
  {S, "CRC",          56,  8, false, false, 1,     0, 0, 255,              "",    -1},
  // PARAM (tool -> node), multiplexed by ParamIndex: 0 begin, 1..17 fields, 255 commit
  {P, "ParamIndex",    0,  8, false, false, 1,     0, 0, 255,              "",    -2},
  {P, "SetIdLow",      8,  8, false, false, 1,     0, 0, 255,              "",    -1},
  {P, "CRC",          56,  8, false, false, 1,     0, 0, 255,              "",    -1},
  {P, "SetId",        16, 12, false, false, 1,     0, 0, 4095,             "",     0},
  {P, "FormatVersion",28,  4, false, false, 1,     0, 0, 15,               "",     0},
  {P, "FieldCount",   32,  8, false, false, 1,     0, 0, 255,              "",     0},
  {P, "FrictionAngle",     16, 32, false, true, 1, 0, 0, 60,      "deg",   1},
  {P, "GrainDensity",      16, 32, false, true, 1, 0, 0, 30000,   "kg/m3", 2},
  {P, "PackingFraction",   16, 32, false, true, 1, 0, 0, 0.7405,  "",      3},
  {P, "Gravity",           16, 32, false, true, 1, 0, 0, 2000,    "m/s2",  4},
  {P, "Cohesion",          16, 32, false, true, 1, 0, 0, 1e9,     "Pa",    5},
  {P, "GrainFriction",     16, 32, false, true, 1, 0, 0, 10,      "",      6},
  {P, "Shape",             16, 32, false, true, 1, 0, 0, 2,       "",      7},
  {P, "TipHalfAngle",      16, 32, false, true, 1, 0, 0.5, 89,    "deg",   8},
  {P, "BaseHalfWidth",     16, 32, false, true, 1, 0, 0, 100,     "m",     9},
  {P, "PrismLength",       16, 32, false, true, 1, 0, 0, 1000,    "m",    10},
  {P, "BodyLength",        16, 32, false, true, 1, 0, 0, 1e9,     "m",    11},
  {P, "InterfaceFriction", 16, 32, false, true, 1, 0, 0, 10,      "",     12},
  {P, "ToothCount",        16, 32, false, true, 1, 0, 1, 1024,    "",     13},
  {P, "FailureMode",       16, 32, false, true, 1, 0, 0, 1,       "",     14},
  {P, "CohesionRule",      16, 32, false, true, 1, 0, 0, 1,       "",     15},
  {P, "Eq15Enabled",       16, 32, false, true, 1, 0, 0, 1,       "",     16},
  {P, "Accuracy",          16, 32, false, true, 1, 0, 0, 3,       "",     17},
  {P, "SetIdCommit",  16, 12, false, false, 1,     0, 0, 4095,             "",   255},
  {P, "SetCrc16",     32, 16, false, false, 1,     0, 0, 65535,            "",   255},
  // MEASURED_FORCE (load cell on the machine; fed to the node's soil identifier
  // when it is enabled, read by replay)
  {M, "MeasuredForce",  0, 24, false, false, 0.1,   0, 0, 1677721.4,        "N",   -1},  // raw 0xFFFFFF = not available
  {M, "Counter",       48,  4, false, false, 1,     0, 0, 15,               "",    -1},
  {M, "CRC",           56,  8, false, false, 1,     0, 0, 255,              "",    -1},
  // SOIL_ESTIMATE (node -> machine): the online soil identifier's estimate
  {E, "FrictionAngle",       0, 11, false, false, 0.03, 0, 0, 61.32,     "deg", -1},  // raw 2047 = no estimate
  {E, "FrictionAngleSigma", 11,  7, false, false, 0.1,  0, 0, 12.7,      "deg", -1},  // raw 127 = 12.7 or more
  {E, "Cohesion",           18, 16, false, false, 5,    0, 0, 327675,    "Pa",  -1},  // raw 65535 = that or more
  {E, "CohesionSigma",      34, 10, false, false, 20,   0, 0, 20460,     "Pa",  -1},  // raw 1023 = that or more
  {E, "FailureMode",        44,  1, false, false, 1,    0, 0, 1,         "",    -1},
  {E, "EstimateStatus",     45,  7, false, false, 1,    0, 0, 127,       "",    -1},
  {E, "Counter",            52,  4, false, false, 1,    0, 0, 15,        "",    -1},
  {E, "CRC",                56,  8, false, false, 1,    0, 0, 255,       "",    -1},
};
// clang-format on

}  // namespace

const Signal* signal_table(std::size_t* count) noexcept {
  if (count != nullptr) *count = sizeof(kSignals) / sizeof(kSignals[0]);
  return kSignals;
}

const Signal* find_signal(Message m, const char* name) noexcept {
  for (const Signal& s : kSignals)
    if (s.message == m && std::strcmp(s.name, name) == 0) return &s;
  return nullptr;
}

const char* message_name(Message m) noexcept {
  switch (m) {
    case Message::depth: return "DEPTH";
    case Message::force: return "FORCE";
    case Message::status: return "STATUS";
    case Message::param: return "PARAM";
    case Message::measured_force: return "MEASURED_FORCE";
    case Message::soil_estimate: return "SOIL_ESTIMATE";
  }
  return "?";
}

std::uint8_t message_dlc(Message) noexcept { return 8; }

std::uint64_t get_raw(const std::uint8_t* data, const Signal& s) noexcept {
  std::uint64_t all = 0;
  for (int i = 7; i >= 0; --i) all = (all << 8) | data[i];
  const std::uint64_t mask = s.length >= 64 ? ~0ULL : ((1ULL << s.length) - 1ULL);
  return (all >> s.start) & mask;
}

void set_raw(std::uint8_t* data, const Signal& s, std::uint64_t raw) noexcept {
  std::uint64_t all = 0;
  for (int i = 7; i >= 0; --i) all = (all << 8) | data[i];
  const std::uint64_t mask = s.length >= 64 ? ~0ULL : ((1ULL << s.length) - 1ULL);
  all = (all & ~(mask << s.start)) | ((raw & mask) << s.start);
  for (int i = 0; i < 8; ++i) data[i] = static_cast<std::uint8_t>(all >> (8 * i));
}

double decode_signal(const std::uint8_t* data, const Signal& s) noexcept {
  const std::uint64_t raw = get_raw(data, s);
  if (s.is_float) {
    const auto bits = static_cast<std::uint32_t>(raw);
    float f;
    std::memcpy(&f, &bits, sizeof f);
    return static_cast<double>(f) * s.factor + s.offset;
  }
  if (s.is_signed && s.length < 64 && (raw >> (s.length - 1)) != 0) {
    const auto value = static_cast<std::int64_t>(raw) - (static_cast<std::int64_t>(1) << s.length);
    return static_cast<double>(value) * s.factor + s.offset;
  }
  return static_cast<double>(raw) * s.factor + s.offset;
}

bool encode_signal(std::uint8_t* data, const Signal& s, double value) noexcept {
  if (s.is_float) {
    const auto f = static_cast<float>((value - s.offset) / s.factor);
    std::uint32_t bits;
    std::memcpy(&bits, &f, sizeof bits);
    set_raw(data, s, bits);
    return true;
  }
  if (std::isnan(value)) {
    set_raw(data, s, 0);
    return false;
  }
  // Saturate at the DBC's physical range first (for Depth this also keeps
  // clear of the reserved raw -2^23 "not available" code).
  const double limited = value < s.min ? s.min : (value > s.max ? s.max : value);
  const double scaled = std::round((limited - s.offset) / s.factor);
  const double lo = s.is_signed ? -std::ldexp(1.0, s.length - 1) : 0.0;
  const double hi = s.is_signed ? std::ldexp(1.0, s.length - 1) - 1 : std::ldexp(1.0, s.length) - 1;
  const double clamped = scaled < lo ? lo : (scaled > hi ? hi : scaled);
  set_raw(data, s, static_cast<std::uint64_t>(static_cast<std::int64_t>(clamped)));
  return clamped == scaled && limited == value;
}

}  // namespace malt::can
