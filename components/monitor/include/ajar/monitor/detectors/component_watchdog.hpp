// COMPONENT_LOST (final): a writer the task depends on lost its liveliness or disappeared while
// a task runs (the node decides which writers count, monitor_node.hpp). Raised once per task;
// losses outside a task are not the task's.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "ajar/monitor/types.hpp"

namespace ajar::monitor {

class ComponentWatchdog {
 public:
  // lost: the writers lost since the last step, e.g. "arm/equilibrium_point (planner)".
  std::optional<Finding> step(bool task_active, const std::vector<std::string>& lost);

 private:
  bool raised_ = false;
};

}  // namespace ajar::monitor
