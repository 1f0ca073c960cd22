#include "cli/scripts_dir.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <climits>

namespace malt::cli {
namespace {

// The directory of this program's executable, "" when Linux cannot say.
std::string executable_dir() {
  char buf[PATH_MAX];
  const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) return "";
  const std::string path(buf, static_cast<std::size_t>(n));
  const std::size_t slash = path.rfind('/');
  return slash == std::string::npos ? "" : path.substr(0, slash);
}

bool is_regular_file(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

}  // namespace

std::string scripts_dir() {
  const std::string exe_dir = executable_dir();
  if (!exe_dir.empty()) {
    const std::string installed = exe_dir + "/" + MALT_SCRIPTS_FROM_BINDIR;
    if (is_regular_file(installed + "/plot_validation.py")) return installed;
  }
  return MALT_SCRIPTS_DIR;
}

}  // namespace malt::cli
