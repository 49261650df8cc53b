// HOOK contact (seed 001 VI-B) with a closed gripper on a lever: to a pre-pose hook_above over
// the contact point near the chosen tip (tip_inset towards the other tip) and hook_standoff off
// the door, reach towards the door until contact_force, back off back_off from the contact, then
// move down until the lever pushes back with contact_force. Frames: the door normal n_W points
// from the door to the robot.
// Mistakes: no door within hook_standoff + hook_reach_past_standoff, no lever within
// hook_above + hook_reach_below_tip.
#pragma once

#include "ajar/planner/ops/op_context.hpp"

namespace ajar::planner {

class HookOp {
 public:
  enum class Stage { kCloseGripper, kReachPrePose, kReachDoor, kBackOff, kDownToHandle };

  explicit HookOp(double now) : stage_start_(now) {}
  OpResult step(OpContext& c);
  Stage stage() const { return stage_; }

 private:
  void enter(Stage s, OpContext& c);

  Stage stage_ = Stage::kCloseGripper;
  double stage_start_;  // [s] (the pre-pose: the operation began)
  Pose stage_ep0_ = Pose::Identity();  // equilibrium point when the stage began (reach limits)
  Eigen::Vector3d contact_W_ = Eigen::Vector3d::Zero();  // [m] where the door was touched
};

}  // namespace ajar::planner
