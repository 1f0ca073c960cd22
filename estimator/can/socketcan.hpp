// A non-blocking SocketCAN CAN_RAW socket with kernel receive filters on the
// node's ids and bus-off reporting through error frames. Linux only.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "can/frame.hpp"

namespace malt::can {

/// The longest interface name Linux takes (IFNAMSIZ - 1): open() refuses a
/// longer one rather than cut it, perhaps to another interface's name.
constexpr std::size_t kMaxInterfaceName = 15;

/// Why open() failed: worth retrying (an interface that is missing or down
/// may come up), or not (this kernel has no SocketCAN at all, or the name is
/// too long): the caller should stop and say so.
enum class OpenFailure { none, retry, fatal };

struct RxFilter {
  std::uint32_t id;
  std::uint32_t mask;
  bool extended;
};

enum class ReadResult { frame, none, bus_off, error };

class SocketCanBus {
 public:
  SocketCanBus() = default;
  SocketCanBus(const SocketCanBus&) = delete;
  SocketCanBus& operator=(const SocketCanBus&) = delete;
  ~SocketCanBus() { close(); }

  bool open(const std::string& interface, const std::vector<RxFilter>& filters, std::string& error);
  /// After a failed open(): whether trying again can help.
  OpenFailure last_failure() const { return failure_; }
  void close();
  int fd() const { return fd_; }
  bool is_open() const { return fd_ >= 0; }
  /// Reads one frame if available (never blocks).
  ReadResult read(Frame& out, std::string& error);
  /// Writes one frame; false on error (error says why; EAGAIN means the queue is full).
  bool write(const Frame& f, std::string& error);

 private:
  int fd_{-1};
  OpenFailure failure_{OpenFailure::none};
};

}  // namespace malt::can
