#pragma once
// Decides which frames of a fast stream (camera/frame at 30 Hz) also go out on a slower one
// (camera/points, default 5 Hz), from the frames' own stamps, so the result is the same in wall
// and sim time and in a unit test. Frames arrive with jitter, so a frame is taken when it is at
// most a quarter of the target period early; the schedule then advances by whole periods, which
// keeps the average rate exact (30 Hz -> 5 Hz takes every 6th frame) instead of drifting.
#include <cstdint>

namespace ajar::camera {

class RateDivider {
 public:
  // rate_hz <= 0 takes every frame.
  explicit RateDivider(double rate_hz)
      : period_ns_(rate_hz > 0.0 ? static_cast<std::int64_t>(1e9 / rate_hz) : 0) {}

  // True when the frame stamped `stamp_ns` [ns] should be taken.
  bool take(std::int64_t stamp_ns) {
    if (period_ns_ == 0) return true;
    if (!started_ || stamp_ns < next_ns_ - period_ns_) {  // first frame, or the clock went back
      started_ = true;
      next_ns_ = stamp_ns + period_ns_;
      return true;
    }
    if (stamp_ns < next_ns_ - period_ns_ / 20) return false;
    next_ns_ += period_ns_;
    // After a gap (dropped frames, paused sim) restart the schedule from this frame.
    if (next_ns_ <= stamp_ns) next_ns_ = stamp_ns + period_ns_;
    return true;
  }

 private:
  std::int64_t period_ns_;
  std::int64_t next_ns_ = 0;
  bool started_ = false;
};

}  // namespace ajar::camera
