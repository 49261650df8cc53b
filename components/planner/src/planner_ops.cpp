// The sub-operations of one attempt. Each returns kRunning until it is over; limits that end an
// operation (force, travel) are not errors: CHECK decides from the door's motion what they meant.
#include <algorithm>
#include <cmath>

#include "ajar/planner/planner.hpp"

namespace ajar::planner {

namespace {

// y_G (finger A) normal to the handle's long axis, in the door plane, pointing up when it can.
Eigen::Vector3d finger_axis_hint(const DoorView& d, const Eigen::Vector3d& approach) {
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  if (d.type == HandleType::kKnob) return up;
  Eigen::Vector3d y = approach.normalized().cross(d.X_WH.linear().col(0));
  if (y.norm() < 0.3) return up;
  y.normalize();
  if (y.dot(up) < 0.0) y = -y;
  return y;
}

// Angle between two directions projected on the horizontal plane [rad]; the whole rotation angle
// when either is (nearly) vertical.
double yaw_change(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector2d pa(a.x(), a.y()), pb(b.x(), b.y());
  if (pa.norm() < 0.2 || pb.norm() < 0.2) return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0));
  return std::abs(std::atan2(pa.x() * pb.y() - pa.y() * pb.x(), pa.dot(pb)));
}

}  // namespace

Planner::OpResult Planner::op_grasp(const Inputs& in, double now, double dt) {
  const GripperView& g = *in.gripper;
  const Eigen::Vector3d a = door_.approach_W.normalized();
  Pose grasp = Pose::Identity();
  grasp.linear() = gripper_orientation(a, finger_axis_hint(door_, a));
  grasp.translation() = door_.grasp_point_W;
  status_.progress = 0.2;
  switch (stage_) {
    case 0: {  // seed 000 VI-1 coarse approach to the pre-grasp pose, gripper open
      if (first_call_) set_gripper(GripperCmd::kPosition, s_.open_width, s_.grip_force);
      Pose pre = grasp;
      pre.translation() -= s_.pregrasp_distance * a;
      status_.sub_operation = "coarse_approach";
      if (step_towards(ep_, pre, s_.coarse_speed, s_.coarse_angular_speed, dt) &&
          now - stage_start_ > 0.5) {
        stage_ = 1;
        stage_start_ = now;
      }
      return OpResult::kRunning;
    }
    case 1: {  // VI-2 fine approach along the approach vector
      status_.sub_operation = "fine_approach";
      const bool bumped = in.wrench && in.wrench->force_W.dot(a) < -2.0 * s_.contact_force;
      if (bumped) ep_.translation() = g.X_WG.translation();  // stop where contact happened
      if (bumped || step_towards(ep_, grasp, s_.fine_speed, s_.coarse_angular_speed, dt)) {
        stage_ = 2;
        stage_start_ = now;
        last_tick_ = now;
        width_cmd_ = std::min(s_.open_width, g.width > 0.0 ? g.width : s_.open_width);
      }
      return OpResult::kRunning;
    }
    case 2: {  // VI-3 grasp with tactile feedback: seed 002 Procedure 1
      status_.sub_operation = "close";
      if (now - stage_start_ > s_.grasp_timeout) {
        status_.reason = "Procedure 1 did not load both fingers within grasp_timeout";
        return OpResult::kMistake;
      }
      if (now - last_tick_ < s_.grasp_step_period) return OpResult::kRunning;
      last_tick_ = now;
      if (!in.tactile) return OpResult::kRunning;
      const bool up_loaded = in.tactile->force_a >= s_.grasp_force_threshold;
      const bool down_loaded = in.tactile->force_b >= s_.grasp_force_threshold;
      const Eigen::Vector3d y = ep_.linear().col(1);
      if (up_loaded && down_loaded) {
        set_gripper(GripperCmd::kForce, 0.0, s_.grip_force);
        status_.grasped = true;
        stage_ = 3;
        stage_start_ = now;
      } else if (up_loaded) {
        ep_.translation() += s_.arm_interval * y;  // arm.up(ARM_INTERVAL)
      } else if (down_loaded) {
        ep_.translation() -= s_.arm_interval * y;  // arm.down(ARM_INTERVAL)
      } else {
        width_cmd_ -= s_.gripper_interval;  // gripper.close(GRIPPER_INTERVAL)
        if (width_cmd_ < 0.004) {
          status_.reason = "gripper closed without touching the handle";
          return OpResult::kMistake;
        }
        set_gripper(GripperCmd::kPosition, width_cmd_, s_.grip_force);
      }
      return OpResult::kRunning;
    }
    case 3: {  // align with theta, phi, rho (the tactile P loop alone, no pulling)
      status_.sub_operation = "align";
      if (in.tactile) {
        const Eigen::Vector3d r = tactile_rotation_G(*in.tactile, s_.tactile_signs);
        ep_ = rotate_in_world(ep_, ep_.linear() * (s_.tactile_orientation_gain * r * dt));
      }
      if (now - stage_start_ >= s_.align_duration) {
        stage_ = 4;
        stage_start_ = now;
      }
      return OpResult::kRunning;
    }
    default:  // VI-4 depart: settle with a fixed pose before operating the handle
      status_.sub_operation = "depart";
      status_.reason = "grasped";
      return now - stage_start_ >= 0.2 ? OpResult::kDone : OpResult::kRunning;
  }
}

Planner::OpResult Planner::op_hook(const Inputs& in, double now, double dt) {
  const GripperView& g = *in.gripper;
  const Eigen::Vector3d n = door_.normal_W;
  const bool left = variant().side >= 0;
  const Eigen::Vector3d tip = left ? door_.tip_left_W : door_.tip_right_W;
  const Eigen::Vector3d other = left ? door_.tip_right_W : door_.tip_left_W;
  Eigen::Vector3d inward = other - tip;
  inward -= inward.dot(n) * n;
  if (inward.norm() > 1e-6) inward.normalize();
  const Eigen::Vector3d contact = tip + s_.tip_inset * inward;
  const double push = in.wrench ? in.wrench->force_W.dot(n) : 0.0;
  const double lift = in.wrench ? in.wrench->force_W.dot(up()) : 0.0;
  status_.progress = 0.25;
  switch (stage_) {
    case 0: {  // closed gripper, above the contact point, off the door
      if (first_call_) set_gripper(GripperCmd::kPosition, 0.0, s_.grip_force);
      Pose pre = Pose::Identity();
      pre.linear() = gripper_orientation(-n, up());
      pre.translation() = contact + s_.hook_above * up() + s_.hook_standoff * n;
      status_.sub_operation = "reach_pre";
      if (step_towards(ep_, pre, s_.coarse_speed, s_.coarse_angular_speed, dt) && now - stage_start_ > 0.5) {
        stage_ = 1;
        stage_start_ = now;
        op_ep0_ = ep_;
      }
      return OpResult::kRunning;
    }
    case 1: {  // seed 001 VI-B: reach out until contact with the door
      status_.sub_operation = "reach_door";
      if (push > s_.contact_force) {
        contact_p_ = g.X_WG.translation();
        stage_ = 2;
        stage_start_ = now;
        return OpResult::kRunning;
      }
      ep_.translation() -= s_.fine_speed * dt * n;
      if ((ep_.translation() - op_ep0_.translation()).norm() > s_.hook_standoff + 0.15) {
        status_.reason = "reached out without touching the door";
        return OpResult::kMistake;
      }
      return OpResult::kRunning;
    }
    case 2: {  // back off 2 cm from the door
      status_.sub_operation = "back_off";
      Pose target = ep_;
      target.translation() = contact_p_ + s_.back_off * n;
      if (step_towards(ep_, target, s_.fine_speed, s_.coarse_angular_speed, dt)) {
        stage_ = 3;
        stage_start_ = now;
        op_ep0_ = ep_;
      }
      return OpResult::kRunning;
    }
    default: {  // move down until contact with the handle near the tip
      status_.sub_operation = "down_to_handle";
      if (lift > s_.contact_force) {
        status_.reason = "contact with the handle";
        return OpResult::kDone;
      }
      ep_.translation() -= s_.fine_speed * dt * up();
      if ((ep_.translation() - op_ep0_.translation()).norm() > s_.hook_above + 0.08) {
        status_.reason = "moved down without touching the handle";
        return OpResult::kMistake;
      }
      return OpResult::kRunning;
    }
  }
}

Planner::OpResult Planner::op_twist(const Inputs& in, double now, double dt) {
  const Eigen::Vector3d n = door_.normal_W;
  const double f = force_norm(in);
  status_.progress = 0.35;
  if (first_call_) {
    out_.request_motion_reference = true;  // seed 001: compare with a scan taken before twisting
    const bool left = variant().side >= 0;
    Eigen::Vector3d inward = (left ? door_.tip_right_W - door_.tip_left_W
                                   : door_.tip_left_W - door_.tip_right_W);
    inward -= inward.dot(n) * n + inward.dot(up()) * up();
    if (inward.norm() > 1e-6) inward.normalize();
    // The tip moves down and towards the handle's axis: a line at twist_angle from vertical.
    line_dir_ = -std::cos(s_.twist_angle) * up() + std::sin(s_.twist_angle) * inward;
    op_ep0_ = ep_;
    return OpResult::kRunning;
  }
  status_.travel = (ep_.translation() - op_ep0_.translation()).dot(line_dir_);
  if (now - op_start_ > 0.5 && door_moved(in)) {
    motion_seen_ = true;
    status_.reason = "door motion while twisting";
    return OpResult::kDone;
  }
  if (f > s_.force_limit - s_.force_stop_margin) {
    force_limited_ = true;
    status_.reason = "twist force above force_limit (end stop or locked)";
    ep_.translation() = in.gripper->X_WG.translation() + s_.back_off * 0.25 * n;  // unload a little
    return OpResult::kDone;
  }
  if (now - op_start_ > s_.twist_grace && f < s_.slip_force) {
    status_.reason = "twist force below slip_force: slipped off the handle";
    return OpResult::kMistake;
  }
  if (status_.travel >= s_.twist_max_travel) {
    status_.reason = "twist line at its end";
    return OpResult::kDone;
  }
  if (now - last_tick_ + 1e-9 < s_.twist_period) return OpResult::kRunning;
  last_tick_ = now;
  // Seed 001 VI-C: 0.5 cm along the line, and 0.5 cm out of / into the door by the 10 N bang-bang.
  const double push = in.wrench ? in.wrench->force_W.dot(n) : 0.0;
  ep_.translation() += s_.twist_step * line_dir_;
  ep_.translation() += (push > s_.push_force ? 1.0 : -1.0) * s_.twist_step * n;
  return OpResult::kRunning;
}

Planner::OpResult Planner::op_rotate(const Inputs& in, double now, double dt, bool knob) {
  const Eigen::Vector3d n = door_.normal_W;
  status_.progress = 0.35;
  const double target = knob ? s_.knob_turn_angle : s_.lever_turn_angle;
  if (first_call_) {
    if (knob) {
      pivot_ = door_.knob_center_W;
      turn_sign_ = variant().side >= 0 ? 1.0 : -1.0;  // +: counter-clockwise seen along -n
    } else {
      // The pivot is the tip farther from the grasp point (the grasp is near the free end).
      const double dl = (door_.tip_left_W - door_.grasp_point_W).norm();
      const double dr = (door_.tip_right_W - door_.grasp_point_W).norm();
      pivot_ = dl > dr ? door_.tip_left_W : door_.tip_right_W;
      const Eigen::Vector3d v = ep_.translation() - pivot_;
      const double down_sign = n.cross(v).dot(up()) < 0.0 ? 1.0 : -1.0;
      turn_sign_ = (variant().side >= 0 ? 1.0 : -1.0) * down_sign;
    }
    op_ep0_ = ep_;
    op_X0_ = in.gripper->X_WG;
    return OpResult::kRunning;
  }
  status_.angle = turned_;
  status_.travel = (in.gripper->X_WG.translation() - op_X0_.translation()).norm();
  if (force_norm(in) > s_.force_limit - s_.force_stop_margin) {
    force_limited_ = true;
    status_.reason = "handle rotation above force_limit";
    return OpResult::kDone;
  }
  if (turned_ >= target) {
    status_.reason = "handle turned";
    return OpResult::kDone;
  }
  const double step = std::min(s_.turn_speed * dt, target - turned_);
  ep_ = rotate_about_axis(ep_, pivot_, n, turn_sign_ * step);
  turned_ += step;
  return OpResult::kRunning;
}

Planner::OpResult Planner::op_pull(const Inputs& in, double now, double dt) {
  const GripperView& g = *in.gripper;
  if (first_call_) {
    op_X0_ = g.X_WG;
    op_ep0_ = ep_;
    pull_.reset();
    status_.object_kind = ObjectKind::kUnknown;
    open_travel_ = 0.0;
    progress_p_ = g.X_WG.translation();
    progress_t_ = now;
    door_path_.reset(g.X_WG.translation());
    return OpResult::kRunning;
  }
  const double travel = (g.X_WG.translation() - op_X0_.translation()).norm();
  // Seed 000's measure: the gripper's turn about the vertical (the approach axis projected on
  // the floor), not the whole relative rotation, which also holds the compliant twist of the
  // grasp about the handle. It decides door or drawer. The door's angle, once the handle's path
  // is long enough, is the angle that path swept about its circle (door_path.hpp): the gripper's
  // yaw leads or lags a compliant grasp.
  const double yaw = yaw_change(op_X0_.linear().col(2), g.X_WG.linear().col(2));
  door_path_.add(g.X_WG.translation());
  const std::optional<double> swept = door_path_.swept_angle(s_.door_decision_travel);
  const double angle = status_.object_kind == ObjectKind::kDoor && swept ? *swept : yaw;
  status_.travel = travel;
  status_.angle = angle;
  open_travel_ = travel;
  travel_proves_motion_ = true;
  if (travel >= s_.check_travel) motion_seen_ = true;
  // A lever is on a door (seed 002's pattern per handle type). Otherwise seed 000 VII-A: door or
  // drawer, decided once after door_decision_travel by the gripper's turn. (A knob keeps the turn
  // test: its grasp turns about the knob, so the gripper's yaw lags the door and the pull would
  // go on past the 35 degrees; seen: the knob slipped out and the retry hit 83 N.)
  if (status_.object_kind == ObjectKind::kUnknown && door_.type == HandleType::kLever) {
    status_.object_kind = ObjectKind::kDoor;
  }
  if (status_.object_kind == ObjectKind::kUnknown && travel >= s_.door_decision_travel) {
    status_.object_kind = yaw > s_.door_decision_angle ? ObjectKind::kDoor : ObjectKind::kDrawer;
  }
  const double goal_fraction =
      status_.object_kind == ObjectKind::kDoor ? angle / s_.door_done_angle
                                               : travel / s_.drawer_done_travel;
  status_.progress = 0.4 + 0.55 * std::clamp(goal_fraction, 0.0, 1.0);
  if ((status_.object_kind == ObjectKind::kDoor && angle >= s_.door_done_angle) ||
      (status_.object_kind == ObjectKind::kDrawer && travel >= s_.drawer_done_travel)) {
    open_success_ = true;
    status_.reason = status_.object_kind == ObjectKind::kDoor ? "door turned past door_done_angle"
                                                              : "drawer past drawer_done_travel";
    return OpResult::kDone;
  }
  if (force_norm(in) > s_.force_limit - s_.force_stop_margin) {
    if (limit_since_ < 0.0) limit_since_ = now;
    if (now - limit_since_ >= 0.03) {  // two steps: not on a single spike
      force_limited_ = true;
      // Unload: the equilibrium point goes ahead of the measured gripper, towards the handle, so
      // the arm's spring stops pulling while q_eq catches up.
      ep_ = g.X_WG;
      ep_.translation() += 0.5 * s_.back_off * g.X_WG.linear().col(2);
      status_.reason = "pull force above force_limit";
      return OpResult::kDone;
    }
  } else {
    limit_since_ = -1.0;
  }
  if ((g.X_WG.translation() - progress_p_).norm() >= s_.pull_stall_distance) {
    progress_p_ = g.X_WG.translation();
    progress_t_ = now;
  } else if (now - progress_t_ >= s_.pull_stall_time) {
    // The check decides what it was: partial if the door had moved, else this variant failed.
    ep_ = g.X_WG;
    status_.reason = "the pull stalled (the gripper did not advance " +
                     std::to_string(static_cast<int>(s_.pull_stall_distance * 1000.0)) + " mm in " +
                     std::to_string(static_cast<int>(s_.pull_stall_time)) + " s)";
    return OpResult::kDone;
  }
  // Stop pulling when the equilibrium point runs away from a gripper that does not follow.
  const bool runaway = (ep_.translation() - g.X_WG.translation()).norm() > 0.08;
  ep_ = pull_.update(ep_, g.X_WG, in.wrench, in.tactile, goal_.strategy, dt, !runaway);
  return OpResult::kRunning;
}

Planner::OpResult Planner::op_push(const Inputs& in, double now, double dt) {
  const GripperView& g = *in.gripper;
  const Eigen::Vector3d dir = -door_.normal_W;
  if (first_call_) {
    op_X0_ = g.X_WG;
    op_ep0_ = ep_;
    open_travel_ = 0.0;
    return OpResult::kRunning;
  }
  const double ep_travel = (ep_.translation() - op_ep0_.translation()).dot(dir);
  open_travel_ = (g.X_WG.translation() - op_X0_.translation()).dot(dir);
  status_.travel = open_travel_;
  status_.progress = 0.4 + 0.55 * std::clamp(ep_travel / s_.push_distance, 0.0, 1.0);
  // The gripper's travel proves motion only when the scan cannot tell: a tip that slips past the
  // handle travels to the door face too (seen on the default pull door: 5 cm forward, 41 N against
  // the latched door, while the scan showed no beam moved). A door that really swings away moves
  // the scan, and door_moved() sees that.
  const bool scan_sees_door = in.motion && in.motion->reference_valid && in.motion->compared_points >= s_.motion_points;
  travel_proves_motion_ = !scan_sees_door;
  if (open_travel_ >= s_.check_travel && travel_proves_motion_) motion_seen_ = true;
  const double opposing = in.wrench ? in.wrench->force_W.dot(-dir) : 0.0;
  if (opposing > s_.push_force_limit || force_norm(in) > s_.force_limit - s_.force_stop_margin) {
    force_limited_ = true;
    // Unload: the equilibrium point goes behind the measured gripper, away from the door, so the
    // arm's spring pulls back instead of keeping the push while q_eq catches up.
    ep_.translation() = g.X_WG.translation() - s_.back_off * dir;
    status_.reason = "push force above push_force_limit";
    return OpResult::kDone;
  }
  if (ep_travel >= s_.push_distance) {
    open_success_ = true;
    status_.reason = "pushed push_distance";
    return OpResult::kDone;
  }
  ep_.translation() += s_.push_speed * dt * dir;
  return OpResult::kRunning;
}

}  // namespace ajar::planner
