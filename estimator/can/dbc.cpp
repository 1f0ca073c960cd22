#include "can/dbc.hpp"

#include <regex>
#include <sstream>

namespace malt::can {

bool parse_dbc(const std::string& text, std::vector<DbcMessage>& out, std::string& error) {
  static const std::regex bo(R"(^BO_\s+(\d+)\s+(\w+)\s*:\s*(\d+)\s+(\w+)\s*$)");
  static const std::regex sg(
      R"(^\s*SG_\s+(\w+)\s*(M|m\d+)?\s*:\s*(\d+)\|(\d+)@([01])([+-])\s*\(([^,]+),([^)]+)\)\s*\[([^|]+)\|([^\]]+)\]\s*\"([^\"]*)\".*$)");
  static const std::regex vt(R"(^SIG_VALTYPE_\s+(\d+)\s+(\w+)\s*:\s*(\d)\s*;\s*$)");
  std::istringstream in(text);
  std::string line;
  int number = 0;
  DbcMessage* current = nullptr;
  out.clear();
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::smatch m;
    if (line.rfind("BO_ ", 0) == 0) {
      if (!std::regex_match(line, m, bo)) {
        error = "line " + std::to_string(number) + ": malformed BO_";
        return false;
      }
      DbcMessage msg;
      const unsigned long raw = std::stoul(m[1]);
      msg.extended = (raw & 0x80000000UL) != 0;
      msg.id = static_cast<std::uint32_t>(raw & 0x1FFFFFFFUL);
      msg.name = m[2];
      msg.dlc = std::stoi(m[3]);
      out.push_back(msg);
      current = &out.back();
    } else if (line.find("SG_ ") != std::string::npos && line.rfind("CM_", 0) != 0) {
      if (current == nullptr || !std::regex_match(line, m, sg)) {
        error = "line " + std::to_string(number) + ": malformed SG_ (or outside a BO_)";
        return false;
      }
      DbcSignal s;
      s.name = m[1];
      const std::string mux = m[2];
      s.mux = mux.empty() ? -1 : (mux == "M" ? -2 : std::stoi(mux.substr(1)));
      s.start = std::stoi(m[3]);
      s.length = std::stoi(m[4]);
      s.little_endian = m[5] == "1";
      s.is_signed = m[6] == "-";
      s.factor = std::stod(m[7]);
      s.offset = std::stod(m[8]);
      s.min = std::stod(m[9]);
      s.max = std::stod(m[10]);
      s.unit = m[11];
      current->signals.push_back(s);
    } else if (line.rfind("SIG_VALTYPE_", 0) == 0) {
      if (!std::regex_match(line, m, vt)) {
        error = "line " + std::to_string(number) + ": malformed SIG_VALTYPE_";
        return false;
      }
      const auto id = static_cast<std::uint32_t>(std::stoul(m[1]) & 0x1FFFFFFFUL);
      bool found = false;
      for (auto& msg : out)
        if (msg.id == id)
          for (auto& s : msg.signals)
            if (s.name == m[2].str()) {
              s.is_float = m[3] == "1";
              found = true;
            }
      if (!found) {
        error = "line " + std::to_string(number) + ": SIG_VALTYPE_ for unknown signal " + m[2].str();
        return false;
      }
    }
  }
  return true;
}

}  // namespace malt::can
