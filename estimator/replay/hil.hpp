// Hardware in the loop: puts replayed frames onto a real CAN interface at
// their recorded timing (relative to the start), and captures every frame
// the bus carries meanwhile (the controller under test's answers) as a
// candump log with wall-clock timestamps.
#pragma once
#include <string>
#include <vector>

#include "can/candump.hpp"

namespace malt::replay {

struct HilResult {
  std::vector<can::LogFrame> bus;  ///< what the bus carried: sent and received frames, wall-clock stamped
  long sent{0};
  long lost{0};  ///< frames the interface's queue refused (ENOBUFS): counted, as a real bus would lose them
};

struct HilOptions {
  std::string interface;
  double speed{1.0};           ///< 1: recorded timing
  double capture_tail_s{0.5};  ///< keep capturing this long after the last frame
};

bool run_hil(const std::vector<can::LogFrame>& frames, const HilOptions& options, HilResult& result, std::string& error);

}  // namespace malt::replay
