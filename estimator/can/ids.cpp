#include "can/ids.hpp"

namespace malt::can {
namespace {
std::uint16_t pgn(const IdConfig& c, Message m) noexcept {
  switch (m) {
    case Message::depth: return c.depth_pgn;
    case Message::force: return c.force_pgn;
    case Message::status: return c.status_pgn;
    case Message::param: return c.param_pgn;
    case Message::measured_force: return c.measured_force_pgn;
    case Message::soil_estimate: return c.soil_estimate_pgn;
  }
  return 0;
}
std::uint32_t standard_id(const IdConfig& c, Message m) noexcept {
  switch (m) {
    case Message::depth: return c.depth_id;
    case Message::force: return c.force_id;
    case Message::status: return c.status_id;
    case Message::param: return c.param_id;
    case Message::measured_force: return c.measured_force_id;
    case Message::soil_estimate: return c.soil_estimate_id;
  }
  return 0;
}
}  // namespace

std::uint32_t id_of(const IdConfig& c, Message m) noexcept {
  if (!c.j1939) return standard_id(c, m);
  const std::uint32_t sa = (m == Message::force || m == Message::status || m == Message::measured_force ||
                                m == Message::soil_estimate)
                               ? c.source_address
                               : (c.peer_address >= 0 ? static_cast<std::uint32_t>(c.peer_address) : 0U);
  return (static_cast<std::uint32_t>(c.priority & 7U) << 26) | (static_cast<std::uint32_t>(pgn(c, m)) << 8) | sa;
}

std::optional<Message> classify_rx(const IdConfig& c, const Frame& f) noexcept {
  for (Message m : {Message::depth, Message::param}) {
    if (!c.j1939) {
      if (!f.extended && f.id == c.depth_id && m == Message::depth) return m;
      if (!f.extended && f.id == c.param_id && m == Message::param) return m;
      continue;
    }
    if (!f.extended || pgn_of(f.id) != pgn(c, m)) continue;  // any priority
    if (c.peer_address >= 0 && (f.id & 0xFFU) != static_cast<std::uint32_t>(c.peer_address)) continue;
    return m;
  }
  return std::nullopt;
}

bool is_measured_force(const IdConfig& c, const Frame& f) noexcept {
  if (!c.j1939) return !f.extended && f.id == c.measured_force_id;
  if (!f.extended || pgn_of(f.id) != c.measured_force_pgn) return false;
  return c.peer_address < 0 || (f.id & 0xFFU) == static_cast<std::uint32_t>(c.peer_address);
}

void address_tx(const IdConfig& c, Message m, Frame& f) noexcept {
  f.id = id_of(c, m);
  f.extended = c.j1939;
}

}  // namespace malt::can
