#include "cli/child_process.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <thread>

namespace malt::sim {

std::string find_in_path(const std::string& name) {
  if (name.find('/') != std::string::npos) return access(name.c_str(), X_OK) == 0 ? name : "";
  const char* path = std::getenv("PATH");
  const std::string dirs = path ? path : "";
  for (std::size_t start = 0; start <= dirs.size();) {
    std::size_t colon = dirs.find(':', start);
    if (colon == std::string::npos) colon = dirs.size();
    const std::string dir = colon > start ? dirs.substr(start, colon - start) : ".";
    const std::string candidate = dir + "/" + name;
    struct stat st {};
    if (stat(candidate.c_str(), &st) == 0 && S_ISREG(st.st_mode) && access(candidate.c_str(), X_OK) == 0)
      return candidate;
    start = colon + 1;
  }
  return "";
}

ChildProcess::~ChildProcess() {
  if (pid_ > 0 && !reaped_) stop(5.0);
}

bool ChildProcess::start(const std::vector<std::string>& argv, const std::string& dir,
                         const std::string& output_path, std::string& error) {
  // Everything the child needs is prepared before fork: it only calls
  // async-signal-safe functions until exec.
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const int out = open(output_path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (out < 0) {
    error = output_path + ": " + std::strerror(errno);
    return false;
  }
  const int in = open("/dev/null", O_RDONLY | O_CLOEXEC);
  const pid_t pid = fork();
  if (pid < 0) {
    error = std::string("fork: ") + std::strerror(errno);
    close(out);
    if (in >= 0) close(in);
    return false;
  }
  if (pid == 0) {
    setpgid(0, 0);
    signal(SIGINT, SIG_DFL);
    signal(SIGTERM, SIG_DFL);
    if (in >= 0) dup2(in, STDIN_FILENO);
    dup2(out, STDOUT_FILENO);
    dup2(out, STDERR_FILENO);
    if (chdir(dir.c_str()) != 0) _exit(126);
    execv(args[0], args.data());
    static const char msg[] = "malt-sim: exec failed\n";
    (void)!write(STDERR_FILENO, msg, sizeof msg - 1);
    _exit(127);
  }
  setpgid(pid, pid);  // also here: whichever of the two runs first, the group exists before a stop
  close(out);
  if (in >= 0) close(in);
  pid_ = pid;
  reaped_ = false;
  return true;
}

bool ChildProcess::ended() {
  if (pid_ <= 0 || reaped_) return true;
  const pid_t r = waitpid(pid_, &wait_status_, WNOHANG);
  if (r == pid_) reaped_ = true;
  return reaped_;
}

void ChildProcess::stop(double grace_s) {
  if (ended()) return;
  kill(-pid_, SIGTERM);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(grace_s);
  while (!ended() && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  if (!ended()) {
    kill(-pid_, SIGKILL);
    if (waitpid(pid_, &wait_status_, 0) == pid_) reaped_ = true;
  }
  // Ranks mpirun left behind in the group (it normally takes them with it).
  kill(-pid_, SIGKILL);
}

std::string ChildProcess::status() const {
  if (!reaped_) return "still running";
  if (WIFEXITED(wait_status_)) return "exit status " + std::to_string(WEXITSTATUS(wait_status_));
  if (WIFSIGNALED(wait_status_)) {
    const int sig = WTERMSIG(wait_status_);
    const char* name = strsignal(sig);
    return "killed by signal " + std::to_string(sig) + " (" + (name ? name : "?") + ")";
  }
  return "ended (wait status " + std::to_string(wait_status_) + ")";
}

bool ChildProcess::succeeded() const { return reaped_ && WIFEXITED(wait_status_) && WEXITSTATUS(wait_status_) == 0; }

}  // namespace malt::sim
