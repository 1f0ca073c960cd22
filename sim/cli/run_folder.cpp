#include "cli/run_folder.hpp"

#include <filesystem>
#include <system_error>

#include "atomic_file.hpp"

namespace malt::sim {

bool write_run_scene(const std::string& dir, const std::string& text, std::string& error) {
  return ensure_directory(dir, error) && write_file_atomically(dir + "/scene.toml", text, error);
}

std::string checkpoint_to_resume(const std::string& dir) {
  std::error_code ec;
  const std::string path = dir + "/checkpoint.bin";
  return std::filesystem::is_regular_file(path, ec) ? path : "";
}

}  // namespace malt::sim
