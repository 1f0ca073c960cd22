#include "can/candump.hpp"

#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace malt::can {
namespace {
int hex(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}
}  // namespace

LineKind parse_candump_line(const std::string& line, LogFrame& out, std::string& why) {
  std::size_t i = 0;
  while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
  if (i == line.size() || line[i] == '#' || line[i] == ';') return LineKind::blank_or_comment;
  if (line[i] != '(') {
    why = "expected '(' and a timestamp";
    return LineKind::error;
  }
  const std::size_t close = line.find(')', i);
  if (close == std::string::npos) {
    why = "timestamp is not closed by ')'";
    return LineKind::error;
  }
  const std::string ts = line.substr(i + 1, close - i - 1);
  const std::size_t dot = ts.find('.');
  if (dot == std::string::npos || dot == 0 || ts.size() - dot - 1 != 6) {
    why = "timestamp must be seconds.microseconds (6 digits)";
    return LineKind::error;
  }
  for (std::size_t k = 0; k < ts.size(); ++k)
    if (k != dot && !std::isdigit(static_cast<unsigned char>(ts[k]))) {
      why = "timestamp has a non-digit";
      return LineKind::error;
    }
  // Seconds beyond kMaxLogSeconds would overflow a 64-bit count of
  // microseconds (undefined behaviour): such a line is an error, not a time.
  const std::string seconds = ts.substr(0, dot);
  if (seconds.size() > 13 || std::atoll(seconds.c_str()) > kMaxLogSeconds) {
    why = "timestamp out of range (more than " + std::to_string(kMaxLogSeconds) + " s)";
    return LineKind::error;
  }
  out.time = std::atoll(seconds.c_str()) * 1000000LL + std::atoll(ts.substr(dot + 1).c_str());
  std::size_t p = close + 1;
  while (p < line.size() && line[p] == ' ') ++p;
  const std::size_t sp = line.find(' ', p);
  if (sp == std::string::npos || sp == p) {
    why = "missing interface name";
    return LineKind::error;
  }
  out.interface = line.substr(p, sp - p);
  p = sp + 1;
  const std::size_t hash = line.find('#', p);
  if (hash == std::string::npos) {
    why = "missing '#' between id and data";
    return LineKind::error;
  }
  const std::string id = line.substr(p, hash - p);
  if (id.size() != 3 && id.size() != 8) {
    why = "id must have 3 (11-bit) or 8 (29-bit) hex digits";
    return LineKind::error;
  }
  std::uint32_t value = 0;
  for (char c : id) {
    const int h = hex(c);
    if (h < 0) {
      why = "id is not hexadecimal";
      return LineKind::error;
    }
    value = (value << 4) | static_cast<std::uint32_t>(h);
  }
  Frame f;
  f.extended = id.size() == 8;
  if ((!f.extended && value > 0x7FF) || value > 0x1FFFFFFF) {
    why = "id out of range";
    return LineKind::error;
  }
  f.id = value;
  std::string data = line.substr(hash + 1);
  while (!data.empty() && (data.back() == '\r' || data.back() == ' ')) data.pop_back();
  const std::size_t space = data.find(' ');  // candump -L may append flags after a space
  if (space != std::string::npos) data = data.substr(0, space);
  if (!data.empty() && data[0] == '#') {
    why = "CAN FD frames are not supported by the node";
    return LineKind::error;
  }
  if (!data.empty() && (data[0] == 'R' || data[0] == 'r')) {
    f.rtr = true;
    f.dlc = data.size() > 1 && std::isdigit(static_cast<unsigned char>(data[1])) ? static_cast<std::uint8_t>(data[1] - '0') : 0;
    out.frame = f;
    return LineKind::frame;
  }
  if (data.size() % 2 != 0 || data.size() > 16) {
    why = "data must be 0 to 8 bytes as hex pairs";
    return LineKind::error;
  }
  f.dlc = static_cast<std::uint8_t>(data.size() / 2);
  for (std::size_t k = 0; k < f.dlc; ++k) {
    const int hi = hex(data[2 * k]), lo = hex(data[2 * k + 1]);
    if (hi < 0 || lo < 0) {
      why = "data is not hexadecimal";
      return LineKind::error;
    }
    f.data[k] = static_cast<std::uint8_t>(hi * 16 + lo);
  }
  out.frame = f;
  return LineKind::frame;
}

std::string format_candump_line(const LogFrame& l) {
  char buf[96];
  int n = std::snprintf(buf, sizeof buf, "(%lld.%06lld) %s ", static_cast<long long>(l.time / 1000000),
                        static_cast<long long>(l.time % 1000000), l.interface.c_str());
  n += std::snprintf(buf + n, sizeof buf - static_cast<std::size_t>(n), l.frame.extended ? "%08X#" : "%03X#", l.frame.id);
  if (l.frame.rtr) {
    std::snprintf(buf + n, sizeof buf - static_cast<std::size_t>(n), "R");
  } else {
    for (int k = 0; k < l.frame.dlc && k < 8; ++k)
      n += std::snprintf(buf + n, sizeof buf - static_cast<std::size_t>(n), "%02X", l.frame.data[k]);
  }
  return buf;
}

}  // namespace malt::can
