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

/// The latest timestamp a line may carry [s]: 9e12 s (285,000 years) in
/// microseconds stays well inside a signed 64-bit count, with room for a
/// replay's clock to run on past it.
constexpr long long kMaxLogSeconds = 9000000000000LL;

/// Parses one line; on error `why` says what is wrong with it.
LineKind parse_candump_line(const std::string& line, LogFrame& out, std::string& why);
std::string format_candump_line(const LogFrame& f);

}  // namespace malt::can
