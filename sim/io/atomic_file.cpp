#include "io/atomic_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>

namespace malt::sim {

bool write_file_atomically(const std::string& path, const std::function<bool(std::ostream&, std::string&)>& body,
                           std::string& error) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) {
      error = tmp + ": cannot open for writing: " + std::strerror(errno);
      return false;
    }
    if (!body(out, error)) {
      out.close();
      std::remove(tmp.c_str());
      return false;
    }
    out.flush();
    if (!out) {  // disk full, I/O error: the stream says so only here
      error = tmp + ": write failed";
      out.close();
      std::remove(tmp.c_str());
      return false;
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    error = path + ": cannot rename " + tmp + " to it: " + std::strerror(errno);
    std::remove(tmp.c_str());
    return false;
  }
  return true;
}

}  // namespace malt::sim
