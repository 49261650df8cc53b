// PUSH the door (seed 001 VI-D): the equilibrium point moves into the door (-n_W) at push_speed
// until it has travelled push_distance (the goal), or the force opposing the push passes
// push_force_limit or |F| the stop level (the equilibrium point unloads back_off behind the
// gripper). The gripper's own travel proves door motion only while door/motion cannot see the
// door (a tip that slips past the handle travels to the door face too).
// status.travel: [m] the measured gripper's travel along the push since it began.
#pragma once

#include "ajar/planner/ops/op_context.hpp"

namespace ajar::planner {

class PushOp {
 public:
  enum class Stage { kStart, kPushing };

  OpResult step(OpContext& c);
  Stage stage() const { return stage_; }

 private:
  Stage stage_ = Stage::kStart;
  Eigen::Vector3d p0_W_ = Eigen::Vector3d::Zero();   // [m] measured TCP at the start
  Eigen::Vector3d ep0_W_ = Eigen::Vector3d::Zero();  // [m] equilibrium point at the start
};

}  // namespace ajar::planner
