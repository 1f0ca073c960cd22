// The node's signal layout: one table, the codec's only source of scaling.
// tests/can/test_dbc_agreement.cpp parses msgs/can/malt_node.dbc and checks
// every entry here against it, so the DBC and the code cannot drift.
#pragma once
#include <cstddef>
#include <cstdint>

namespace malt::can {

enum class Message : std::uint8_t { depth, force, status, param, measured_force, soil_estimate };

struct Signal {
  Message message;
  const char* name;    ///< as in the DBC
  std::uint8_t start;  ///< Intel (little-endian) start bit
  std::uint8_t length; ///< bits
  bool is_signed;
  bool is_float;       ///< IEEE float32 (DBC SIG_VALTYPE_ 1)
  double factor;
  double offset;
  double min;          ///< physical range (DBC [min|max])
  double max;
  const char* unit;
  int mux;             ///< -1: not multiplexed, -2: the multiplexer, else mux value
};

const Signal* signal_table(std::size_t* count) noexcept;
const Signal* find_signal(Message m, const char* name) noexcept;
const char* message_name(Message m) noexcept;
std::uint8_t message_dlc(Message m) noexcept;  ///< 8 for all

/// Raw bits of a signal in an 8-byte payload (little-endian bit numbering).
std::uint64_t get_raw(const std::uint8_t* data, const Signal& s) noexcept;
void set_raw(std::uint8_t* data, const Signal& s, std::uint64_t raw) noexcept;

/// Physical value from raw bits (sign extension, factor, offset, float).
double decode_signal(const std::uint8_t* data, const Signal& s) noexcept;
/// Encodes the physical value, saturating at the raw range; returns false if
/// it had to saturate (or the value was NaN, which encodes as 0).
bool encode_signal(std::uint8_t* data, const Signal& s, double value) noexcept;

}  // namespace malt::can
