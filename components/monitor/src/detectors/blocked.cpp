#include "ajar/monitor/detectors/blocked.hpp"

namespace ajar::monitor {

std::optional<Finding> BlockedDetector::step(const TaskView& t, double force, double now) {
  if (t.phase != Phase::kOpen) {
    window_samples_.clear();
    return std::nullopt;
  }
  window_samples_.push_back({now, t.travel, force});
  while (!window_samples_.empty() && now - window_samples_.front().time > window_) window_samples_.pop_front();
  const bool full = !window_samples_.empty() && now - window_samples_.front().time >= fill_ * window_;
  if (!(full && t.travel >= moved_)) return std::nullopt;
  const double progress = t.travel - window_samples_.front().travel;
  const double rise = force - window_samples_.front().force;
  if (!(progress < progress_ && force >= force_ && rise >= rise_)) return std::nullopt;
  return Finding{EventKind::kBlocked, true, "task/status, ft/wrench_world",
                 "moved " + format_number(t.travel) + " m, then " + format_number(progress) + " m in " +
                     format_number(window_) + " s while the force rose by " + format_number(rise) +
                     " N to " + format_number(force) + " N"};
}

}  // namespace ajar::monitor
