// RETREAT after a task's end, a mistake or a variant that did not open the door (seed 002
// Procedure 2: open the gripper, back to the initial position): the equilibrium point goes to
// the measured gripper (unloading a handle pressed hard, without a jump), the gripper opens and
// release_settle_time passes, the gripper backs off retreat_distance (out of a grasp along its
// own approach axis, which follows the handle as the door turns; else straight away from the
// door), then it goes to the home pose. A bump backing off (|F| at the stop level) ends the back-
// off where the gripper is; a bump on the way home stops the equilibrium point where the gripper
// is, back_off off the door.
// The planner decides what each step's result means for the task (planner.cpp, do_retreat).
#pragma once

#include "ajar/planner/ops/op_context.hpp"

namespace ajar::planner {

class RetreatOp {
 public:
  enum class Stage { kRelease, kSettle, kBackOff, kHome };
  enum class Result {
    kRunning,
    kBackedOff,  // this step: released and backed off, on the way home from now on
    kBumped,     // this step: a bump on the way home stopped the equilibrium point
    kHome,       // this step: at the home pose
  };

  // out_of_grasp: the variant grasped the handle (back off along the gripper's axis).
  explicit RetreatOp(bool out_of_grasp) : out_of_grasp_(out_of_grasp) {}
  // X_home_W: the pose the gripper started the task from, carried with the base.
  Result step(OpContext& c, const Pose& X_home_W);
  Stage stage() const { return stage_; }

 private:
  bool out_of_grasp_;
  Stage stage_ = Stage::kRelease;
  double settle_start_ = 0.0;         // [s] the gripper was told to open
  Pose back_off_ = Pose::Identity();  // the equilibrium point backed off
};

}  // namespace ajar::planner
