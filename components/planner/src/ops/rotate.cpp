#include "ajar/planner/ops/rotate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "ajar/planner/controllers.hpp"

namespace ajar::planner {
namespace {
constexpr double kProgress = 0.35;
}  // namespace

bool RotateOp::fingers_slide_round(OpContext& c) {
  // Knobs only: a lever turning in the fingers presses one and unloads the other (seen: the
  // default lever, turning as it should, 20 to 10 N on the weaker finger in 0.7 s), while a round
  // knob that does not turn lets both slide.
  if (handle_ != Handle::kKnob || !c.in.tactile || c.strategy == Strategy::kFtOnly) return false;
  const double grip = std::min(c.in.tactile->force_a, c.in.tactile->force_b);
  if (settled_grip_ < 0.0) {
    if (c.now - start_t_ >= c.settings.turn_settle_time) settled_grip_ = grip;
    return false;
  }
  if (grip >= c.settings.turn_slip_ratio * settled_grip_) return false;
  char why[160];
  std::snprintf(why, sizeof why,
                "the handle does not turn this way: the fingers slide round it (the weaker at %.1f of %.1f N)", grip,
                settled_grip_);
  c.status.reason = why;
  return true;
}

bool RotateOp::lever_stays(OpContext& c, bool at_force_stop) const {
  // At the force stop the check is made whatever the arc: a lever that held the gripper where it
  // was until the force stop level is at its stop in this sense, not at the end of its turn.
  if (handle_ != Handle::kLever || lever_followed_) return false;
  const double arc = turned_ * lever_radius_;
  if ((arc < c.settings.lever_follow_arc && !at_force_stop) || c.status.travel >= c.settings.lever_follow_ratio * arc)
    return false;
  char why[200];
  std::snprintf(why, sizeof why,
                "the lever does not turn this way: the gripper travelled %.1f cm of the turn's %.1f cm%s (it "
                "twists round a lever at its stop)",
                c.status.travel * 100.0, arc * 100.0, at_force_stop ? " at the force stop level" : "");
  c.status.reason = why;
  return true;
}

OpResult RotateOp::refuse(OpContext& c) {
  // A knob whose fingers slide round it has lost its grasp: refused at once (the planner lets go).
  // A lever held in place is untwisted first.
  if (handle_ == Handle::kKnob) {
    c.evidence.turn_refused = true;
    return OpResult::kMistake;
  }
  stage_ = Stage::kUnwinding;
  return OpResult::kRunning;
}

OpResult RotateOp::step(OpContext& c) {
  const PlannerSettings& s = c.settings;
  const Eigen::Vector3d n = c.door.normal_W;
  c.status.progress = kProgress;
  const bool knob = handle_ == Handle::kKnob;
  const double target = knob ? s.knob_turn_angle : s.lever_turn_angle;
  const double side = side_sign(c.variant.side) >= 0 ? 1.0 : -1.0;
  if (stage_ == Stage::kStart) {
    if (knob) {
      pivot_W_ = c.door.knob_center_W;
      sense_ = side;  // +: counter-clockwise seen along -n
    } else {
      // The pivot is the tip farther from the gripper, which holds the lever near its free end.
      // Not from the observation's grasp point: an observation taken with the hand on the lever
      // can call it a bar, grasped in its middle, both tips as far (seen: the turn then went
      // about the free end, the gripper turned 65 degrees in place, the lever stayed at 0 and
      // its door was reported LOCKED).
      const Eigen::Vector3d tcp = c.gripper().X_WG.translation();
      const double dl = (c.door.tip_left_W - tcp).norm();
      const double dr = (c.door.tip_right_W - tcp).norm();
      pivot_W_ = dl > dr ? c.door.tip_left_W : c.door.tip_right_W;
      const Eigen::Vector3d v = c.ep.translation() - pivot_W_;
      const double down_sign = n.cross(v).dot(up_W()) < 0.0 ? 1.0 : -1.0;
      sense_ = side * down_sign;
      lever_radius_ = v.norm();
    }
    p0_W_ = c.gripper().X_WG.translation();
    R0_W_ = c.gripper().X_WG.linear();
    ep0_ = c.ep;
    start_t_ = c.now;
    stage_ = Stage::kTurning;
    return OpResult::kRunning;
  }
  if (stage_ == Stage::kUnwinding) {
    // Back to where the turn began, the reason of the refusal kept; then the refusal.
    if (!step_towards(c.ep, ep0_, s.unwind_speed, s.turn_speed, c.dt)) return OpResult::kRunning;
    c.evidence.turn_refused = true;
    return OpResult::kMistake;
  }
  // The equilibrium point turns by sense_ * turned_ about n; the gripper follows, behind it.
  measured_ = sense_ * turn_about(R0_W_, c.gripper().X_WG.linear(), n);
  c.status.angle = knob ? measured_ : turned_;
  c.status.travel = (c.gripper().X_WG.translation() - p0_W_).norm();
  if (c.force_norm() > c.stop_force()) {
    if (lever_stays(c, true)) return refuse(c);
    c.status.reason = "handle rotation above force_limit";
    return OpResult::kDone;
  }
  if (fingers_slide_round(c) || lever_stays(c, false)) return refuse(c);
  if (!knob && turned_ * lever_radius_ >= s.lever_follow_arc) lever_followed_ = true;
  if (knob ? measured_ >= target : turned_ >= target) {
    c.status.reason = "handle turned";
    return OpResult::kDone;
  }
  if (knob && c.now - start_t_ > target / s.turn_speed + s.turn_extra_time) {
    c.status.reason = "knob turned only " + std::to_string(static_cast<int>(std::lround(measured_ * 180.0 / M_PI))) +
                      " of " + std::to_string(static_cast<int>(std::lround(target * 180.0 / M_PI))) + " degrees";
    return OpResult::kDone;
  }
  const double room = knob ? measured_ + s.turn_max_lead - turned_ : target - turned_;
  const double step = std::clamp(room, 0.0, s.turn_speed * c.dt);
  c.ep = rotate_about_axis(c.ep, pivot_W_, n, sense_ * step);
  turned_ += step;
  // Compliant turn (as the pull's F/T loop): the axis is perception's estimate, a few mm to cm
  // off the handle's real one, so the equilibrium point gives way to the force everywhere but
  // along the arc, where the force is the handle's spring the turn must overcome. A knob's grasp
  // sits on its axis: no arc, it gives way in every direction, and the axis moves with it (else
  // the next steps' turn about the old centre would swing the grasp off the real axis again).
  if (c.in.wrench && c.strategy != Strategy::kTactileOnly) {
    Eigen::Vector3d f = c.in.wrench->force_W;
    const Eigen::Vector3d tangent = n.cross(c.ep.translation() - pivot_W_);
    if (!knob && tangent.norm() > 0.01) f = project_normal_to_axis(f, tangent.normalized());
    const Eigen::Vector3d dx = compliant_correction(f, s.ft_position_gain, c.dt);
    c.ep.translation() += dx;
    if (knob) pivot_W_ += dx;
  }
  return OpResult::kRunning;
}

}  // namespace ajar::planner
