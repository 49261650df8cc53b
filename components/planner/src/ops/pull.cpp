#include "ajar/planner/ops/pull.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

namespace ajar::planner {
namespace {

constexpr double kProgressStart = 0.4;  // status.progress runs from here to kProgressStart + kProgressSpan
constexpr double kProgressSpan = 0.55;
// The largest circle a door leaf's handle runs on [m]: doors are at most 1.2 m wide (world.proto,
// DoorGym), the handle a few cm in from the latch edge. A drawer's straight path, with the few
// millimetres the compliant grasp wobbles, fits only much larger circles (sagitta of a 0.2 m
// chord: 3 mm at 1.6 m, 4 mm at the widest door's 1.15 m).
constexpr double kDoorMaxRadius = 1.6;
// The smallest leaf angle whose chord gives a knob's circle [rad]: a degree of scan noise is then
// a fifth of the radius (the angle past it reads within that fraction).
constexpr double kMinRadiusLeaf = 5.0 * M_PI / 180.0;

// Angle between two directions projected on the horizontal plane [rad]; the whole angle between
// them when either is within about 12 degrees of the vertical (projection shorter than 0.2).
double yaw_change(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector2d pa(a.x(), a.y()), pb(b.x(), b.y());
  if (pa.norm() < 0.2 || pb.norm() < 0.2) return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0));
  return std::abs(std::atan2(pa.x() * pb.y() - pa.y() * pb.x(), pa.dot(pb)));
}

}  // namespace

OpResult PullOp::step(OpContext& c) {
  const OpResult r = pull(c);
  if (r == OpResult::kRunning && stage_ == Stage::kPulling && !c.settings.fixed_base) {
    follow_with_base(c);
  } else if (base_moving_) {
    c.out.base = BaseCmd{};  // the one zero command that stops the base
    base_moving_ = false;
  }
  return r;
}

void PullOp::follow_with_base(OpContext& c) {
  const PlannerSettings& s = c.settings;
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  if (base_travel_ < s.base_follow_max) {
    // A pull comes towards the robot: the base backs away. A grasped push goes away from it: the
    // base comes after, never closer to the door's closed plane than base_door_clearance.
    const Pose& X = c.gripper().X_WG;
    const Eigen::Vector3d wrist_W = X.translation() - s.wrist_to_tcp * X.linear().col(2);
    const bool pull = sense_ == Sense::kPull;
    v = base_follow_velocity(wrist_W, c.shoulder_W, pull ? s.pull_keep_wrist_distance : 0.0,
                             pull ? std::numeric_limits<double>::infinity() : s.push_max_wrist_distance,
                             s.base_follow_gain, s.base_speed);
    const Eigen::Vector3d n = c.door.normal_W;  // out of the door, towards the robot
    const double clearance = (c.shoulder_W - c.door.grasp_point_W).dot(n);
    if (v.dot(n) < 0.0 && clearance <= s.base_door_clearance) v -= v.dot(n) * n;
    v.z() = 0.0;
  }
  if (v.norm() < 1e-9) {
    if (base_moving_) c.out.base = BaseCmd{};
    base_moving_ = false;
    return;
  }
  BaseCmd cmd;  // the base does not turn: its frame keeps W's axes
  cmd.vx = v.x();
  cmd.vy = v.y();
  c.out.base = cmd;
  base_travel_ += v.norm() * c.dt;
  base_moving_ = true;
}

void PullOp::unload(OpContext& c) const {
  // The equilibrium point goes just ahead of the measured gripper, towards the handle, so the
  // arm's spring stops pulling (or pushing) while q_eq catches up.
  const Pose& X = c.gripper().X_WG;
  c.ep = X;
  c.ep.translation() += (sense_ == Sense::kPull ? 1.0 : -1.0) * c.settings.pull_unload * X.linear().col(2);
}

void PullOp::opened_short_of_goal(OpContext& c, bool door, bool by_leaf, const char* angle_source) const {
  c.evidence.goal_reached = true;
  c.status.reason += door ? std::string(by_leaf ? ", the door past leaf_open_angle" : ", the door past door_open_angle") + angle_source
                          : ", the drawer past drawer_open_travel";
}

OpResult PullOp::pull(OpContext& c) {
  const PlannerSettings& s = c.settings;
  const GripperView& g = c.gripper();
  Status& st = c.status;
  if (stage_ == Stage::kStart) {
    p0_W_ = g.X_WG.translation();
    z0_W_ = g.X_WG.linear().col(2);
    controller_.reset();
    const auto& ops = c.variant.ops;
    knob_turned_ = std::find(ops.begin(), ops.end(), Operation::kRotateKnob) != ops.end();
    lever_turned_ = std::find(ops.begin(), ops.end(), Operation::kRotateLever) != ops.end();
    st.object_kind = ObjectKind::kUnknown;
    c.evidence.open_travel = 0.0;
    progress_W_ = g.X_WG.translation();
    progress_t_ = c.now;
    start_t_ = c.now;
    // The leaf's angle is the scan's against the door closed: a twist took that reference as it
    // began; without one (a grasped handle turned, or none) the pull takes it now.
    own_reference_ = std::find(ops.begin(), ops.end(), Operation::kTwist) == ops.end();
    if (own_reference_) c.out.request_motion_reference = true;
    door_path_.reset(g.X_WG.translation());
    leaf_anchor_.reset();
    stage_ = Stage::kPulling;
    return OpResult::kRunning;
  }
  const double travel = (g.X_WG.translation() - p0_W_).norm();
  // A turned handle is held turned (no loop correction about the approach axis, the turn's lead
  // kept) until the latch is clear, probe_travel out; the bolt catches only within the latch's
  // play of closed. Not held, a knob latched again half a second into a pull, and a lever's spring
  // turned it back past its latch angle within 0.4 s while the pull was refused and the push after
  // it began (47 to 37 degrees, latched again, the door reported LOCKED). Past it, a knob's turn
  // is let go at once (the equilibrium point's orientation to the gripper's) and the knob held
  // there, no loop turning about its axis, as the grasp turns in the fingers anyway (a knob push
  // door held turned with the lead met the force limit at 24-29 degrees; let go so, it opened at
  // 29 N). A lever is left to the loops, which give way about the approach axis (held, the default
  // lever door's grasp was forced down off its lever at 11 degrees).
  const bool latch_clear = travel >= s.probe_travel;
  if (knob_turned_ && latch_clear && !turn_let_go_) {
    c.ep.linear() = g.X_WG.linear();
    turn_let_go_ = true;
  }
  controller_.hold_turn(knob_turned_ || (lever_turned_ && !latch_clear));
  // Seed 000's measure: the gripper's turn about the vertical (the approach axis projected on
  // the floor), not the whole relative rotation, which also holds the compliant twist of the
  // grasp about the handle. It decides door or drawer. The door's angle, once the handle's path
  // is long enough, is the angle that path swept about its circle (door_path.hpp): the gripper's
  // yaw leads or lags a compliant grasp.
  const double yaw = yaw_change(z0_W_, g.X_WG.linear().col(2));
  door_path_.add(g.X_WG.translation());
  const std::optional<double> swept = door_path_.swept_angle(s.door_decision_travel);
  // The door's angle: the scan's leaf angle when door/motion has one on enough points (and, after
  // a reference this pull requested, only once that reference scan can have been taken). Else,
  // once the path is long enough: the path's, and for a handle held firmly (a lever, a bar: not a
  // knob, which turns in the fingers) the larger of the path's and the gripper's yaw. The path
  // reads low when the grasp slides along the handle (seen: 35 degrees with the default door's
  // leaf at 61, the arm then met the leaf at 60 N), while the yaw of a gripper that no longer
  // pitches lagged the leaf by 3 degrees there. Stopping on the larger keeps the pull from going
  // on into the leaf.
  const auto& m = c.in.motion;
  const bool scan_ok = s.leaf_angle_points > 0 && m && m->reference_valid && m->leaf_angle_valid &&
                       m->leaf_inlier_points >= s.leaf_angle_points &&
                       (!own_reference_ || c.now - start_t_ >= s.leaf_angle_delay);
  const bool knob = c.door.type == HandleType::kKnob;
  std::optional<double> path_angle;
  if (swept) path_angle = knob ? *swept : std::max(*swept, yaw);
  // Once the scan has seen the leaf in this pull, a scan that misses it (the arm across the
  // beams, the leaf at the view's edge) does not hand a knob's angle back to the path: the angle
  // is the last leaf angle plus what the path turned since, to the leaf's goal. A knob turns in
  // the fingers and its path reads high (seen: a knob door's path at 36 degrees with the leaf at
  // 19, while the leaf, seen a moment before at 18.9, was missed for one scan). A lever's or a
  // bar's grasp slides along the handle and its path reads low, the last leaf angle (noisy, once
  // 21 then 14 degrees in two scans) high: theirs goes back to the path and its goal (seen with
  // the leaf carried on: the default door to 59 degrees at a goal of 40, the arm meeting the leaf
  // at 51 N; a lever door to 35.0 at a goal of 35).
  const double path_now = path_angle ? *path_angle : yaw;
  // The chord of the handle's circle is what a knob's wobbling grasp keeps best: the TCP's path
  // curves with it (seen: fitted at 0.4 m of radius on a leaf of 0.8, its swept angle 40 degrees
  // with the leaf at 20), while the TCP's distance from where it began matched the leaf's chord
  // to 2 mm. The leaf angle seen with it gives the circle's radius.
  const double chord = (g.X_WG.translation() - p0_W_).head<2>().norm();
  if (scan_ok) leaf_anchor_ = LeafAnchor{m->leaf_angle, path_now, chord};
  const bool carried = !scan_ok && leaf_anchor_.has_value() && knob;
  const bool by_chord = carried && leaf_anchor_->leaf >= kMinRadiusLeaf && leaf_anchor_->chord > 0.0;
  std::optional<double> door_angle;
  if (scan_ok) {
    door_angle = m->leaf_angle;
  } else if (by_chord) {
    const double radius = leaf_anchor_->chord / (2.0 * std::sin(leaf_anchor_->leaf / 2.0));
    door_angle = std::max(leaf_anchor_->leaf, 2.0 * std::asin(std::min(1.0, chord / (2.0 * radius))));
  } else if (carried) {
    door_angle = leaf_anchor_->leaf + std::max(0.0, path_now - leaf_anchor_->path);
  } else {
    door_angle = path_angle;
  }
  // The goal: the leaf's (past the judge's 35 degrees by a margin) while the leaf decides.
  const bool by_leaf = scan_ok || carried;
  const double done_angle = by_leaf ? s.leaf_done_angle : s.door_done_angle;
  const double open_angle = by_leaf ? s.leaf_open_angle : s.door_open_angle;
  const char* by = scan_ok ? " (the scan's leaf angle)"
                   : by_chord ? " (the chord on the circle of the last leaf angle)"
                   : carried ? " (the last leaf angle and the path since)"
                             : " (the handle path's angle)";
  const double angle = st.object_kind == ObjectKind::kDoor && door_angle ? *door_angle : yaw;
  st.travel = travel;
  st.angle = angle;
  c.evidence.open_travel = travel;
  c.evidence.travel_proves_motion = true;
  if (travel >= s.check_travel) c.evidence.door_motion_seen = true;
  // A lever is on a door (seed 002's pattern per handle type). Otherwise seed 000 VII-A: door or
  // drawer, decided once after door_decision_travel by the gripper's turn. (A knob keeps the turn
  // test: its grasp turns about the knob, so the gripper's yaw lags the door and the pull would
  // go on past the 35 degrees; seen: the knob slipped out and the retry hit 83 N.)
  // Perception's fixture first, when it saw one: the plane above the handle tells a leaf from a
  // drawer front before any travel, and is what the handle's shape cannot say (seen: a knob door's
  // path too straight at door_decision_travel, taken for a drawer and "opened" at 16 degrees by
  // drawer_done_travel; a drawer's bar taken for a lever, pulled as a door to its end stop).
  if (st.object_kind == ObjectKind::kUnknown && c.door.fixture != ObjectKind::kUnknown) st.object_kind = c.door.fixture;
  if (st.object_kind == ObjectKind::kUnknown && (c.door.type == HandleType::kLever || sense_ == Sense::kPush))
    st.object_kind = ObjectKind::kDoor;
  // The path decides as well as the turn: a grasped knob turns in the fingers, so its gripper's yaw
  // lags the door (seen: a knob door taken for a drawer at 21 degrees, "opened" by 0.25 m of
  // travel), while the handle's path curves about the hinge whatever the grasp does.
  if (st.object_kind == ObjectKind::kUnknown && travel >= s.door_decision_travel) {
    const std::optional<double> r = door_path_.radius(s.door_decision_travel * 0.9);
    const bool curved = r && *r <= kDoorMaxRadius;
    st.object_kind = yaw > s.door_decision_angle || curved ? ObjectKind::kDoor : ObjectKind::kDrawer;
  }
  const bool door = st.object_kind == ObjectKind::kDoor;
  const double goal_fraction = door ? angle / done_angle : travel / s.drawer_done_travel;
  st.progress = kProgressStart + kProgressSpan * std::clamp(goal_fraction, 0.0, 1.0);
  // Done only once door_angle is known (the scan's, or a path long enough for it: no door's
  // handle sweeps 35 degrees in less path than it takes), a knob's without the yaw: its yaw can
  // lead the door (seen: a knob's gripper yawed 36 degrees on a door at 16, its two point
  // contacts holding no torque about the vertical).
  if ((door && door_angle && *door_angle >= done_angle) ||
      (st.object_kind == ObjectKind::kDrawer && travel >= s.drawer_done_travel)) {
    c.evidence.goal_reached = true;
    // Unload here too: left leading the gripper, the equilibrium point goes on pulling through
    // CHECK (seen: 45 N in the check, the handle then pulled out of the fingers).
    unload(c);
    st.reason = door ? std::string(by_leaf ? "door turned past leaf_done_angle" : "door turned past door_done_angle") + by : "drawer past drawer_done_travel";
    return OpResult::kDone;
  }
  // Stopped short of the goal, the door may still be open enough: the check then calls it done.
  const bool open_enough = (door && door_angle && *door_angle >= open_angle) ||
                           (st.object_kind == ObjectKind::kDrawer && travel >= s.drawer_open_travel);
  // The probe reads the force against this direction only (the wrench on the gripper opposing
  // its motion along z_G), not |F|: a grasped push that takes over from a refused pull starts
  // with the pull's load still decaying, a force along the push (seen: 26 N left from the pull,
  // read by |F| as the push refused within 3 mm, a knob push door reported LOCKED).
  const Eigen::Vector3d motion_W = (sense_ == Sense::kPull ? -1.0 : 1.0) * g.X_WG.linear().col(2);
  const double resisting = c.in.wrench ? -c.in.wrench->force_W.dot(motion_W) : 0.0;
  if (travel < s.probe_travel && resisting > s.probe_force) {
    // The spring lets go along the way, at the measured gripper: not pull_unload ahead of it,
    // into the door, where the other direction, which takes over still holding the handle, would
    // start against the spring's load (seen: a 14 kg lever push door's grasped push met 20 N at
    // once, read the leaf's inertia as a stop and called the door LOCKED). Its orientation stays:
    // it holds the handle turned (seen: set to the gripper's, a knob 4 degrees past its latch
    // angle slipped back, latched again, and the push after it met the strike at 29 N).
    c.ep.translation() = g.X_WG.translation();
    c.evidence.direction_refused = true;
    char why[120];
    std::snprintf(why, sizeof why, "the door does not %s (%.0f N against it within %.0f mm)",
                  sense_ == Sense::kPull ? "come this way" : "go this way", resisting, travel * 1000.0);
    st.reason = why;
    return OpResult::kDone;
  }
  steps_over_limit_ = c.force_norm() > c.stop_force() ? steps_over_limit_ + 1 : 0;
  if (steps_over_limit_ >= s.pull_limit_steps) {
    unload(c);
    st.reason = sense_ == Sense::kPull ? "pull force above force_limit" : "grasped push force above force_limit";
    if (open_enough) opened_short_of_goal(c, door, by_leaf, by);
    return OpResult::kDone;
  }
  if ((g.X_WG.translation() - progress_W_).norm() >= s.pull_stall_distance) {
    progress_W_ = g.X_WG.translation();
    progress_t_ = c.now;
  } else if (c.now - progress_t_ >= s.pull_stall_time) {
    // The check decides what it was: partial if the door had moved, else this variant failed.
    c.ep = g.X_WG;
    st.reason = std::string(sense_ == Sense::kPull ? "the pull" : "the grasped push") + " stalled (the gripper did not advance " +
                std::to_string(static_cast<int>(s.pull_stall_distance * 1000.0)) + " mm in " +
                std::to_string(static_cast<int>(s.pull_stall_time)) + " s)";
    if (open_enough) opened_short_of_goal(c, door, by_leaf, by);
    return OpResult::kDone;
  }
  // Stop pulling when the equilibrium point runs away from a gripper that does not follow.
  const bool runaway = (c.ep.translation() - g.X_WG.translation()).norm() > s.pull_runaway_distance;
  const double speed = runaway ? 0.0 : sense_ == Sense::kPull ? s.pull_speed : -s.push_speed;
  const Eigen::Vector3d z_before = c.ep.linear().col(2);
  c.ep = controller_.update(c.ep, g.X_WG, c.in.wrench, c.in.tactile, c.strategy, c.dt, speed);
  if (knob && latch_clear && sense_ == Sense::kPush) hold_knob_push_heading(c, z_before);
  return OpResult::kRunning;
}

namespace {
// Signed turn about the vertical from the heading of a to that of b [rad]; 0 when either is
// within about 12 degrees of the vertical.
double heading_turn(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector2d pa(a.x(), a.y()), pb(b.x(), b.y());
  if (pa.norm() < 0.2 || pb.norm() < 0.2) return 0.0;
  return std::atan2(pa.x() * pb.y() - pa.y() * pb.x(), pa.dot(pb));
}
}  // namespace

void PullOp::hold_knob_push_heading(OpContext& c, const Eigen::Vector3d& z_before) {
  const PlannerSettings& s = c.settings;
  // The loops' turn about the vertical in this step is taken back whole, and what turned before
  // the latch was clear is turned back at knob_steer_rate.
  const double loops_turn = heading_turn(z_before, c.ep.linear().col(2));
  const double back = heading_turn(z_before, z0_W_);
  const double limit = s.knob_steer_rate * c.dt;
  c.ep = rotate_in_world(c.ep, Eigen::Vector3d::UnitZ() * (std::clamp(back, -limit, limit) - loops_turn));
}


}  // namespace ajar::planner
