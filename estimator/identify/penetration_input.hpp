// What `malt identify` reads: penetration samples (tip depth, measured force)
// from a CSV, a candump log (DEPTH and MEASURED_FORCE frames, decoded with
// the DBC codec) or a DEM LCM log (one run per header). Every sample keeps
// where it came from, so that a sample the identifier rejects is named by
// file:line; bad input is an issue with its place, and the good part is kept.
#pragma once
#include <string>
#include <vector>

#include "can/ids.hpp"
#include "can/frame.hpp"
#include "malt_rt/dem_run_header_t.hpp"

namespace malt::identify {

enum class InputFormat { csv, candump, dem_lcm };
const char* format_name(InputFormat f);

/// The format of a file, the replay's way (replay_command: `.lcm` is an LCM
/// log) and by content: LCM's sync word, a candump line "(seconds) iface
/// id#data", else CSV. False (and `error`) when the file cannot be read.
bool detect_format(const std::string& path, InputFormat& out, std::string& error);

struct Sample {
  double depth{0};  ///< [m]
  double force{0};  ///< [N]
  long place{0};    ///< line (CSV, candump) or the sample's index in its run (LCM)
};

struct PenetrationRun {
  std::string name;  ///< the DEM run id; the file for CSV and candump
  std::vector<Sample> samples;
  bool has_header{false};  ///< DEM: the run's header, its bed and intruder
  malt_rt::dem_run_header_t header;
};

struct InputIssue {
  std::string where;  ///< "file:line" or "file event N" / "file byte N"
  std::string what;
};

struct PenetrationInput {
  InputFormat format{InputFormat::csv};
  std::string path;
  std::vector<PenetrationRun> runs;
  std::vector<InputIssue> issues;
  long ignored_frames{0};  ///< candump: frames that are neither DEPTH nor MEASURED_FORCE
  long unpaired_forces{0}; ///< candump: MEASURED_FORCE with no fresh DEPTH before it (unused, as on the node)
  long other_channel_events{0};  ///< DEM LCM: events on channels other than the run's (strain rate, ...)
  /// "file:line" (CSV, candump) or "file: run 'R' sample N" (LCM) of a sample.
  std::string where(const PenetrationRun& run, const Sample& s) const;
};

/// Candump pairing, the node's rule (node_core: MEASURED_FORCE at the last
/// DEPTH while it is fresh).
struct CandumpSettings {
  can::IdConfig ids{};
  can::Micros depth_timeout{100000};  ///< NodeConfig::depth_timeout [us]
};

/// Reads `path` in the format detected. False only when nothing can be read
/// (no such file, not readable); damage is in `out.issues`.
bool read_penetration_input(const std::string& path, const CandumpSettings& candump, PenetrationInput& out,
                            std::string& error);

}  // namespace malt::identify
