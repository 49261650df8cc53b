#include "ajar/planner/ops/retreat.hpp"

#include "ajar/planner/controllers.hpp"

namespace ajar::planner {

RetreatOp::Result RetreatOp::step(OpContext& c, const Pose& X_home_W) {
  const PlannerSettings& s = c.settings;
  const GripperView& g = c.gripper();
  switch (stage_) {
    case Stage::kRelease:
      // Unload first: the equilibrium point goes to where the gripper is, so releasing a handle
      // pressed at 45 N does not make the arm jump.
      c.ep = g.X_WG;
      c.command_gripper(GripperCmd::kPosition, s.open_width, s.grip_force);
      stage_ = Stage::kSettle;
      settle_start_ = c.now;
      return Result::kRunning;
    case Stage::kSettle:
      if (c.now - settle_start_ >= s.release_settle_time) {
        back_off_ = c.ep;
        // Out of a grasp: back along the gripper's own approach axis (measured), which follows
        // the handle as the door turns; along the closed door's normal the open fingers drag the
        // handle of a door pulled open (seen: 242 N at 33 degrees). After a hook or a push:
        // straight away from the door (its normal points to the robot) so the way home never
        // sweeps through the handle.
        const Eigen::Vector3d away = out_of_grasp_ || !c.door.found ? Eigen::Vector3d(-g.X_WG.linear().col(2))
                                                                    : Eigen::Vector3d(c.door.normal_W);
        back_off_.translation() += s.retreat_distance * away;
        stage_ = Stage::kBackOff;
        c.status.sub_operation = "back_off";
      }
      return Result::kRunning;
    case Stage::kBackOff:
      // A bump backing off (a push door's frame, after a push that took the gripper into the
      // doorway: seen 92 N): the equilibrium point stops where the gripper is, and the back-off
      // is over there.
      if (c.force_norm() > c.stop_force()) {
        c.ep = g.X_WG;
      } else if (!step_towards(c.ep, back_off_, s.retreat_speed, s.coarse_angular_speed, c.dt)) {
        return Result::kRunning;
      }
      stage_ = Stage::kHome;
      c.status.sub_operation = "initial_pose";
      return Result::kBackedOff;
    case Stage::kHome:
      // A bump on the way (the handle, the door edge): stop there and step away from the door
      // before going on, rather than press through it.
      if (c.force_norm() > c.stop_force()) {
        c.ep = g.X_WG;
        if (c.door.found) c.ep.translation() += s.back_off * c.door.normal_W;
        return Result::kBumped;
      }
      return step_towards(c.ep, X_home_W, s.coarse_speed, s.coarse_angular_speed, c.dt) ? Result::kHome
                                                                                       : Result::kRunning;
  }
  return Result::kRunning;
}

}  // namespace ajar::planner
