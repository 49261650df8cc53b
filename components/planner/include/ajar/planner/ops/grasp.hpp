// GRASP (seed 000 VI with seed 002 Procedure 1): with the gripper open, a coarse approach to the
// pre-grasp pose pregrasp_distance before the handle's grasp point, a fine approach along the
// approach vector (stopped early by a bump), closing in gripper_interval steps that move the arm
// towards the finger that is not loaded until both are (Procedure 1), a tactile alignment of the
// grasp (theta, phi, rho) and a short settle before the handle is operated. Sets status.grasped.
// Mistakes: the fingers did not both load within grasp_timeout, or the gripper closed empty.
#pragma once

#include "ajar/planner/ops/op_context.hpp"

namespace ajar::planner {

class GraspOp {
 public:
  enum class Stage { kOpenGripper, kCoarseApproach, kFineApproach, kClose, kAlign, kDepart };

  explicit GraspOp(double now) : stage_start_(now) {}
  OpResult step(OpContext& c);
  Stage stage() const { return stage_; }

 private:
  void enter(Stage s, double now);
  OpResult close(OpContext& c);  // Procedure 1

  Stage stage_ = Stage::kOpenGripper;
  double stage_start_;       // [s] the stage began (the coarse approach: the operation began)
  double last_close_step_ = 0.0;  // [s] Procedure 1 runs one step per grasp_step_period
  double width_cmd_ = 0.0;   // [m] the width Procedure 1 commands
};

}  // namespace ajar::planner
