// LCM event log files (the format lcm-logger writes and lcm-logplayer reads),
// read and written by our own code so that damage is diagnosed precisely:
// every event is  sync 0xEDA1DA01 | event number i64 | utime i64 |
// channel length i32 | data length i32 | channel | data   (big-endian).
#pragma once
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "atomic_file.hpp"

namespace malt::lcmlog {

struct Event {
  std::int64_t number{0};
  std::int64_t utime{0};  ///< [us]
  std::string channel;
  std::vector<std::uint8_t> data;
};

/// A problem met while reading, with its byte offset in the file.
struct LogIssue {
  std::uint64_t offset{0};
  std::string what;
};

class EventLogReader {
 public:
  /// Opens `path`; false (and error()) when it cannot be opened.
  bool open(const std::string& path);
  /// Next intact event. On damage (bad sync word, absurd lengths, a
  /// truncated tail) the issue is recorded and the reader resynchronises on
  /// the next sync word, so one corrupt event loses only itself.
  bool next(Event& out);
  const std::vector<LogIssue>& issues() const { return issues_; }
  const std::string& error() const { return error_; }
  const std::string& path() const { return path_; }
  ~EventLogReader();

 private:
  bool read_exact(void* buf, std::size_t n);
  bool resync();
  std::FILE* file_{nullptr};
  std::string path_;
  std::string error_;
  std::vector<LogIssue> issues_;
  std::uint64_t offset_{0};
};

class EventLogWriter {
 public:
  /// Writes to "<path>.tmp"; commit() makes it <path> (atomic_file.hpp). A
  /// writer destroyed before commit() leaves no log under either name.
  bool open(const std::string& path);
  bool write(std::int64_t utime, const std::string& channel, const void* data, std::size_t size);
  bool commit();
  const std::string& error() const { return error_; }

 private:
  AtomicFile file_;
  std::string error_;
  std::int64_t number_{0};
};

constexpr std::uint32_t kSyncWord = 0xEDA1DA01U;
constexpr std::uint32_t kMaxChannelLength = 256;
constexpr std::uint32_t kMaxDataLength = 64U << 20;

}  // namespace malt::lcmlog
