#include "input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "file_kind.hpp"

namespace malt {
namespace {

bool acceptable(mode_t mode, InputKind kind) {
  return S_ISREG(mode) || (kind == InputKind::file_or_fifo && S_ISFIFO(mode));
}

std::string refusal(const std::string& path, const char* what, mode_t mode, InputKind kind) {
  return path + ": cannot read the " + what + ": it is " + file_kind_name(mode) +
         (kind == InputKind::file_or_fifo ? ", not a file or a FIFO" : ", not a regular file");
}

}  // namespace

bool check_input_file(const std::string& path, const char* what, InputKind kind, std::string& error) {
  if (path.empty()) {
    error = std::string("no ") + what + " named (an empty path)";
    return false;
  }
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    error = path + ": cannot read the " + what + ": " + std::strerror(errno);
    return false;
  }
  if (!acceptable(st.st_mode, kind)) {
    error = refusal(path, what, st.st_mode, kind);
    return false;
  }
  // access(), not a trial open: opening a FIFO would meet its writer.
  if (::access(path.c_str(), R_OK) != 0) {
    error = path + ": cannot read the " + what + ": " + std::strerror(errno);
    return false;
  }
  return true;
}

bool read_input_file(const std::string& path, const char* what, InputKind kind, std::string& content,
                     std::string& error) {
  if (!check_input_file(path, what, kind, error)) return false;
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    error = path + ": cannot read the " + what + ": " + std::strerror(errno);
    return false;
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !acceptable(st.st_mode, kind)) {  // swapped since the check
    error = refusal(path, what, st.st_mode, kind);
    ::close(fd);
    return false;
  }
  std::string out;
  if (S_ISREG(st.st_mode) && st.st_size > 0) out.reserve(static_cast<std::size_t>(st.st_size));
  char buf[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n == 0) break;
    if (n < 0) {
      if (errno == EINTR) continue;
      error = path + ": read error in the " + what + ": " + std::strerror(errno);
      ::close(fd);
      return false;
    }
    out.append(buf, static_cast<std::size_t>(n));
  }
  ::close(fd);
  content = std::move(out);
  return true;
}

}  // namespace malt
