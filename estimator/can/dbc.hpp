// A small reader of the DBC subset the node's database uses (BO_, SG_ with
// multiplexing, SIG_VALTYPE_). Used to check the codec against the DBC.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace malt::can {

struct DbcSignal {
  std::string name;
  int start{0}, length{0};
  bool little_endian{true}, is_signed{false}, is_float{false};
  double factor{1}, offset{0}, min{0}, max{0};
  std::string unit;
  int mux{-1};  ///< -1 plain, -2 multiplexer, else the mux value
};

struct DbcMessage {
  std::uint32_t id{0};
  bool extended{false};
  std::string name;
  int dlc{0};
  std::vector<DbcSignal> signals;
  const DbcSignal* find(const std::string& n) const {
    for (const auto& s : signals)
      if (s.name == n) return &s;
    return nullptr;
  }
};

/// Parses DBC text; false with "line N: ..." in error on a malformed line.
bool parse_dbc(const std::string& text, std::vector<DbcMessage>& out, std::string& error);

}  // namespace malt::can
