#include "atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>

namespace malt {
namespace {

std::string os_reason(int err) { return std::strerror(err); }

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
  path_ = path;
  const std::string tmp = temp_path();
  fd_ = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd_ < 0) {
    error = tmp + ": cannot open for writing: " + os_reason(errno);
    return false;
  }
  buffer_.attach(fd_);
  out_.clear();
  return true;
}

bool AtomicFile::commit(std::string& error) {
  const std::string tmp = temp_path();
  if (fd_ < 0) {
    error = path_ + ": not open for writing";
    return false;
  }
  out_.flush();
  if (!out_) {
    const int err = buffer_.error();
    error = tmp + ": write failed" + (err != 0 ? ": " + os_reason(err) : std::string());
    abandon();
    return false;
  }
  if (::fsync(fd_) != 0) {
    error = tmp + ": fsync failed: " + os_reason(errno);
    abandon();
    return false;
  }
  const int fd = fd_;
  fd_ = -1;
  buffer_.attach(-1);
  if (::close(fd) != 0) {
    error = tmp + ": close failed: " + os_reason(errno);
    std::remove(tmp.c_str());
    return false;
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path_, ec);
  if (ec) {
    error = path_ + ": cannot rename " + tmp + " to it: " + ec.message();
    std::remove(tmp.c_str());
    return false;
  }
  std::string dir = std::filesystem::path(path_).parent_path().string();
  return sync_directory(dir.empty() ? "." : dir, error);
}

void AtomicFile::abandon() {
  if (fd_ < 0) return;
  ::close(fd_);
  fd_ = -1;
  buffer_.attach(-1);
  std::remove(temp_path().c_str());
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
