#include "ajar/planner/ops/push.hpp"

#include <algorithm>

namespace ajar::planner {
namespace {
constexpr double kProgressStart = 0.4;  // status.progress runs from here to kProgressStart + kProgressSpan
constexpr double kProgressSpan = 0.55;
}  // namespace

OpResult PushOp::step(OpContext& c) {
  const PlannerSettings& s = c.settings;
  const GripperView& g = c.gripper();
  const Eigen::Vector3d dir = -c.door.normal_W;
  if (stage_ == Stage::kStart) {
    p0_W_ = g.X_WG.translation();
    ep0_W_ = c.ep.translation();
    c.evidence.open_travel = 0.0;
    stage_ = Stage::kPushing;
    return OpResult::kRunning;
  }
  const double ep_travel = (c.ep.translation() - ep0_W_).dot(dir);
  const double travel = (g.X_WG.translation() - p0_W_).dot(dir);
  c.evidence.open_travel = travel;
  c.status.travel = travel;
  c.status.progress = kProgressStart + kProgressSpan * std::clamp(ep_travel / s.push_distance, 0.0, 1.0);
  // The gripper's travel proves motion only when the scan cannot tell: a tip that slips past the
  // handle travels to the door face too (seen on the default pull door: 5 cm forward, 41 N against
  // the latched door, while the scan showed no beam moved). A door that really swings away moves
  // the scan, and door_moved() sees that.
  const bool scan_sees_door =
      c.in.motion && c.in.motion->reference_valid && c.in.motion->compared_points >= s.motion_points;
  c.evidence.travel_proves_motion = !scan_sees_door;
  if (travel >= s.check_travel && c.evidence.travel_proves_motion) c.evidence.door_motion_seen = true;
  const double opposing = c.in.wrench ? c.in.wrench->force_W.dot(-dir) : 0.0;
  if (opposing > s.push_force_limit || c.force_norm() > c.stop_force()) {
    // Unload: the equilibrium point goes behind the measured gripper, away from the door, so the
    // arm's spring pulls back instead of keeping the push while q_eq catches up.
    c.ep.translation() = g.X_WG.translation() - s.back_off * dir;
    c.status.reason = "push force above push_force_limit";
    return OpResult::kDone;
  }
  if (ep_travel >= s.push_distance) {
    c.evidence.goal_reached = true;
    c.status.reason = "pushed push_distance";
    return OpResult::kDone;
  }
  c.ep.translation() += s.push_speed * c.dt * dir;
  return OpResult::kRunning;
}

}  // namespace ajar::planner
