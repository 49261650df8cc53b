// PULL the grasped handle (seed 000 VII): the equilibrium point moves back along -z_G at
// pull_speed with the fused compliance loops (PullController, controllers.hpp). The same
// operation PUSHES a grasped handle (a knob, a pull handle or a lever turned up, on a door that
// opens away): forward along +z_G at push_speed, the same loops keeping the grasp on the handle's
// arc (a straight push drags the grasp off it: seen 41 N on a knob door at 12 degrees), always a
// door, the same angle and limits. Door or drawer is perception's fixture when it saw one; else a
// lever's door is a door; otherwise door or drawer is decided once after door_decision_travel by the gripper's
// turn about the vertical (seed 000 VII-A). The door's angle is the scan's leaf angle
// (door/motion) when it is valid on leaf_angle_points; else, once the handle's path is long
// enough, the angle it swept (door_path.hpp), for a lever or a bar the larger of that and the
// gripper's yaw; the gripper's yaw before (status.reason says which decided). On a knob (its path
// reads high), once the leaf was seen, a scan that misses it gives the angle of the TCP's chord
// from the pull's start on the circle whose radius that leaf angle and chord gave (from a leaf of
// 5 degrees or more; before, the last leaf angle plus what the path turned since); other
// handles' paths read low and go back to the path. The leaf's
// angle aims at leaf_done_angle and counts as open at leaf_open_angle, the path's at
// door_done_angle and door_open_angle.
// A pull not preceded by a twist requests door/motion's reference as it begins (the door closed).
// A handle turned before is held turned (the loops give no way about z_G) until probe_travel out,
// where the latch is clear; then a knob's turn is let go (the equilibrium point's orientation to
// the gripper's, no loop turning about its axis after) and a lever is left to the loops.
// Done also when probe_force against the motion (the wrench opposing it along z_G, not |F|) comes within probe_travel (evidence.direction_refused: the door does
// not open this way; the equilibrium point at the measured gripper, so the other direction starts unloaded). Done: the door at door_done_angle or the drawer at drawer_done_travel (the goal), the force at
// the stop level for pull_limit_steps loop steps in a row (one spike is no limit; the equilibrium
// point unloads pull_unload ahead of the gripper), or a stall (the gripper did not advance
// pull_stall_distance in pull_stall_time). The equilibrium point stops running ahead of a gripper
// that does not follow by more than pull_runaway_distance. A pull backs the base away while the
// wrist comes closer to the shoulder than pull_keep_wrist_distance (base_follow_velocity); a
// grasped push brings it after a wrist farther than push_max_wrist_distance, short of the door's
// plane by base_door_clearance; up to base_follow_max, and it stops when the operation ends.
// A knob's grasped push, past probe_travel, keeps the heading of the approach axis it began with
// (knob_steer_rate): the knob pivots in the fingers and the position loop follows its arc.
// status.travel [m], status.angle [rad] since the pull began; status.object_kind.
#pragma once

#include <optional>

#include "ajar/planner/controllers.hpp"
#include "ajar/planner/door_path.hpp"
#include "ajar/planner/ops/op_context.hpp"

namespace ajar::planner {

class PullOp {
 public:
  enum class Stage { kStart, kPulling };

  enum class Sense { kPull, kPush };

  explicit PullOp(const PlannerSettings& s, Sense sense = Sense::kPull) : sense_(sense), controller_(s) {}
  OpResult step(OpContext& c);
  Stage stage() const { return stage_; }
  double base_travel() const { return base_travel_; }

 private:
  Stage stage_ = Stage::kStart;
  Sense sense_;
  PullController controller_;
  DoorPath door_path_;                                   // the handle's path (the door's angle)
  Eigen::Vector3d p0_W_ = Eigen::Vector3d::Zero();       // [m] measured TCP at the start
  Eigen::Vector3d z0_W_ = Eigen::Vector3d::UnitZ();      // approach axis z_G at the start
  Eigen::Vector3d progress_W_ = Eigen::Vector3d::Zero(); // [m] where the gripper last advanced
  double progress_t_ = 0.0;                              // [s] and when
  uint32_t steps_over_limit_ = 0;                        // consecutive steps at the stop level
  double base_travel_ = 0.0;                             // [m] the base backed away so far
  bool base_moving_ = false;                             // the last step commanded base motion
  double start_t_ = 0.0;                                 // [s] when the pull began
  bool own_reference_ = false;                           // it requested door/motion's reference
  bool knob_turned_ = false;                             // the variant turned a knob before
  bool lever_turned_ = false;                            // ... or a lever
  bool turn_let_go_ = false;                             // a knob's turn was let go past probe_travel
  struct LeafAnchor {
    double leaf = 0.0;   // [rad] the last valid leaf angle of door/motion in this pull
    double path = 0.0;   // [rad] the handle path's angle (the gripper's yaw before one) then
    double chord = 0.0;  // [m] the TCP's horizontal distance from where the pull began, then
  };
  std::optional<LeafAnchor> leaf_anchor_;                // the door's angle goes on from it
  // Keeps the heading the grasped push of a knob began with: the loops' turn about the vertical
  // in this step (from z_before) undone, an earlier one turned back at most knob_steer_rate.
  void hold_knob_push_heading(OpContext& c, const Eigen::Vector3d& z_before);

  OpResult pull(OpContext& c);
  void follow_with_base(OpContext& c);
  // The equilibrium point to just ahead of the measured gripper (pull_unload along the pull).
  void unload(OpContext& c) const;
  // A pull stopped short of its goal past door_open_angle / drawer_open_travel: the goal counts.
  // by_leaf: the leaf's angle decided (leaf_open_angle, else door_open_angle); angle_source: how
  // the angle was had, for status.reason.
  void opened_short_of_goal(OpContext& c, bool door, bool by_leaf, const char* angle_source) const;
};

}  // namespace ajar::planner
