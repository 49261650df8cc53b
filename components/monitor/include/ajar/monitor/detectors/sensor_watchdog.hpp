// SENSOR_LOST (final): while a task runs, no tactile/features, ft/wrench_world or
// arm/gripper_pose sample for sensor_deadline; a stream never seen since the task began gets
// sensor_startup_deadline instead (components still starting: in lockstep the world may run
// several times faster than they start). Raised once per task, for the first silent stream.
#pragma once

#include <optional>

#include "ajar/monitor/settings.hpp"
#include "ajar/monitor/types.hpp"

namespace ajar::monitor {

// Arrival times [s] of the latest samples on the node's clock; < 0 = none yet.
struct StreamArrivals {
  double tactile = -1.0, wrench = -1.0, gripper = -1.0;
};

class SensorWatchdog {
 public:
  explicit SensorWatchdog(const MonitorSettings& s)
      : deadline_(s.sensor_deadline), startup_deadline_(s.sensor_startup_deadline) {}

  // The task began at task_start [s] on the node's clock.
  void start(double task_start) { task_start_ = task_start; }
  std::optional<Finding> step(bool task_active, const StreamArrivals& last, double now);

 private:
  double deadline_;          // [s]
  double startup_deadline_;  // [s]
  double task_start_ = 0.0;  // [s]
  bool raised_ = false;
};

}  // namespace ajar::monitor
