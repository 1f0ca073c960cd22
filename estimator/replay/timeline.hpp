// Recorded timestamps onto the replay's virtual clock. A log's clock can
// jump (a recorder's clock stepped, a damaged or forged timestamp): the
// virtual clock must never step through such a gap 5 ms at a time, which
// for a jump to 1e15 s would never end. So:
//   - a frame up to max_gap after the previous one keeps its recorded time
//     (plus the offset of any earlier resynchronisation);
//   - a small step backwards (up to max_gap) is an issue: the frame is skipped,
//     never reordered;
//   - a jump of more than max_gap, either way, is a discontinuity: it is
//     reported, and the clock resynchronises there: the frame is put
//     max_gap after the previous one (the node sees a silence of max_gap,
//     long enough to go stale as after a real pause), and the frames after
//     it keep their recorded spacing from it.
#pragma once
#include <string>

#include "can/frame.hpp"

namespace malt::replay {

/// The default bound on a step between two recorded frames [us]: 100 times
/// the node's default DEPTH timeout.
constexpr can::Micros kDefaultMaxGap = 10000000;
/// The largest bound --max-gap takes [us] (an hour).
constexpr can::Micros kLargestMaxGap = 3600000000LL;

class Timeline {
 public:
  explicit Timeline(can::Micros max_gap = kDefaultMaxGap) : max_gap_(max_gap) {}

  enum class Verdict {
    in_order,       ///< `virtual_time` set
    backwards,      ///< skip the frame
    discontinuity,  ///< `virtual_time` set; what() describes the jump
    out_of_range,   ///< the virtual clock would run past its end: skip the frame
  };
  /// Where a frame recorded at `recorded` goes on the virtual clock.
  Verdict place(can::Micros recorded, can::Micros& virtual_time);
  /// After a discontinuity: the recorded jump and what was done, for the report.
  const std::string& what() const { return what_; }
  long discontinuities() const { return discontinuities_; }
  can::Micros max_gap() const { return max_gap_; }

 private:
  can::Micros max_gap_;
  bool started_{false};
  can::Micros last_recorded_{0}, last_virtual_{0};
  long discontinuities_{0};
  std::string what_;
};

}  // namespace malt::replay
