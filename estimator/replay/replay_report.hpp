// What a replay shows: forces against the recording (mean, RMS and max
// error, k and R² of Eq. 10), latency, dropped and flagged frames, input
// problems; as text and JSON. And the output logs (candump text, LCM).
#pragma once
#include <cstdint>
#include <string>

#include "replay/replay_engine.hpp"
#include "replay/replay_input.hpp"

namespace malt::replay {

struct Comparison {
  long pairs{0};
  double mean_error{0}, rms_error{0}, max_abs_error{0};  ///< predicted - recorded [N]
  double k{0}, r_squared{0};
  bool fitted{false};
};

Comparison compare(const Result& r);
/// The identified soil next to the configured one: the replayed node's last
/// SOIL_ESTIMATE (when its identifier is on) and the recorded one (a live
/// node's, when the input has them). Empty when neither exists.
std::string identified_soil_text(const Result& r);
std::string report_text(const std::string& input_name, const Input& in, const Result& r, const Comparison& c);
std::string report_json(const std::string& input_name, const Input& in, const Result& r, const Comparison& c);
// The output logs of a replay kept in memory (Result::bus, Result::pairs);
// replay/replay_files.hpp streams the same bytes to disk.
/// The bus as a candump -l log (deterministic text).
std::string bus_candump(const Result& r);
/// force_estimate_t per FORCE frame, on MALT_FORCE_ESTIMATE, utime = recorded time.
bool write_estimates_lcm(const Result& r, const std::string& path, std::string& error);
/// depth, recorded, predicted per pair (for scripts/plot_replay.py).
std::string pairs_csv(const Result& r);

/// One pair's force_estimate_t, encoded into `buf` (its size, or < 0).
int encode_estimate(const Pair& p, std::uint8_t* buf, int size);
/// pairs.csv: its header line, and one pair's line.
constexpr const char* kPairsCsvHeader = "time_s,depth_m,recorded_N,predicted_N,status\n";
std::string pair_csv_line(const Pair& p);

}  // namespace malt::replay
