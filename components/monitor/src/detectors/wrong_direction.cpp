#include "ajar/monitor/detectors/wrong_direction.hpp"

namespace ajar::monitor {

std::optional<Finding> WrongDirectionDetector::step(const TaskView& t, double force) {
  const bool rotating = t.phase == Phase::kOperateHandle &&
                        (t.operation == Operation::kRotateLever || t.operation == Operation::kRotateKnob);
  if (!(rotating && force >= force_ && t.travel < travel_)) return std::nullopt;
  if (!raised_.insert({t.variant, t.attempt}).second) return std::nullopt;
  return Finding{EventKind::kWrongDirection, false, "ft/wrench_world, task/status",
                 std::string(to_string(t.operation)) + " reached " + format_number(force) + " N after " +
                     format_number(t.travel) + " m (< wrong_direction_travel " +
                     format_number(travel_) + " m)"};
}

}  // namespace ajar::monitor
