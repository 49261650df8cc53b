#include "ajar/monitor/detectors/sensor_watchdog.hpp"

#include <algorithm>
#include <string>

namespace ajar::monitor {

std::optional<Finding> SensorWatchdog::step(bool task_active, const StreamArrivals& last, double now) {
  if (!task_active || raised_) return std::nullopt;
  const struct { const char* name; double last; } streams[] = {
      {"tactile/features", last.tactile}, {"ft/wrench_world", last.wrench},
      {"arm/gripper_pose", last.gripper}};
  for (const auto& st : streams) {
    const bool never = st.last < 0.0;
    const double since = never ? now - task_start_ : now - st.last;
    const double deadline = never ? std::max(deadline_, startup_deadline_) : deadline_;
    if (since > deadline) {
      raised_ = true;
      return Finding{EventKind::kSensorLost, true, st.name,
                     std::string("no ") + st.name + " sample for " + format_number(since) + " s (" +
                         (never ? "never since the task began; sensor_startup_deadline "
                                : "sensor_deadline ") +
                         format_number(deadline) + " s)"};
    }
  }
  return std::nullopt;
}

}  // namespace ajar::monitor
