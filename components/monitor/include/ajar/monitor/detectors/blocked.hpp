// BLOCKED (seed 002 II-C.3, an environment exception): in OPEN the door moved (travel at least
// motion_travel), then stopped (less than blocked_progress over blocked_window) while |F| rose by
// at least blocked_rise to at least blocked_force. The rise tells an obstacle from a steady push
// against a door that swung off the push line.
// Reported on every step the condition holds; the monitor sends one final event per task.
#pragma once

#include <deque>
#include <optional>

#include "ajar/monitor/settings.hpp"
#include "ajar/monitor/types.hpp"

namespace ajar::monitor {

class BlockedDetector {
 public:
  explicit BlockedDetector(const MonitorSettings& s)
      : window_(s.blocked_window), fill_(s.blocked_window_fill), progress_(s.blocked_progress),
        force_(s.blocked_force), rise_(s.blocked_rise), moved_(s.motion_travel) {}

  // force: |F| [N] of ft/wrench_world (world frame), the largest since the last step; now [s] on
  // the node's clock. Leaving OPEN forgets the window.
  std::optional<Finding> step(const TaskView& t, double force, double now);

 private:
  struct Sample {
    double time;    // [s]
    double travel;  // [m]
    double force;   // [N]
  };
  double window_, fill_, progress_, force_, rise_, moved_;
  std::deque<Sample> window_samples_;  // OPEN only, at most window_ old
};

}  // namespace ajar::monitor
