// Typed encode/decode of the node's frames, built on the signal table.
// Decoding checks DLC, RTR, CRC and the "not available" code; the rolling
// counter is checked by the node core (it needs history).
#pragma once
#include <cstdint>

#include "can/frame.hpp"
#include "can/signals.hpp"

namespace malt::can {

enum class DecodeError : std::uint8_t { none, rtr, dlc, crc, not_available };
const char* decode_error_name(DecodeError e) noexcept;

struct DepthMsg {
  double depth{0};      ///< [m]
  double velocity{0};   ///< [m/s]
  bool velocity_valid{false};
  std::uint8_t counter{0};
};

enum ForceStatusBit : std::uint8_t {
  force_stale = 1U << 0,
  force_saturated = 1U << 1,
  force_outside_model = 1U << 2,
  force_no_model = 1U << 3,
};

struct ForceMsg {
  double force{0}, friction{0}, cohesion{0};  ///< [N]
  std::uint8_t status{0};                     ///< ForceStatusBit
  std::uint8_t counter{0};
};

enum class NodeState : std::uint8_t { init = 0, running = 1, stale = 2, no_model = 3, bus_fault = 4 };

struct StatusMsg {
  NodeState state{NodeState::init};
  std::uint8_t param_result{0};
  std::uint8_t counter{0};
  std::uint16_t param_set_id{0};
  std::uint8_t crc_errors{0}, sequence_errors{0}, dlc_errors{0}, range_errors{0};
};

constexpr std::uint8_t kParamBegin = 0;
constexpr std::uint8_t kParamCommit = 255;
constexpr std::uint8_t kParamFieldCount = 17;  ///< indices 1..17
constexpr std::uint8_t kParamFormatVersion = 1;

struct ParamMsg {
  std::uint8_t index{0};
  std::uint8_t set_id_low{0};
  std::uint16_t set_id{0};        ///< begin and commit
  std::uint8_t version{0};        ///< begin
  std::uint8_t field_count{0};    ///< begin
  float value{0};                 ///< fields 1..17 (raw float32)
  std::uint16_t crc16{0};         ///< commit
};

/// A load-cell reading recorded on the machine's bus (for replay comparison).
struct MeasuredForceMsg {
  double force{0};  ///< [N]
  std::uint8_t counter{0};
};

/// The soil identifier's estimate (node -> machine), SI inside: angles in
/// radians here, degrees on the bus (converted in the codec, at the edge).
struct SoilEstimateMsg {
  bool valid{false};              ///< false: no estimate yet (FrictionAngle raw 2047)
  double friction_angle{0};       ///< φ [rad]
  double friction_angle_sigma{0}; ///< [rad]
  double bulk_cohesion{0};        ///< C' [Pa]
  double bulk_cohesion_sigma{0};  ///< [Pa]
  std::uint8_t failure_mode{0};   ///< 0 general, 1 punching (malt::FailureMode)
  std::uint8_t flags{0};          ///< malt::IdentifierFlag bits 0..6
  std::uint8_t counter{0};
};

/// Payload (8 bytes, CRC in byte 7) of each frame; id/extended are set by ids.hpp.
void encode_depth(const DepthMsg& m, Frame& f) noexcept;
void encode_force(const ForceMsg& m, Frame& f, bool* saturated) noexcept;
void encode_status(const StatusMsg& m, Frame& f) noexcept;
void encode_param(const ParamMsg& m, Frame& f) noexcept;

void encode_measured_force(const MeasuredForceMsg& m, Frame& f) noexcept;
/// Saturates the values at the DBC's ranges (the top raw codes read "that or
/// more"); returns false if any had to saturate.
bool encode_soil_estimate(const SoilEstimateMsg& m, Frame& f) noexcept;

DecodeError decode_depth(const Frame& f, DepthMsg& out) noexcept;
/// not_available for the raw 0xFFFFFF code.
DecodeError decode_measured_force(const Frame& f, MeasuredForceMsg& out) noexcept;
DecodeError decode_soil_estimate(const Frame& f, SoilEstimateMsg& out) noexcept;
DecodeError decode_force(const Frame& f, ForceMsg& out) noexcept;
DecodeError decode_status(const Frame& f, StatusMsg& out) noexcept;
DecodeError decode_param(const Frame& f, ParamMsg& out) noexcept;

}  // namespace malt::can
