// Helpers of the hostile file tests: a scratch directory per test, whole
// files, and device nodes made inside the scratch directory (so that a
// broken writer can only ever replace a copy, never /dev/null itself).
#pragma once
#include <gtest/gtest.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace hostile {
namespace fs = std::filesystem;

inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void put(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

/// A fresh, empty directory per test.
inline std::string scratch_dir(const std::string& name) {
  const fs::path dir =
      fs::path(::testing::TempDir()) / ("malt_hostile_files_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

/// The kind of what `path` names, without following a link.
inline mode_t kind_of(const std::string& path) {
  struct stat st {};
  return ::lstat(path.c_str(), &st) == 0 ? (st.st_mode & S_IFMT) : 0;
}

/// A character device node `dir/name` with the numbers of a system one
/// (1,3: null; 1,7: full), or "" where this user or file system cannot make
/// one that opens (not root, a nodev mount).
inline std::string device_copy(const std::string& dir, const std::string& name, unsigned major, unsigned minor) {
  const std::string path = dir + "/" + name;
  if (::mknod(path.c_str(), S_IFCHR | 0666, makedev(major, minor)) != 0) return "";
  const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd < 0) {
    ::unlink(path.c_str());
    return "";
  }
  ::close(fd);
  return path;
}

/// A file's names in `dir` that end in ".tmp".
inline std::string temp_files_in(const std::string& dir) {
  std::string out;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    if (n.size() >= 4 && n.compare(n.size() - 4, 4, ".tmp") == 0) out += n + " ";
  }
  return out;
}

}  // namespace hostile
