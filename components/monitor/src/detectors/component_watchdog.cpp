#include "ajar/monitor/detectors/component_watchdog.hpp"

namespace ajar::monitor {

std::optional<Finding> ComponentWatchdog::step(bool task_active, const std::vector<std::string>& lost) {
  if (!task_active || raised_ || lost.empty()) return std::nullopt;
  std::string list;
  for (const auto& l : lost) list += (list.empty() ? "" : ", ") + l;
  raised_ = true;
  return Finding{EventKind::kComponentLost, true, list, "writer liveliness lost on " + list};
}

}  // namespace ajar::monitor
