// Writes a file atomically: into "<path>.tmp", then rename over <path>, so a
// reader (or a crash) never sees half a file.
#pragma once
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

namespace malt::cli {

inline bool write_file_atomically(const std::string& path, const std::string& content, std::string* error) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << content;
    out.flush();
    if (!out) {
      if (error) *error = "cannot write " + tmp;
      return false;
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    if (error) *error = "cannot rename " + tmp + " to " + path;
    std::remove(tmp.c_str());
    return false;
  }
  return true;
}

}  // namespace malt::cli
