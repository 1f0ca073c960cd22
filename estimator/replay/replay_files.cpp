#include "replay/replay_files.hpp"

#include "channels.hpp"
#include "replay/replay_report.hpp"

namespace malt::replay {

bool ReplayFiles::open(const std::string& dir, std::string& error) {
  const std::string base = dir.empty() || dir.back() == '/' ? dir : dir + "/";
  estimates_path_ = base + "estimates.lcm";
  if (!bus_.open(base + "bus.log", error) || !pairs_.open(base + "pairs.csv", error)) return false;
  if (!estimates_.open(estimates_path_)) {
    error = estimates_.error();
    return false;
  }
  pairs_.out() << kPairsCsvHeader;
  return true;
}

bool ReplayFiles::bus(const can::LogFrame& frame) {
  bus_.out() << can::format_candump_line(frame) << '\n';
  if (bus_.out()) return true;
  if (error_.empty()) error_ = bus_.temp_path() + ": write failed";
  return false;
}

bool ReplayFiles::pair(const Pair& p) {
  pairs_.out() << pair_csv_line(p);
  std::uint8_t buf[256];
  const int n = encode_estimate(p, buf, sizeof buf);
  const bool estimate_written =
      n >= 0 && estimates_.write(p.time, channels::force_estimate, buf, static_cast<std::size_t>(n));
  if (pairs_.out() && estimate_written) return true;
  if (error_.empty())
    error_ = !estimate_written ? estimates_path_ + ": " + (estimates_.error().empty() ? "write failed" : estimates_.error())
                               : pairs_.temp_path() + ": write failed";
  return false;
}

bool ReplayFiles::commit(std::string& error) {
  // A failed write names its file here; commit() adds the system's reason.
  if (!bus_.commit(error) || !pairs_.commit(error)) return false;
  if (!estimates_.commit()) {
    error = estimates_.error();
    return false;
  }
  if (!error_.empty()) {  // cannot happen after three good commits, but never silently
    error = error_;
    return false;
  }
  return true;
}

}  // namespace malt::replay
