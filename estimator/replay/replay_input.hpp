// Replay inputs: a candump log (can-utils format) or an LCM log of DEM runs,
// read into one time-ordered list of bus frames. Bad lines are reported with
// file and line and skipped, or stop the read, as the caller chooses.
#pragma once
#include <string>
#include <vector>

#include "can/candump.hpp"
#include "can/ids.hpp"
#include "malt/params.hpp"
#include "replay/timeline.hpp"

namespace malt::replay {

enum class OnError { skip, fatal };

struct InputIssue {
  std::string where;  ///< "file:line" (candump) or "file event N" (LCM)
  std::string what;
};

/// The model a DEM run header describes (modified model, Table 7).
struct DemModel {
  bool present{false};
  std::string run_id;
  Soil soil;
  Intruder intruder;
  Options options;
};

struct Input {
  std::vector<can::LogFrame> frames;
  std::vector<InputIssue> issues;
  long comment_lines{0};
  long dropcount_lines{0};
  long unknown_id_frames{0};  ///< frames on ids that are none of the node's (skipped)
  long other_run_samples{0};  ///< LCM input: samples of runs other than the replayed one
  bool complete{true};        ///< false when a fatal error stopped the read
  DemModel dem;               ///< LCM input: the first run's header
  long discontinuities{0};    ///< timestamp jumps beyond the bound (replay/timeline.hpp), resynchronised
  long damaged_headers{0};    ///< LCM input: run headers that do not decode (never a silent default model)
};

/// True when the frame uses one of the node's messages (DEPTH, FORCE, STATUS,
/// PARAM, MEASURED_FORCE, SOIL_ESTIMATE); J1939: by PGN, whatever the source address.
bool is_node_frame(const can::IdConfig& ids, const can::Frame& f);

/// Reads a candump -l / -L log. Comment lines (# or ;) and DROPCOUNT lines are
/// tolerated and counted; timestamps going backwards are an issue (the frame
/// is skipped, never reordered); a jump of more than `max_gap` either way is
/// a discontinuity, reported, after which the clock resynchronises
/// (replay/timeline.hpp: the frames' times are then the virtual clock's).
/// Frames on unknown ids are skipped and counted; the first of each id is
/// reported with its line.
bool read_candump(const std::string& path, const can::IdConfig& ids, OnError policy, Input& out,
                  std::string& error, can::Micros max_gap = kDefaultMaxGap);

/// Reads an LCM log of DEM runs (msgs/lcm): each penetration sample becomes
/// a DEPTH frame (counter, CRC) followed by a MEASURED_FORCE frame with the
/// DEM force, on the sample's simulated time line. The first run's header
/// gives `out.dem` (its soil and intruder); other runs are skipped.
/// `run_id` picks the run (empty: the first in the log). A header that does
/// not decode is counted (`damaged_headers`): the caller must not fall back
/// to a default model in its place. Sample times follow the same timeline
/// rules as read_candump().
bool read_dem_lcm(const std::string& path, const can::IdConfig& ids, const std::string& run_id, OnError policy,
                  Input& out, std::string& error, can::Micros max_gap = kDefaultMaxGap);

}  // namespace malt::replay
