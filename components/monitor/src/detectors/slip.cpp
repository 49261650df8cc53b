#include "ajar/monitor/detectors/slip.hpp"

namespace ajar::monitor {

std::optional<Finding> SlipDetector::step(const TaskView& t, std::optional<double> force_a,
                                          std::optional<double> force_b, double now) {
  if (!t.grasped) {
    raised_ = false;
    low_since_ = -1.0;
  }
  if (!(t.grasped && acting(t.phase) && force_a && force_b && !raised_)) return std::nullopt;
  const bool low = *force_a < threshold_ && *force_b < threshold_;
  if (!low) low_since_ = -1.0;
  else if (low_since_ < 0.0) low_since_ = now;
  if (!(low && now - low_since_ >= persistence_)) return std::nullopt;
  raised_ = true;
  return Finding{EventKind::kSlip, false, "tactile/features",
                 "finger A " + format_number(*force_a) + " N and finger B " + format_number(*force_b) +
                     " N below slip_force_threshold " + format_number(threshold_) +
                     " N while grasped in " +
                     (t.operation != Operation::kNone ? to_string(t.operation) : to_string(t.phase))};
}

}  // namespace ajar::monitor
