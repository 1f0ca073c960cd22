// What `malt-sim run --engine liggghts` learns from LIGGGHTS's log as it
// grows: the version in its banner, the deck's "MALT ..." markers (phase,
// the bed's packing and surface), the step and grain count of its thermo
// lines, and its ERROR lines. Fed line by line; knows nothing of files.
#pragma once
#include <string>
#include <vector>

namespace malt::sim {

struct LiggghtsLog {
  std::string version;            ///< "LIGGGHTS-PUBLIC 3.8.0" from the banner; "" until seen
  std::string phase{"start"};     ///< the deck's last "MALT phase NAME" (settle, relax, penetrate)
  long step{-1};                  ///< step of the last thermo line (penetrate counts from 0)
  long atoms{-1};                 ///< grains in the last thermo line
  bool bed_measured{false};       ///< the "MALT bed: psi = P, surface = H m" line was seen
  double packing{0};              ///< its psi [-]
  double surface{0};              ///< its surface height [m]
  bool done{false};               ///< "MALT done": the deck ran to its end
  std::vector<std::string> errors;  ///< every "ERROR..." line, as written

  /// Takes one line of the log (no newline).
  void feed(const std::string& line);
};

/// Reads the lines appended to a file since the last call; a last line
/// without its newline is held back until it is complete. A file that does
/// not exist yet reads as empty.
class GrowingFile {
 public:
  explicit GrowingFile(std::string path) : path_(std::move(path)) {}
  /// The complete new lines (false with `error` if the file cannot be read).
  bool new_lines(std::vector<std::string>& lines, std::string& error);
  /// The held-back partial line, if any (once the writer is gone).
  std::string rest() const { return partial_; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  long long offset_{0};
  std::string partial_;
};

}  // namespace malt::sim
