#include "lcmlog/event_log.hpp"

#include <cerrno>
#include <cstring>

#include "input_file.hpp"

namespace malt::lcmlog {
namespace {

std::uint64_t load_be(const std::uint8_t* p, int bytes) {
  std::uint64_t v = 0;
  for (int i = 0; i < bytes; ++i) v = (v << 8) | p[i];
  return v;
}

void store_be(std::uint8_t* p, std::uint64_t v, int bytes) {
  for (int i = bytes - 1; i >= 0; --i) {
    p[i] = static_cast<std::uint8_t>(v & 0xFFU);
    v >>= 8;
  }
}

constexpr std::size_t kHeaderSize = 4 + 8 + 8 + 4 + 4;

}  // namespace

EventLogReader::~EventLogReader() {
  if (file_ != nullptr) std::fclose(file_);
}

bool EventLogReader::open(const std::string& path) {
  path_ = path;
  // A regular file: resynchronising after damage seeks back.
  if (!check_input_file(path, "LCM log", InputKind::regular_file, error_)) return false;
  file_ = std::fopen(path.c_str(), "rb");
  if (file_ == nullptr) {
    error_ = "cannot open LCM log " + path + ": " + std::strerror(errno);
    return false;
  }
  return true;
}

bool EventLogReader::read_exact(void* buf, std::size_t n) {
  const std::size_t got = std::fread(buf, 1, n, file_);
  offset_ += got;
  return got == n;
}

bool EventLogReader::resync() {
  // Slide a 4-byte window until it holds the sync word.
  std::uint32_t window = 0;
  int filled = 0;
  int c = 0;
  while ((c = std::fgetc(file_)) != EOF) {
    ++offset_;
    window = (window << 8) | static_cast<std::uint32_t>(c);
    if (++filled >= 4 && window == kSyncWord) {
      if (std::fseek(file_, -4, SEEK_CUR) != 0) return false;
      offset_ -= 4;
      return true;
    }
  }
  return false;
}

bool EventLogReader::next(Event& out) {
  if (file_ == nullptr) return false;
  for (;;) {
    const std::uint64_t start = offset_;
    std::uint8_t h[kHeaderSize];
    const std::size_t got = std::fread(h, 1, kHeaderSize, file_);
    offset_ += got;
    if (got == 0) {  // the end of the file, or a read error (reported, not taken for the end)
      if (std::ferror(file_) != 0) issues_.push_back({start, std::string("read error: ") + std::strerror(errno)});
      return false;
    }
    if (got < kHeaderSize) {
      issues_.push_back({start, "truncated event header (" + std::to_string(got) + " of 28 bytes) at end of file"});
      return false;
    }
    const auto sync = static_cast<std::uint32_t>(load_be(h, 4));
    const auto channel_len = static_cast<std::uint32_t>(load_be(h + 20, 4));
    const auto data_len = static_cast<std::uint32_t>(load_be(h + 24, 4));
    if (sync != kSyncWord || channel_len == 0 || channel_len > kMaxChannelLength || data_len > kMaxDataLength) {
      issues_.push_back({start, sync != kSyncWord ? "bad sync word, skipping to the next event"
                                                  : "implausible channel or data length, skipping to the next event"});
      if (std::fseek(file_, static_cast<long>(start + 1), SEEK_SET) != 0) return false;
      offset_ = start + 1;
      if (!resync()) return false;
      continue;
    }
    out.number = static_cast<std::int64_t>(load_be(h + 4, 8));
    out.utime = static_cast<std::int64_t>(load_be(h + 12, 8));
    out.channel.assign(channel_len, '\0');
    out.data.resize(data_len);
    if (!read_exact(out.channel.data(), channel_len) || (data_len > 0 && !read_exact(out.data.data(), data_len))) {
      issues_.push_back({start, "truncated event (channel '" + out.channel.substr(0, 64) + "') at end of file"});
      return false;
    }
    return true;
  }
}

bool EventLogWriter::open(const std::string& path) { return file_.open(path, error_); }

bool EventLogWriter::write(std::int64_t utime, const std::string& channel, const void* data, std::size_t size) {
  if (!file_.is_open()) return false;
  std::uint8_t h[kHeaderSize];
  store_be(h, kSyncWord, 4);
  store_be(h + 4, static_cast<std::uint64_t>(number_++), 8);
  store_be(h + 12, static_cast<std::uint64_t>(utime), 8);
  store_be(h + 20, channel.size(), 4);
  store_be(h + 24, size, 4);
  std::ostream& out = file_.out();
  out.write(reinterpret_cast<const char*>(h), kHeaderSize);
  out.write(channel.data(), static_cast<std::streamsize>(channel.size()));
  if (size > 0) out.write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
  if (!out) {
    const int err = file_.write_errno();
    error_ = file_.temp_path() + ": write failed" + (err != 0 ? ": " + std::string(std::strerror(err)) : "");
    return false;
  }
  return true;
}

bool EventLogWriter::commit() { return file_.is_open() && file_.commit(error_); }

}  // namespace malt::lcmlog
