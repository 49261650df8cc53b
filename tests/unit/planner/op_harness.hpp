// Steps one sub-operation (ajar/planner/ops/*.hpp) alone against a quasi-static world of
// door_world.hpp, as the planner would: each step the world answers the last equilibrium point
// and gripper command, the operation gets a context over the harness's state, and its result
// and stage are recorded. 50 Hz unless `dt` is changed. A test builds the operation at the time
// of its first step (`h.t`); the planner builds it one loop step earlier, at the end of the
// operation before, so a stage's clock reads one step more there.
#pragma once

#include <cstddef>
#include <functional>
#include <type_traits>
#include <vector>

#include "ajar/planner/ops/op_context.hpp"
#include "door_world.hpp"

namespace ajar::planner::test {

class OpHarness {
 public:
  PlannerSettings settings;
  DoorView door;
  Variant variant;
  Strategy strategy = Strategy::kFused;
  double dt = 0.02;  // [s]
  double t = 0.0;    // [s] of the next step
  Pose ep = start_pose();
  Status status;
  AttemptEvidence evidence;
  Outputs last_out;              // what the last step sent (the world answers it next)
  std::vector<Outputs> history;  // every step's outputs
  Inputs last_in;                // what the last step saw
  // The shoulder, moved with the base commands the operation sends, as the planner does.
  Eigen::Vector3d shoulder_W = PlannerSettings{}.shoulder_W;

  // One step of `op` (anything with OpResult step(OpContext&)) against `world`; `edit` may change
  // the inputs first.
  template <class World, class Op>
  OpResult step(World& world, Op& op, const std::function<void(Inputs&)>& edit = {}) {
    Outputs to_world = last_out;
    to_world.X_WG_eq = ep;
    to_world.ep_active = true;
    last_in = world.step(to_world, dt);
    if (edit) edit(last_in);
    Outputs out;
    OpContext c{settings, last_in, door, variant, strategy, t, dt, ep, status, out, evidence, shoulder_W};
    const OpResult r = op.step(c);
    if (out.base) shoulder_W += Eigen::Vector3d(out.base->vx, out.base->vy, 0.0) * dt;
    out.X_WG_eq = ep;
    last_out = out;
    history.push_back(out);
    t += dt;
    return r;
  }

  // Steps until the operation is not running or `max_time` [s] passed; `each(op)`, if given,
  // sees every step after it ran.
  template <class World, class Op, class Each = std::nullptr_t>
  OpResult run(World& world, Op& op, double max_time, Each each = nullptr) {
    const double end = t + max_time;
    OpResult r = OpResult::kRunning;
    while (r == OpResult::kRunning && t < end) {
      r = step(world, op);
      if constexpr (!std::is_null_pointer_v<Each>) each(static_cast<const Op&>(op));
    }
    return r;
  }
};

// The gripper of GraspWorld already holding its handle (the state a grasp leaves): at the
// handle, closed in force mode.
inline void hold_handle(GraspWorld& w, OpHarness& h) {
  Pose X = start_pose();
  X.translation() = w.handle(0.0);
  w.X_WG = X;
  w.R0 = X;
  w.grasped = true;
  w.force_mode = true;
  w.width = 2 * w.handle_radius;
  h.ep = X;
  h.status.grasped = true;
}

// A pull harness on GraspWorld with its handle of `type` held, the shoulder 0.9 m from the handle
// as the approach leaves it (ops/pull.hpp's tests).
inline OpHarness holding(GraspWorld& w, HandleType type = HandleType::kPull) {
  OpHarness h;
  h.door = door_view(type, w.handle0);
  h.variant = make_variant(type, Direction::kPull, 0);
  hold_handle(w, h);
  h.shoulder_W = Eigen::Vector3d(-0.2, 0.0, 0.91);
  return h;
}

// Where the equilibrium point drags the gripper freely: no contact, or a constant force on it.
class FreeWorld {
 public:
  Pose X_WG = start_pose();
  Eigen::Vector3d force_W = Eigen::Vector3d::Zero();  // [N] on the gripper
  double width = 0.09;                                // [m]
  Inputs step(const Outputs& out, double) {
    X_WG = out.X_WG_eq;
    if (out.gripper && out.gripper->mode == GripperCmd::kPosition) width = out.gripper->width;
    Inputs in;
    GripperView g;
    g.X_WG = X_WG;
    g.X_WG_eq = out.X_WG_eq;
    g.width = width;
    in.gripper = g;
    WrenchView w;
    w.force_W = force_W;
    in.wrench = w;
    in.tactile = TactileView{};
    return in;
  }
};

}  // namespace ajar::planner::test
