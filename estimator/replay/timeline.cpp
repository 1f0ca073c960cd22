#include "replay/timeline.hpp"

#include <cstdio>

#include "can/candump.hpp"

namespace malt::replay {
namespace {
// The virtual clock's end: past the latest timestamp a log line may carry,
// with room for ticks after it, inside a signed 64-bit count [us].
constexpr can::Micros kClockEnd = (can::kMaxLogSeconds + 100000000LL) * 1000000LL;
}  // namespace

Timeline::Verdict Timeline::place(can::Micros recorded, can::Micros& virtual_time) {
  if (!started_) {
    started_ = true;
    last_recorded_ = last_virtual_ = virtual_time = recorded;
    return Verdict::in_order;
  }
  // Both times are within [-kClockEnd, kClockEnd] (parsed log lines and
  // LCM utimes are checked by their readers): no overflow.
  const can::Micros step = recorded - last_recorded_;
  if (step >= 0 && step <= max_gap_) {
    if (last_virtual_ > kClockEnd - step) return Verdict::out_of_range;
    last_recorded_ = recorded;
    last_virtual_ += step;
    virtual_time = last_virtual_;
    return Verdict::in_order;
  }
  if (step < 0 && step >= -max_gap_) return Verdict::backwards;
  if (last_virtual_ > kClockEnd - max_gap_) return Verdict::out_of_range;
  ++discontinuities_;
  char buf[200];
  std::snprintf(buf, sizeof buf,
                "timestamp jumps by %+.6f s, more than the bound of %.6f s (--max-gap): a discontinuity; "
                "the clock resynchronises, this frame %.6f s after the one before",
                static_cast<double>(step) * 1e-6, static_cast<double>(max_gap_) * 1e-6,
                static_cast<double>(max_gap_) * 1e-6);
  what_ = buf;
  last_recorded_ = recorded;
  last_virtual_ += max_gap_;
  virtual_time = last_virtual_;
  return Verdict::discontinuity;
}

}  // namespace malt::replay
