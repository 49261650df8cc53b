// The semantic state when the task ends (seed 002 II-C.1), sent once when the planner reports
// DONE or FAILED, whatever exceptions came before: SUCCESS when the planner is DONE and the
// opening criteria are met (door: success_angle, drawer: success_travel, kind unknown: pushed
// push_success_travel with door motion, each less the stated fraction), PARTIAL when the door
// moved (motion, or partial_travel), FAIL otherwise. Final.
#pragma once

#include <optional>

#include "ajar/monitor/settings.hpp"
#include "ajar/monitor/types.hpp"

namespace ajar::monitor {

class VerdictDetector {
 public:
  explicit VerdictDetector(const MonitorSettings& s)
      : success_angle_(s.success_fraction * s.success_angle),
        success_travel_(s.success_fraction * s.success_travel),
        push_success_travel_(s.push_success_fraction * s.push_success_travel),
        partial_travel_(s.partial_travel) {}

  std::optional<Finding> step(const TaskView& t, const TaskFigures& f);

 private:
  double success_angle_;        // [rad] door open at this
  double success_travel_;       // [m] drawer open at this
  double push_success_travel_;  // [m] pushed open at this, with door motion
  double partial_travel_;       // [m]
  bool sent_ = false;
};

}  // namespace ajar::monitor
