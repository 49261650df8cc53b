// WRONG_DIRECTION (seed 002 II-C.3): a grasped handle rotation (rotate_lever, rotate_knob in
// OPERATE_HANDLE) reached wrong_direction_force_fraction x force_limit before the gripper had
// travelled wrong_direction_travel: it turned against the handle's stop. A mistake, not final:
// the planner retries, so each attempt of a variant may raise it once.
#pragma once

#include <optional>
#include <set>
#include <string>
#include <utility>

#include "ajar/monitor/settings.hpp"
#include "ajar/monitor/types.hpp"

namespace ajar::monitor {

class WrongDirectionDetector {
 public:
  explicit WrongDirectionDetector(const MonitorSettings& s)
      : force_(s.wrong_direction_force_fraction * s.force_limit), travel_(s.wrong_direction_travel) {}

  // force: |F| [N] of ft/wrench_world (world frame), the largest since the last step.
  std::optional<Finding> step(const TaskView& t, double force);

 private:
  double force_;   // [N]
  double travel_;  // [m]
  std::set<std::pair<VariantId, uint32_t>> raised_;  // variant and attempt
};

}  // namespace ajar::monitor
