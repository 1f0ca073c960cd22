// CAN identifiers of the node: 11-bit ids (default), or 29-bit J1939-style
// ids built from a PGN in the proprietary-B range (0xFF00-0xFFFF), a
// priority and a source address: id = priority << 26 | PGN << 8 | SA.
#pragma once
#include <cstdint>
#include <optional>

#include "can/frame.hpp"
#include "can/signals.hpp"

namespace malt::can {

struct IdConfig {
  bool j1939{false};
  // 11-bit ids
  std::uint32_t depth_id{0x300}, force_id{0x301}, status_id{0x302}, param_id{0x303}, measured_force_id{0x304},
                soil_estimate_id{0x305};
  // J1939
  std::uint8_t priority{6};          ///< 0 (highest) .. 7
  std::uint8_t source_address{0x80}; ///< this node's address
  std::uint16_t depth_pgn{0xFF10}, force_pgn{0xFF11}, status_pgn{0xFF12}, param_pgn{0xFF13}, measured_force_pgn{0xFF14},
                soil_estimate_pgn{0xFF15};
  int peer_address{-1};              ///< accept DEPTH/PARAM only from this SA (-1: any)
};

/// Which of the node's input messages a received frame is, if any.
std::optional<Message> classify_rx(const IdConfig& c, const Frame& f) noexcept;
/// Whether a received frame is the machine's MEASURED_FORCE (its id or
/// PGN, any priority; from peer_address when that is pinned). Not part of
/// classify_rx: only the node's identifier reads it.
bool is_measured_force(const IdConfig& c, const Frame& f) noexcept;
/// Sets id and id format of an outgoing frame.
void address_tx(const IdConfig& c, Message m, Frame& f) noexcept;
/// The identifier a message uses (for kernel filters and tests).
std::uint32_t id_of(const IdConfig& c, Message m) noexcept;
/// PGN of a J1939 id.
constexpr std::uint32_t pgn_of(std::uint32_t id) noexcept { return (id >> 8) & 0x3FFFFU; }

}  // namespace malt::can
