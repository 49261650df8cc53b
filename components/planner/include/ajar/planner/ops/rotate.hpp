// ROTATE the grasped handle (seed 002 II-B.3): the equilibrium point turns about an axis along
// the door normal at turn_speed until the handle turned its angle (lever_turn_angle about the
// lever's pivot, the tip farther from the grasp; knob_turn_angle about the knob's centre).
// The variant's side picks the sense: lever free end down (+) or up, knob counter-clockwise (+)
// or clockwise seen from the robot. Done also at the force stop level (the handle's end stop,
// or the wrong sense: the monitor judges which).
// A knob's turn is closed on the measured gripper: it goes on until the gripper turned
// knob_turn_angle, the equilibrium point leading by at most turn_max_lead, and ends however far
// it got turn_extra_time past the nominal time. A lever's turn is open loop: its stop comes
// before the angle and ends it by force.
// A knob's turn whose weaker finger loses turn_slip_ratio of its force (taken turn_settle_time in)
// is refused: the knob does not go that way, a kMistake with evidence.turn_refused. (A lever
// turning as it should shifts its load from one finger to the other: not a sign.)
// A lever's turn whose gripper, once the equilibrium point's arc is lever_follow_arc, travelled
// less than lever_follow_ratio of it is refused the same way: the lever is at its stop in that
// sense and the gripper twists round it in place; so is one whose gripper, at the force stop
// level, travelled less than that share of the arc so far. A refused lever is turned back first
// (stage kUnwinding: the equilibrium point to where the turn began, at turn_speed and
// unwind_speed), so the kMistake leaves the grasp untwisted: the planner may turn the other way
// still holding it.
// status.angle: [rad] turned (a knob: measured); status.travel: [m] the measured gripper's
// travel since the start.
#pragma once

#include "ajar/planner/ops/op_context.hpp"

namespace ajar::planner {

class RotateOp {
 public:
  enum class Handle { kLever, kKnob };
  enum class Stage { kStart, kTurning, kUnwinding };

  explicit RotateOp(Handle handle) : handle_(handle) {}
  OpResult step(OpContext& c);
  Stage stage() const { return stage_; }

 private:
  Handle handle_;
  Stage stage_ = Stage::kStart;
  Eigen::Vector3d pivot_W_ = Eigen::Vector3d::Zero();  // [m] a point of the rotation axis
  double sense_ = 1.0;    // +1 / -1 about the door normal
  double turned_ = 0.0;   // [rad] commanded
  double measured_ = 0.0;  // [rad] the measured gripper's turn in the sense of the variant
  double start_t_ = 0.0;   // [s]
  Eigen::Matrix3d R0_W_ = Eigen::Matrix3d::Identity();  // measured gripper orientation at the start
  double settled_grip_ = -1.0;  // [N] the weaker finger's force turn_settle_time in; < 0 before

  bool fingers_slide_round(OpContext& c);
  bool lever_stays(OpContext& c, bool at_force_stop) const;
  Pose ep0_ = Pose::Identity();  // the equilibrium point where the turn began
  OpResult refuse(OpContext& c);  // a knob's refusal at once, a lever's after unwinding
  double lever_radius_ = 0.0;  // [m] the equilibrium point's distance from the lever's pivot at the start
  bool lever_followed_ = false;  // the lever's follow check passed (it is made once)
  Eigen::Vector3d p0_W_ = Eigen::Vector3d::Zero();  // [m] measured TCP at the start
};

}  // namespace ajar::planner
