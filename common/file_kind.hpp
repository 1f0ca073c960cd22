// The kind of a file system entry in words, for errors that say why a path
// was refused ("out/run.lcm: is a directory, not a regular file").
#pragma once
#include <sys/types.h>

namespace malt {

/// "a regular file", "a directory", "a FIFO", "a character device", "a
/// block device", "a socket", "a symbolic link" or "an unknown kind of
/// file", from a stat() st_mode.
const char* file_kind_name(mode_t mode);

}  // namespace malt
