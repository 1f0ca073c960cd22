// candump -l / -L log lines (can-utils format):
//   (1700000000.123456) vcan0 300#0102030405060708     11-bit data frame
//   (1700000000.123456) vcan0 1ABCDEF0#0102            29-bit (8 hex digits)
//   (1700000000.123456) vcan0 123#R                    remote frame
// Parsing names what is wrong; formatting writes the same form back.
#pragma once
#include <string>

#include "can/frame.hpp"

namespace malt::can {

struct LogFrame {
  Micros time{0};  ///< timestamp [us]
  std::string interface;
  Frame frame;
};

enum class LineKind { frame, blank_or_comment, error };

/// Parses one line; on error `why` says what is wrong with it.
LineKind parse_candump_line(const std::string& line, LogFrame& out, std::string& why);
std::string format_candump_line(const LogFrame& f);

}  // namespace malt::can
