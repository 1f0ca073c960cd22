// Files that a reader (or a crash) never sees half-written: the content goes
// to PATH.tmp in the same directory, which is flushed and fsync'ed, renamed
// over PATH (atomic on one file system), and then the directory is fsync'ed
// so that the rename itself survives a power cut. On any failure PATH is
// left as it was and PATH.tmp is removed. Errors name the path and the
// operating system's reason.
//
// What PATH may already be (docs/files.md):
//  - nothing, or a regular file: replaced atomically as above. A symbolic
//    link to a regular file: the file it points to is replaced (the temp
//    file goes beside it), and the link stays.
//  - a FIFO or a character device (a shell's pipe, /dev/null, /dev/stdout,
//    /dev/full): written in place, in order, with no temp file and no
//    rename, since a stream has no old content to keep; a write error
//    (ENOSPC from /dev/full) is reported like any other. A FIFO that no
//    process is reading is an error at once, not a wait.
//  - anything else (a directory, a block device, a socket, a link to
//    nothing): refused by open(); it is never renamed over.
// PATH.tmp must be absent or a regular file (a stale one from a crash is
// reused); anything else in its place is refused too.
//
// open() sets SIGXFSZ to be ignored (where it has its default action), so a
// write past the file-size limit (ulimit -f) fails with EFBIG, reported and
// cleaned up like ENOSPC, instead of killing the program with PATH.tmp left
// behind.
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

  /// Creates (or truncates) PATH.tmp, or opens a FIFO or character device
  /// in place; the parent directory must exist. Refuses any other kind of
  /// file at PATH (see above).
  bool open(const std::string& path, std::string& error);
  std::ostream& out() { return out_; }
  /// Flush, fsync PATH.tmp, rename it over PATH, fsync the directory (in
  /// place: flush and close).
  bool commit(std::string& error);
  /// Drops PATH.tmp, if still open (nothing is renamed). Bytes already
  /// written to a FIFO or device cannot be taken back.
  void abandon();
  bool is_open() const { return fd_ >= 0; }
  /// The errno of the write that failed (out() is bad), or 0.
  int write_errno() const { return buffer_.error(); }
  /// True when open() found a FIFO or character device at PATH.
  bool in_place() const { return mode_ == Mode::in_place; }
  const std::string& path() const { return path_; }
  /// Where the bytes go until commit(): PATH.tmp beside the file PATH
  /// names, or PATH itself when written in place.
  std::string temp_path() const { return mode_ == Mode::in_place ? target_ : target_ + ".tmp"; }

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
  enum class Mode { closed, atomic, in_place };

  bool open_in_place(std::string& error);
  void detach();

  int fd_{-1};
  Mode mode_{Mode::closed};
  Buffer buffer_;
  std::ostream out_{&buffer_};
  std::string path_;    ///< as the caller named it (messages)
  std::string target_;  ///< the file renamed over: path_, or the regular file a link at path_ points to
};

/// The whole file at once.
bool write_file_atomically(const std::string& path, std::string_view content, std::string& error);

/// `body` writes the content and returns false (with `error` set) to abandon
/// the file.
bool write_file_atomically(const std::string& path, const std::function<bool(std::ostream&, std::string&)>& body,
                           std::string& error);

}  // namespace malt
