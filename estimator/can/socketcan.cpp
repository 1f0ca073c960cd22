#include "can/socketcan.hpp"

#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace malt::can {

static_assert(kMaxInterfaceName == IFNAMSIZ - 1, "interface names: IFNAMSIZ - 1 characters");

bool SocketCanBus::open(const std::string& interface, const std::vector<RxFilter>& filters, std::string& error) {
  close();
  failure_ = OpenFailure::fatal;
  if (interface.empty() || interface.size() > kMaxInterfaceName) {
    error = "interface name '" + interface + "' must be 1 to " + std::to_string(kMaxInterfaceName) +
            " characters (IFNAMSIZ - 1)";
    return false;
  }
  const int fd = ::socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW);
  if (fd < 0) {
    const int err = errno;
    error = std::string("socket(PF_CAN): ") + std::strerror(err);
    // No CAN in this kernel (or no CAN_RAW): retrying cannot help.
    if (err == EAFNOSUPPORT || err == EPROTONOSUPPORT) {
      error += " (this kernel has no SocketCAN: load the can and can_raw modules, or run on a kernel with them)";
      return false;
    }
    failure_ = OpenFailure::retry;
    return false;
  }
  failure_ = OpenFailure::retry;
  std::vector<can_filter> kf;
  for (const RxFilter& f : filters) {
    can_filter k{};
    k.can_id = f.extended ? (f.id | CAN_EFF_FLAG) : f.id;
    k.can_mask = (f.extended ? (f.mask & CAN_EFF_MASK) : (f.mask & CAN_SFF_MASK)) | CAN_EFF_FLAG | CAN_RTR_FLAG;
    kf.push_back(k);
  }
  // RTR frames on our ids still pass (mask includes the RTR bit only for data frames);
  // a second set lets remote frames through so the core can count them as bad.
  for (const RxFilter& f : filters) {
    can_filter k{};
    k.can_id = (f.extended ? (f.id | CAN_EFF_FLAG) : f.id) | CAN_RTR_FLAG;
    k.can_mask = (f.extended ? (f.mask & CAN_EFF_MASK) : (f.mask & CAN_SFF_MASK)) | CAN_EFF_FLAG | CAN_RTR_FLAG;
    kf.push_back(k);
  }
  can_err_mask_t err_mask = CAN_ERR_BUSOFF | CAN_ERR_CRTL | CAN_ERR_RESTARTED;
  if (::setsockopt(fd, SOL_CAN_RAW, CAN_RAW_FILTER, kf.data(), static_cast<socklen_t>(kf.size() * sizeof(can_filter))) != 0 ||
      ::setsockopt(fd, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &err_mask, sizeof err_mask) != 0) {
    error = std::string("setsockopt(CAN_RAW_FILTER): ") + std::strerror(errno);
    ::close(fd);
    return false;
  }
  ifreq ifr{};
  std::memcpy(ifr.ifr_name, interface.c_str(), interface.size() + 1);  // fits: checked above
  if (::ioctl(fd, SIOCGIFINDEX, &ifr) != 0) {
    error = "interface " + interface + ": " + std::strerror(errno);
    ::close(fd);
    return false;
  }
  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  addr.can_ifindex = ifr.ifr_ifindex;
  if (::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
    error = "bind " + interface + ": " + std::strerror(errno);
    ::close(fd);
    return false;
  }
  fd_ = fd;
  failure_ = OpenFailure::none;
  return true;
}

void SocketCanBus::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

ReadResult SocketCanBus::read(Frame& out, std::string& error) {
  can_frame kf{};
  const ssize_t n = ::read(fd_, &kf, sizeof kf);
  if (n < 0) {
    if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) return ReadResult::none;
    error = std::string("read: ") + std::strerror(errno);
    return ReadResult::error;
  }
  if (n != static_cast<ssize_t>(sizeof kf)) return ReadResult::none;  // never partial on CAN_RAW
  if (kf.can_id & CAN_ERR_FLAG) return (kf.can_id & CAN_ERR_BUSOFF) ? ReadResult::bus_off : ReadResult::none;
  out.extended = (kf.can_id & CAN_EFF_FLAG) != 0;
  out.rtr = (kf.can_id & CAN_RTR_FLAG) != 0;
  out.id = kf.can_id & (out.extended ? CAN_EFF_MASK : CAN_SFF_MASK);
  out.dlc = kf.can_dlc > 8 ? 8 : kf.can_dlc;
  std::memcpy(out.data, kf.data, 8);
  return ReadResult::frame;
}

bool SocketCanBus::write(const Frame& f, std::string& error) {
  can_frame kf{};
  kf.can_id = f.id | (f.extended ? CAN_EFF_FLAG : 0U) | (f.rtr ? CAN_RTR_FLAG : 0U);
  kf.can_dlc = f.dlc;
  std::memcpy(kf.data, f.data, 8);
  if (::write(fd_, &kf, sizeof kf) != static_cast<ssize_t>(sizeof kf)) {
    error = std::string("write: ") + std::strerror(errno);
    return false;
  }
  return true;
}

}  // namespace malt::can
