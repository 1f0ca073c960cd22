#include "output_directory.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "atomic_file.hpp"
#include "file_kind.hpp"

namespace malt {
namespace {

// Who holds the lock, as its holder wrote it ("pid 1234, malt-sim run").
std::string holder_of(int fd) {
  char buf[256];
  const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
  if (n <= 0) return "another process";
  std::string s(buf, static_cast<std::size_t>(n));
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
  return s.empty() ? "another process" : s;
}

}  // namespace

OutputDirectory::~OutputDirectory() { release(); }

void OutputDirectory::release() {
  if (lock_fd_ >= 0) ::close(lock_fd_);  // closing the descriptor drops the flock
  lock_fd_ = -1;
}

bool OutputDirectory::open(const std::string& dir, const std::string& program, std::string& error) {
  release();
  in_use_ = false;
  path_ = dir;
  while (path_.size() > 1 && path_.back() == '/') path_.pop_back();
  if (path_.empty()) {
    error = "an empty output directory name (give a directory; \".\" is the working directory)";
    return false;
  }
  if (!ensure_directory(path_, error)) return false;
  const std::string lock = file(kOutputLockName);
  // O_NOFOLLOW and O_NONBLOCK: a link or a FIFO put in the lock's place can
  // neither redirect nor block this open; fstat refuses anything but a file.
  lock_fd_ = ::open(lock.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC, 0644);
  if (lock_fd_ < 0) {
    error = lock + ": cannot open the output directory's lock file: " + std::strerror(errno);
    return false;
  }
  struct stat st {};
  if (::fstat(lock_fd_, &st) != 0 || !S_ISREG(st.st_mode)) {
    error = lock + ": the output directory's lock file is " + file_kind_name(st.st_mode) + ", not a regular file";
    release();
    return false;
  }
  if (::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    if (err == EWOULDBLOCK) {
      in_use_ = true;
      error = path_ + ": the output directory is in use by " + holder_of(lock_fd_) + " (lock " + lock +
              "); wait for it to end, or write somewhere else";
    } else {
      error = lock + ": cannot lock the output directory: " + std::strerror(err);
    }
    release();
    return false;
  }
  // Ours now: say who holds it, for the message a second writer gets.
  const std::string who = "pid " + std::to_string(::getpid()) + ", " + program + "\n";
  if (::ftruncate(lock_fd_, 0) != 0 ||
      ::pwrite(lock_fd_, who.data(), who.size(), 0) != static_cast<ssize_t>(who.size())) {
    error = lock + ": cannot write the output directory's lock file: " + std::strerror(errno);
    release();
    return false;
  }
  return true;
}

std::string absolute_directory(const std::string& dir) {
  if (dir.empty()) return dir;
  std::error_code ec;
  std::filesystem::path p = std::filesystem::absolute(dir, ec);
  if (ec) return dir;
  std::string s = p.lexically_normal().string();
  while (s.size() > 1 && s.back() == '/') s.pop_back();
  return s;
}

}  // namespace malt
