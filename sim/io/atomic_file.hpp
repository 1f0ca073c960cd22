// Writes a file so that a reader never sees half of it: the content goes to
// PATH.tmp, which is renamed over PATH only once it was written completely
// (rename is atomic on one file system). A run that is killed mid-write, or a
// viewer that polls the output directory, then sees the old file or the new
// one, never a truncated mix.
#pragma once
#include <functional>
#include <ostream>
#include <string>

namespace malt::sim {

/// `body` writes the content and returns false (with `error` set) to abandon
/// the file. On any failure PATH is left as it was and PATH.tmp is removed.
bool write_file_atomically(const std::string& path, const std::function<bool(std::ostream&, std::string&)>& body,
                           std::string& error);

}  // namespace malt::sim
