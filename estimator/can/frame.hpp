// A classic CAN frame as the node's pure core sees it (no SocketCAN types).
#pragma once
#include <cstdint>

namespace malt::can {

struct Frame {
  std::uint32_t id{0};       ///< 11-bit or 29-bit identifier
  bool extended{false};      ///< 29-bit identifier
  bool rtr{false};           ///< remote transmission request
  std::uint8_t dlc{0};       ///< data length 0..8
  std::uint8_t data[8]{};
};

using Micros = std::int64_t;  ///< monotonic time [us]

}  // namespace malt::can
