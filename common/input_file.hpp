// Opening an input file the same way in every program (docs/files.md): it
// must be a regular file, or a FIFO (a shell's <(...) or a named pipe)
// where the reader reads it once from start to end and says so, and it must
// be readable. A directory, a device, a socket or a missing file is refused
// before any byte is read, with an error naming the path, what the file is
// for and why ("out/sim: cannot read the scene file: it is a directory").
#pragma once
#include <string>

namespace malt {

enum class InputKind {
  regular_file,  ///< read more than once, or with seeks (checkpoints, beds, LCM logs)
  file_or_fifo,  ///< read once, start to end (scenes, configurations, text logs)
};

/// Checks `path` before a reader opens it. `what` names the file in the
/// error ("scene file", "checkpoint").
bool check_input_file(const std::string& path, const char* what, InputKind kind, std::string& error);

/// check_input_file(), then the whole content; a read error is reported
/// with the operating system's reason.
bool read_input_file(const std::string& path, const char* what, InputKind kind, std::string& content,
                     std::string& error);

}  // namespace malt
