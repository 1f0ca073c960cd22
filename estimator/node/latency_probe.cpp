// malt-can-latency: a test peer for the node. Sends N DEPTH frames on a
// SocketCAN interface (valid counter and CRC), waits for each FORCE reply,
// and reports depth-in to force-out latency (p50, p99, max) measured from
// just before write() to just after read(). Used inside the qemu guest.
//   malt-can-latency IFACE N [--timeout-ms T]
#include <linux/can.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "can/codec.hpp"
#include "can/ids.hpp"

namespace {
long long now_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<long long>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: malt-can-latency IFACE N [--timeout-ms T]\n");
    return 2;
  }
  const std::string iface = argv[1];
  const long n = std::atol(argv[2]);
  int timeout_ms = 1000;
  if (argc >= 5 && std::string(argv[3]) == "--timeout-ms") timeout_ms = std::atoi(argv[4]);
  const int fd = ::socket(PF_CAN, SOCK_RAW, CAN_RAW);
  if (fd < 0) {
    std::perror("socket");
    return 1;
  }
  const malt::can::IdConfig ids;
  can_filter filter{malt::can::id_of(ids, malt::can::Message::force), CAN_SFF_MASK | CAN_EFF_FLAG | CAN_RTR_FLAG};
  ::setsockopt(fd, SOL_CAN_RAW, CAN_RAW_FILTER, &filter, sizeof filter);
  ifreq ifr{};
  std::strncpy(ifr.ifr_name, iface.c_str(), IFNAMSIZ - 1);
  if (::ioctl(fd, SIOCGIFINDEX, &ifr) != 0) {
    std::perror("SIOCGIFINDEX");
    return 1;
  }
  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  addr.can_ifindex = ifr.ifr_ifindex;
  if (::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
    std::perror("bind");
    return 1;
  }
  std::vector<double> us;
  us.reserve(static_cast<std::size_t>(n));
  long lost = 0;
  for (long i = 0; i < n; ++i) {
    malt::can::Frame f;
    malt::can::encode_depth(malt::can::DepthMsg{0.001 * static_cast<double>(i % 50), 0.05, true,
                                                static_cast<std::uint8_t>(i & 15)},
                            f);
    can_frame kf{};
    kf.can_id = malt::can::id_of(ids, malt::can::Message::depth);
    kf.can_dlc = 8;
    std::memcpy(kf.data, f.data, 8);
    const long long t0 = now_ns();
    if (::write(fd, &kf, sizeof kf) != static_cast<ssize_t>(sizeof kf)) {
      std::perror("write");
      return 1;
    }
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, timeout_ms) <= 0) {
      ++lost;
      continue;
    }
    can_frame reply{};
    if (::read(fd, &reply, sizeof reply) != static_cast<ssize_t>(sizeof reply)) {
      ++lost;
      continue;
    }
    us.push_back(static_cast<double>(now_ns() - t0) / 1000.0);
  }
  if (us.empty()) {
    std::printf("latency: no replies (%ld lost)\n", lost);
    return 1;
  }
  std::sort(us.begin(), us.end());
  auto pct = [&](double q) { return us[static_cast<std::size_t>(q * static_cast<double>(us.size() - 1))]; };
  std::printf("latency_us frames=%zu lost=%ld p50=%.1f p99=%.1f max=%.1f\n", us.size(), lost, pct(0.5), pct(0.99),
              us.back());
  return lost == 0 ? 0 : 1;
}
