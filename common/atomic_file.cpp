#include "atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "file_kind.hpp"

namespace malt {
namespace {

std::string os_reason(int err) { return std::strerror(err); }

bool is_symbolic_link(const std::string& path) {
  struct stat st {};
  return ::lstat(path.c_str(), &st) == 0 && S_ISLNK(st.st_mode);
}

// A write past RLIMIT_FSIZE raises SIGXFSZ, whose default action kills the
// process mid-write and leaves PATH.tmp behind. Ignored, the write fails
// with EFBIG instead, which commit() reports and cleans up like ENOSPC.
// Checked at every open (a forked child may have reset it); a handler the
// program installed itself is left alone.
void ignore_file_size_signal() {
  struct sigaction now {};
  if (::sigaction(SIGXFSZ, nullptr, &now) == 0 && now.sa_handler == SIG_DFL) std::signal(SIGXFSZ, SIG_IGN);
}

// fsync of the directory makes the rename durable. Some file systems cannot
// sync a directory (EINVAL, ENOTSUP): there the rename is as durable as the
// file system allows, which is not an error of ours.
bool sync_directory(const std::string& dir, std::string& error) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) {
    error = dir + ": cannot open the directory to sync it: " + os_reason(errno);
    return false;
  }
  const bool synced = ::fsync(fd) == 0 || errno == EINVAL || errno == ENOTSUP;
  const int err = errno;
  ::close(fd);
  if (!synced) error = dir + ": fsync of the directory failed: " + os_reason(err);
  return synced;
}

}  // namespace

bool ensure_directory(const std::string& dir, std::string& error) {
  if (dir.empty()) return true;  // the current directory
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) {
    error = dir + ": cannot create the directory: " + ec.message();
    return false;
  }
  if (!std::filesystem::is_directory(dir, ec)) {  // create_directories accepts an existing file silently
    error = dir + ": cannot create the directory: a file of that name is in the way";
    return false;
  }
  return true;
}

// ---- AtomicFile::Buffer: a std::streambuf writing to a file descriptor,
// so that the OS error of a failed write is kept and the same descriptor
// can be fsync'ed.

AtomicFile::Buffer::Buffer() : storage_(std::size_t{1} << 16) { setp(storage_.data(), storage_.data() + storage_.size()); }

void AtomicFile::Buffer::attach(int fd) {
  fd_ = fd;
  error_ = 0;
  setp(storage_.data(), storage_.data() + storage_.size());
}

std::streambuf::int_type AtomicFile::Buffer::overflow(int_type c) {
  if (!drain()) return traits_type::eof();
  if (!traits_type::eq_int_type(c, traits_type::eof())) {
    *pptr() = traits_type::to_char_type(c);
    pbump(1);
  }
  return traits_type::not_eof(c);
}

int AtomicFile::Buffer::sync() { return drain() ? 0 : -1; }

bool AtomicFile::Buffer::drain() {
  if (error_ != 0 || fd_ < 0) return false;
  const char* p = pbase();
  std::size_t left = static_cast<std::size_t>(pptr() - pbase());
  while (left > 0) {
    const ssize_t n = ::write(fd_, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      error_ = errno;
      return false;
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  setp(storage_.data(), storage_.data() + storage_.size());
  return true;
}

// ---- AtomicFile

bool AtomicFile::open(const std::string& path, std::string& error) {
  abandon();
  ignore_file_size_signal();
  path_ = path;
  target_ = path;
  if (path.empty()) {
    error = "an empty output file name";
    return false;
  }
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) {
    if (S_ISFIFO(st.st_mode) || S_ISCHR(st.st_mode)) return open_in_place(error);
    if (!S_ISREG(st.st_mode)) {
      error = path + ": is " + file_kind_name(st.st_mode) + ", not a regular file; refusing to replace it";
      return false;
    }
    if (is_symbolic_link(path)) {  // replace the file it points to, keep the link
      char* real = ::realpath(path.c_str(), nullptr);
      if (real == nullptr) {
        error = path + ": cannot follow the symbolic link: " + os_reason(errno);
        return false;
      }
      target_ = real;
      std::free(real);
    }
  } else if (errno == ENOENT && is_symbolic_link(path)) {
    error = path + ": is a symbolic link to nothing; refusing to replace it";
    return false;
  }  // any other reason (no such directory, permissions): opening PATH.tmp below names it
  const std::string tmp = temp_path();
  struct stat old_tmp {};
  if (::lstat(tmp.c_str(), &old_tmp) == 0 && !S_ISREG(old_tmp.st_mode)) {
    error = tmp + ": is " + std::string(file_kind_name(old_tmp.st_mode)) +
            ", not a regular file; refusing to use it as the temporary file";
    return false;
  }
  // O_NONBLOCK and O_NOFOLLOW: something swapped in since the check above
  // (a FIFO, a link) can neither block this open nor redirect it.
  fd_ = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_NONBLOCK | O_NOFOLLOW | O_CLOEXEC, 0666);
  if (fd_ < 0) {
    error = tmp + ": cannot open for writing: " + os_reason(errno);
    return false;
  }
  if (::fstat(fd_, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd_);
    fd_ = -1;
    error = tmp + ": is not a regular file; refusing to use it as the temporary file";
    return false;
  }
  mode_ = Mode::atomic;
  buffer_.attach(fd_);
  out_.clear();
  return true;
}

bool AtomicFile::open_in_place(std::string& error) {
  // PATH may be this program's own stdout (/dev/stdout, a pipe): what it
  // printed before comes out before the file.
  std::fflush(stdout);
  // O_NONBLOCK: a FIFO without a reader fails with ENXIO at once instead of
  // waiting for one; blocking writes are restored below.
  fd_ = ::open(path_.c_str(), O_WRONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd_ < 0) {
    const int err = errno;
    error = path_ + (err == ENXIO ? ": a FIFO that no process is reading; nothing was written"
                                  : ": cannot open for writing: " + os_reason(err));
    return false;
  }
  struct stat st {};
  const int flags = ::fcntl(fd_, F_GETFL);
  if (::fstat(fd_, &st) != 0 || !(S_ISFIFO(st.st_mode) || S_ISCHR(st.st_mode)) || flags < 0 ||
      ::fcntl(fd_, F_SETFL, flags & ~O_NONBLOCK) != 0) {
    ::close(fd_);
    fd_ = -1;
    error = path_ + ": cannot be written in place (it changed while being opened)";
    return false;
  }
  mode_ = Mode::in_place;
  buffer_.attach(fd_);
  out_.clear();
  return true;
}

void AtomicFile::detach() {
  fd_ = -1;
  mode_ = Mode::closed;
  buffer_.attach(-1);
}

bool AtomicFile::commit(std::string& error) {
  if (fd_ < 0) {
    error = path_ + ": not open for writing";
    return false;
  }
  const std::string tmp = temp_path();
  out_.flush();
  if (!out_) {
    const int err = buffer_.error();
    error = tmp + ": write failed" + (err != 0 ? ": " + os_reason(err) : std::string());
    abandon();
    return false;
  }
  if (mode_ == Mode::in_place) {  // a pipe or a device: nothing to sync or rename
    const int fd = fd_;
    detach();
    if (::close(fd) != 0) {
      error = path_ + ": close failed: " + os_reason(errno);
      return false;
    }
    return true;
  }
  if (::fsync(fd_) != 0) {
    error = tmp + ": fsync failed: " + os_reason(errno);
    abandon();
    return false;
  }
  const int fd = fd_;
  detach();
  if (::close(fd) != 0) {
    error = tmp + ": close failed: " + os_reason(errno);
    std::remove(tmp.c_str());
    return false;
  }
  // Checked again: what is at PATH now is what the rename replaces.
  struct stat st {};
  if (::lstat(target_.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
    error = target_ + ": became " + std::string(file_kind_name(st.st_mode)) + " while being written; refusing to "
            "replace it";
    std::remove(tmp.c_str());
    return false;
  }
  if (::rename(tmp.c_str(), target_.c_str()) != 0) {
    error = target_ + ": cannot rename " + tmp + " to it: " + os_reason(errno);
    std::remove(tmp.c_str());
    return false;
  }
  std::string dir = std::filesystem::path(target_).parent_path().string();
  return sync_directory(dir.empty() ? "." : dir, error);
}

void AtomicFile::abandon() {
  if (fd_ < 0) return;
  const bool remove_temp = mode_ == Mode::atomic;
  const std::string tmp = temp_path();
  ::close(fd_);
  detach();
  if (remove_temp) std::remove(tmp.c_str());
  out_.clear();
}

bool write_file_atomically(const std::string& path, std::string_view content, std::string& error) {
  AtomicFile file;
  if (!file.open(path, error)) return false;
  file.out().write(content.data(), static_cast<std::streamsize>(content.size()));
  return file.commit(error);
}

bool write_file_atomically(const std::string& path, const std::function<bool(std::ostream&, std::string&)>& body,
                           std::string& error) {
  AtomicFile file;
  if (!file.open(path, error)) return false;
  if (!body(file.out(), error)) return false;  // the destructor drops PATH.tmp
  return file.commit(error);
}

}  // namespace malt
