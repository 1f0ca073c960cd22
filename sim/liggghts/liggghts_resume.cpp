#include "liggghts/liggghts_resume.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <system_error>

#include "atomic_file.hpp"
#include "input_file.hpp"

namespace malt::sim {
namespace {

constexpr const char* kPrefix = "restart.";

// The step of a sample line ("step depth fx fy fz ztip"), -1 for a comment,
// a blank or a line that does not start with a step.
long step_of(const std::string& line) {
  const std::size_t first = line.find_first_not_of(" \t\r");
  if (first == std::string::npos || line[first] == '#') return -1;
  errno = 0;
  char* end = nullptr;
  const long step = std::strtol(line.c_str() + first, &end, 10);
  if (errno != 0 || end == line.c_str() + first || step < 0) return -1;
  return step;
}

// The newest step of `steps` below `last_force_step`, or -1.
long newest_complete(const std::vector<long>& steps, long last_force_step) {
  long best = -1;
  for (long s : steps)
    if (s < last_force_step) best = std::max(best, s);
  return best;
}

}  // namespace

std::vector<long> liggghts_restart_steps(const std::string& dir) {
  std::vector<long> steps;
  std::error_code ec;
  for (std::filesystem::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.rfind(kPrefix, 0) != 0 || name.size() == std::char_traits<char>::length(kPrefix)) continue;
    const std::string digits = name.substr(std::char_traits<char>::length(kPrefix));
    if (digits.find_first_not_of("0123456789") != std::string::npos) continue;
    steps.push_back(std::strtol(digits.c_str(), nullptr, 10));
  }
  std::sort(steps.begin(), steps.end());
  return steps;
}

long last_force_step(const std::string& forces_path) {
  std::string text, error;
  if (!read_input_file(forces_path, "LIGGGHTS force file", InputKind::regular_file, text, error)) return -1;
  std::istringstream in(text);
  std::string line;
  long last = -1;
  // Only complete lines: a last line without its newline may be cut short.
  while (std::getline(in, line))
    if (!in.eof()) last = std::max(last, step_of(line));
  return last;
}

void remove_stale_restarts(const std::string& dir, long last_force_step) {
  const std::vector<long> steps = liggghts_restart_steps(dir);
  const long keep = newest_complete(steps, last_force_step);
  std::error_code ec;
  for (long s : steps)
    if (s < keep) std::filesystem::remove(dir + "/" + kPrefix + std::to_string(s), ec);
}

long resumable_restart_step(const std::string& dir, const std::string& forces_path, std::string& error) {
  const std::vector<long> steps = liggghts_restart_steps(dir);
  const long last = last_force_step(forces_path);
  const long step = newest_complete(steps, last);
  if (step < 0)
    error = dir + ": no complete LIGGGHTS restart file of the penetration (restart.STEP, one every restart_every "
            "steps of in.penetration, complete once " + forces_path + " has a later sample): run the scene again "
            "from its start";
  return step;
}

bool keep_forces_up_to(const std::string& forces_path, long step, std::string& error) {
  std::string text;
  if (!read_input_file(forces_path, "LIGGGHTS force file", InputKind::regular_file, text, error)) return false;
  std::istringstream in(text);
  std::string line, kept;
  while (std::getline(in, line)) {
    if (in.eof() && !text.empty() && text.back() != '\n') break;  // a cut-short last line
    const long s = step_of(line);
    if (s > step) break;
    kept += line + "\n";
  }
  return write_file_atomically(forces_path, kept, error);
}

}  // namespace malt::sim
