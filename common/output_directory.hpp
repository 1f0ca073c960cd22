// Where a program writes its results (docs/files.md). The directory is
// named (an empty name is refused: joined with "/file" it would be the file
// system's root), a relative name is taken against the working directory,
// and it is created if missing. One writer at a time: open() takes an
// advisory lock (flock) on DIR/.malt.lock, held until this object goes
// away (the process ends), and refuses a directory whose lock another
// process holds, naming that process. The lock file itself stays; it holds
// the holder's pid and program.
#pragma once
#include <string>

namespace malt {

inline constexpr const char* kOutputLockName = ".malt.lock";

class OutputDirectory {
 public:
  OutputDirectory() = default;
  OutputDirectory(const OutputDirectory&) = delete;
  OutputDirectory& operator=(const OutputDirectory&) = delete;
  ~OutputDirectory();

  /// Creates `dir` (mkdir -p) and locks it for `program` (for the message
  /// a second writer gets). False, with `error`, when the name is empty,
  /// the directory cannot be made, or another process holds it (then
  /// in_use() is true).
  bool open(const std::string& dir, const std::string& program, std::string& error);
  bool in_use() const { return in_use_; }
  const std::string& path() const { return path_; }
  /// path()/name.
  std::string file(const std::string& name) const { return path_ + "/" + name; }

 private:
  void release();
  int lock_fd_{-1};
  bool in_use_{false};
  std::string path_;
};

/// `dir` as an absolute, normalised path (relative: against the working
/// directory). "" stays "".
std::string absolute_directory(const std::string& dir);

}  // namespace malt
