#include "replay/hil.hpp"

#include <poll.h>
#include <time.h>

#include <cerrno>

#include "can/socketcan.hpp"

namespace malt::replay {
namespace {
can::Micros wall_us() {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<can::Micros>(ts.tv_sec) * 1000000 + ts.tv_nsec / 1000;
}
can::Micros mono_us() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<can::Micros>(ts.tv_sec) * 1000000 + ts.tv_nsec / 1000;
}
}  // namespace

bool run_hil(const std::vector<can::LogFrame>& frames, const HilOptions& options, HilResult& result, std::string& error) {
  std::vector<can::LogFrame>& captured = result.bus;
  can::SocketCanBus bus;
  if (!bus.open(options.interface, {{0, 0, false}, {0, 0, true}}, error)) return false;  // receive everything
  if (frames.empty()) return true;
  const can::Micros t0 = frames.front().time;
  const can::Micros start = mono_us();
  auto capture_until = [&](can::Micros deadline) {
    for (;;) {
      const can::Micros now = mono_us();
      if (now >= deadline) return;
      pollfd p{bus.fd(), POLLIN, 0};
      const int wait_ms = static_cast<int>((deadline - now + 999) / 1000);
      if (::poll(&p, 1, wait_ms) <= 0) continue;
      can::Frame f;
      std::string e;
      while (bus.read(f, e) == can::ReadResult::frame) captured.push_back(can::LogFrame{wall_us(), options.interface, f});
    }
  };
  for (const can::LogFrame& f : frames) {
    const auto due = start + static_cast<can::Micros>(static_cast<double>(f.time - t0) / options.speed);
    capture_until(due);
    if (!bus.write(f.frame, error)) {
      if (errno == ENOBUFS || errno == EAGAIN) {  // queue full: the frame is lost, like on a real bus
        ++result.lost;
        continue;
      }
      return false;
    }
    ++result.sent;
    captured.push_back(can::LogFrame{wall_us(), options.interface, f.frame});  // what candump would show
  }
  capture_until(mono_us() + static_cast<can::Micros>(options.capture_tail_s * 1e6));
  return true;
}

}  // namespace malt::replay
