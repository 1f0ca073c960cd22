// Files that a reader (or a crash) never sees half-written: the content goes
// to PATH.tmp in the same directory, which is flushed and fsync'ed, renamed
// over PATH (atomic on one file system), and then the directory is fsync'ed
// so that the rename itself survives a power cut. On any failure PATH is
// left as it was and PATH.tmp is removed. Errors name the path and the
// operating system's reason.
#pragma once
#include <functional>
#include <ostream>
#include <streambuf>
#include <string>
#include <string_view>
#include <vector>

namespace malt {

/// Creates `dir` and every missing parent (mkdir -p); an existing directory
/// is fine, and "" is the current directory. False, with `error` naming the
/// directory and the reason, otherwise.
bool ensure_directory(const std::string& dir, std::string& error);

/// A file written by streaming (logs, meshes): open(), write to out(), then
/// commit(). Destroyed without a successful commit, it removes PATH.tmp and
/// leaves PATH untouched.
class AtomicFile {
 public:
  AtomicFile() = default;
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile() { abandon(); }

  /// Creates (or truncates) PATH.tmp; the parent directory must exist.
  bool open(const std::string& path, std::string& error);
  std::ostream& out() { return out_; }
  /// Flush, fsync PATH.tmp, rename it over PATH, fsync the directory.
  bool commit(std::string& error);
  /// Drops PATH.tmp, if still open (nothing is renamed).
  void abandon();
  bool is_open() const { return fd_ >= 0; }
  const std::string& path() const { return path_; }
  std::string temp_path() const { return path_ + ".tmp"; }

 private:
  // Writes straight to the descriptor (kept for fsync) and keeps the errno
  // of a failed write for the error message.
  class Buffer : public std::streambuf {
   public:
    Buffer();
    void attach(int fd);  ///< -1: detached (pending bytes are dropped)
    int error() const { return error_; }

   protected:
    int_type overflow(int_type c) override;
    int sync() override;

   private:
    bool drain();
    std::vector<char> storage_;
    int fd_{-1};
    int error_{0};
  };

  int fd_{-1};
  Buffer buffer_;
  std::ostream out_{&buffer_};
  std::string path_;
};

/// The whole file at once.
bool write_file_atomically(const std::string& path, std::string_view content, std::string& error);

/// `body` writes the content and returns false (with `error` set) to abandon
/// the file.
bool write_file_atomically(const std::string& path, const std::function<bool(std::ostream&, std::string&)>& body,
                           std::string& error);

}  // namespace malt
