// A program started by malt-sim and watched to its end (mpirun for the
// LIGGGHTS engine): fork/exec in its own process group, so that a terminal's
// Ctrl-C reaches malt-sim only and malt-sim decides how the child stops,
// and so that stopping it reaches every process it started (the ranks).
#pragma once
#include <sys/types.h>

#include <string>
#include <vector>

namespace malt::sim {

/// The path the shell would run for `name` (searched in PATH), or "".
std::string find_in_path(const std::string& name);

class ChildProcess {
 public:
  ChildProcess() = default;
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;
  /// Stops a child still running (stop()).
  ~ChildProcess();

  /// Starts argv[0] (a path) with `argv` in directory `dir`, stdin from
  /// /dev/null, stdout and stderr appended to `output_path`.
  bool start(const std::vector<std::string>& argv, const std::string& dir, const std::string& output_path,
             std::string& error);
  /// Without blocking: true once the child has ended (then status() says how).
  bool ended();
  /// SIGTERM to the child's process group, up to `grace_s` to end, then
  /// SIGKILL to the group; returns once the child is reaped.
  void stop(double grace_s);
  /// "exit status N" or "killed by signal N (NAME)".
  std::string status() const;
  /// It ended by exit(0).
  bool succeeded() const;

 private:
  pid_t pid_{-1};
  bool reaped_{false};
  int wait_status_{0};
};

}  // namespace malt::sim
