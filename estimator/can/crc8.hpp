// CRC-8 SAE J1850 (poly 0x1D, init 0xFF, final xor 0xFF), the CRC of the
// AUTOSAR E2E profile 1 family; check value 0x4B for "123456789".
#pragma once
#include <cstddef>
#include <cstdint>

namespace malt::can {

/// Byte-wise lookup table, built at compile time (one lookup per byte on
/// the per-frame path instead of eight shifts).
struct Crc8Table {
  std::uint8_t value[256]{};
  constexpr Crc8Table() {
    for (int i = 0; i < 256; ++i) {
      auto crc = static_cast<std::uint8_t>(i);
      for (int b = 0; b < 8; ++b) crc = static_cast<std::uint8_t>((crc & 0x80U) ? ((crc << 1) ^ 0x1DU) : (crc << 1));
      value[i] = crc;
    }
  }
};
inline constexpr Crc8Table kCrc8Table{};

constexpr std::uint8_t crc8_j1850(const std::uint8_t* data, std::size_t n) noexcept {
  std::uint8_t crc = 0xFF;
  for (std::size_t i = 0; i < n; ++i) crc = kCrc8Table.value[crc ^ data[i]];
  return static_cast<std::uint8_t>(crc ^ 0xFF);
}

/// CRC-16/CCITT-FALSE (poly 0x1021, init 0xFFFF) over a parameter set.
constexpr std::uint16_t crc16_ccitt(const std::uint8_t* data, std::size_t n) noexcept {
  std::uint16_t crc = 0xFFFF;
  for (std::size_t i = 0; i < n; ++i) {
    crc = static_cast<std::uint16_t>(crc ^ (data[i] << 8));
    for (int b = 0; b < 8; ++b)
      crc = static_cast<std::uint16_t>((crc & 0x8000U) ? ((crc << 1) ^ 0x1021U) : (crc << 1));
  }
  return crc;
}

}  // namespace malt::can
