#include "ajar/planner/ops/hook.hpp"

#include "ajar/planner/controllers.hpp"

namespace ajar::planner {
namespace {
constexpr double kProgress = 0.25;
}  // namespace

void HookOp::enter(Stage s, OpContext& c) {
  stage_ = s;
  stage_start_ = c.now;
  stage_ep0_ = c.ep;
}

OpResult HookOp::step(OpContext& c) {
  const PlannerSettings& s = c.settings;
  const Eigen::Vector3d n = c.door.normal_W;
  const bool left = side_sign(c.variant.side) >= 0;
  const Eigen::Vector3d tip = left ? c.door.tip_left_W : c.door.tip_right_W;
  const Eigen::Vector3d other = left ? c.door.tip_right_W : c.door.tip_left_W;
  Eigen::Vector3d inward = other - tip;
  inward -= inward.dot(n) * n;
  if (inward.norm() > 1e-6) inward.normalize();
  const Eigen::Vector3d contact = tip + s.tip_inset * inward;
  const double push = c.in.wrench ? c.in.wrench->force_W.dot(n) : 0.0;
  const double lift = c.in.wrench ? c.in.wrench->force_W.dot(up_W()) : 0.0;
  c.status.progress = kProgress;
  switch (stage_) {
    case Stage::kCloseGripper:
      c.command_gripper(GripperCmd::kPosition, 0.0, s.grip_force);
      stage_ = Stage::kReachPrePose;  // in this same step; the stage's clock runs from the start
      [[fallthrough]];
    case Stage::kReachPrePose: {  // closed gripper, above the contact point, off the door
      Pose pre = Pose::Identity();
      pre.linear() = gripper_orientation(-n, up_W());
      pre.translation() = contact + s.hook_above * up_W() + s.hook_standoff * n;
      c.status.sub_operation = "reach_pre";
      if (step_towards(c.ep, pre, s.coarse_speed, s.coarse_angular_speed, c.dt) &&
          c.now - stage_start_ > s.pre_pose_settle_time)
        enter(Stage::kReachDoor, c);
      return OpResult::kRunning;
    }
    case Stage::kReachDoor:  // seed 001 VI-B: reach out until contact with the door
      c.status.sub_operation = "reach_door";
      if (push > s.contact_force) {
        contact_W_ = c.gripper().X_WG.translation();
        enter(Stage::kBackOff, c);
        return OpResult::kRunning;
      }
      c.ep.translation() -= s.fine_speed * c.dt * n;
      if ((c.ep.translation() - stage_ep0_.translation()).norm() > s.hook_standoff + s.hook_reach_past_standoff) {
        c.status.reason = "reached out without touching the door";
        return OpResult::kMistake;
      }
      return OpResult::kRunning;
    case Stage::kBackOff: {  // off the door, so the way down does not rub on it
      c.status.sub_operation = "back_off";
      Pose target = c.ep;
      target.translation() = contact_W_ + s.back_off * n;
      if (step_towards(c.ep, target, s.fine_speed, s.coarse_angular_speed, c.dt)) enter(Stage::kDownToHandle, c);
      return OpResult::kRunning;
    }
    case Stage::kDownToHandle:  // until contact with the handle near the tip
      c.status.sub_operation = "down_to_handle";
      if (lift > s.contact_force) {
        c.status.reason = "contact with the handle";
        return OpResult::kDone;
      }
      c.ep.translation() -= s.fine_speed * c.dt * up_W();
      if ((c.ep.translation() - stage_ep0_.translation()).norm() > s.hook_above + s.hook_reach_below_tip) {
        c.status.reason = "moved down without touching the handle";
        return OpResult::kMistake;
      }
      return OpResult::kRunning;
  }
  return OpResult::kRunning;
}

}  // namespace ajar::planner
