#include "ajar/monitor/detectors/verdict.hpp"

#include <string>

namespace ajar::monitor {

std::optional<Finding> VerdictDetector::step(const TaskView& t, const TaskFigures& f) {
  if (sent_ || !(t.phase == Phase::kDone || t.phase == Phase::kFailed)) return std::nullopt;
  sent_ = true;
  const bool moved = f.door_moved || f.max_travel >= partial_travel_;
  bool criteria = false;
  std::string why;
  if (f.object_kind == ObjectKind::kDoor) {
    criteria = f.max_angle >= success_angle_;
    why = "door turned " + format_number(f.max_angle * 180.0 / 3.14159265358979323846) + " deg";
  } else if (f.object_kind == ObjectKind::kDrawer) {
    criteria = f.max_travel >= success_travel_;
    why = "drawer travelled " + format_number(f.max_travel) + " m";
  } else {
    criteria = moved && f.max_travel >= push_success_travel_;
    why = "gripper travelled " + format_number(f.max_travel) + " m" +
          (moved ? " with door motion" : " without door motion");
  }
  EventKind k = EventKind::kFail;
  if (t.phase == Phase::kDone && criteria) k = EventKind::kSuccess;
  else if (moved) k = EventKind::kPartial;
  return Finding{k, true, "task/status, door/motion",
                 "planner " + std::string(t.phase == Phase::kDone ? "DONE" : "FAILED") + " (" +
                     to_string(t.outcome) + "); " + why + "; max force " + format_number(f.max_force) + " N"};
}

}  // namespace ajar::monitor
