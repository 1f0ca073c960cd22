// CRC-8 SAE J1850 (poly 0x1D, init 0xFF, final xor 0xFF), the CRC of the
// AUTOSAR E2E profile 1 family; check value 0x4B for "123456789".
#pragma once
#include <cstddef>
#include <cstdint>

namespace malt::can {

constexpr std::uint8_t crc8_j1850(const std::uint8_t* data, std::size_t n) noexcept {
  std::uint8_t crc = 0xFF;
  for (std::size_t i = 0; i < n; ++i) {
    crc = static_cast<std::uint8_t>(crc ^ data[i]);
    for (int b = 0; b < 8; ++b)
      crc = static_cast<std::uint8_t>((crc & 0x80U) ? ((crc << 1) ^ 0x1DU) : (crc << 1));
  }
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
