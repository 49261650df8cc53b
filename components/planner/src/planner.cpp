// Task management, events, PERCEIVE / APPROACH / CHECK / RETREAT; the sub-operations are in
// planner_ops.cpp.
#include "ajar/planner/planner.hpp"

#include <algorithm>
#include <cmath>

namespace ajar::planner {

Planner::Planner(PlannerSettings settings, std::unique_ptr<PatternSource> patterns)
    : s_(std::move(settings)),
      patterns_(patterns ? std::move(patterns) : std::make_unique<BuiltinPatterns>()),
      pull_(s_) {}

bool Planner::running() const {
  return status_.phase != Phase::kIdle && status_.phase != Phase::kDone &&
         status_.phase != Phase::kFailed;
}

void Planner::start(const Goal& g, double now) {
  goal_ = g;
  has_goal_ = true;
  max_attempts_ = g.max_attempts > 0 ? g.max_attempts : s_.max_attempts;
  status_ = Status{};
  status_.task_id = g.task_id;
  status_.attempt = 1;
  variants_.clear();
  variant_index_ = 0;
  op_index_ = 0;
  home_valid_ = false;
  hold_ = false;
  approach_count_ = 0;
  need_fresh_observation_ = false;
  motion_seen_ = false;
  enter(Phase::kPerceive, now, "perceive", "new task");
}

void Planner::enter(Phase p, double now, const std::string& sub_op, const std::string& reason) {
  status_.phase = p;
  status_.sub_operation = sub_op;
  status_.reason = reason;
  phase_start_ = now;
  stage_ = 0;
  stage_start_ = now;
}

void Planner::end_task(Phase p, const std::string& outcome, const std::string& reason) {
  status_.phase = p;
  status_.outcome = outcome;
  status_.reason = reason;
  status_.sub_operation = "";
  status_.progress = p == Phase::kDone ? 1.0 : status_.progress;
  status_.grasped = status_.grasped && s_.keep_holding_after_success && p == Phase::kDone;
  out_.finished = true;
}

void Planner::set_gripper(GripperCmd::Mode mode, double width, double force) {
  GripperCmd c;
  c.mode = mode;
  c.width = width;
  c.max_force = force;
  out_.gripper = c;
}

double Planner::force_norm(const Inputs& in) const {
  return in.wrench ? in.wrench->force_W.norm() : 0.0;
}

bool Planner::door_moved(const Inputs& in) const {
  if (motion_seen_) return true;
  return in.motion && in.motion->reference_valid && in.motion->moved_points >= s_.motion_points;
}

void Planner::start_retreat(double now, After after, const std::string& outcome,
                            const std::string& reason) {
  after_ = after;
  after_outcome_ = outcome;
  after_reason_ = reason;
  status_.grasped = false;
  enter(Phase::kRetreat, now, "release", reason);
}

void Planner::mistake(double now, const std::string& reason, bool next_variant) {
  if (status_.attempt >= max_attempts_) {
    start_retreat(now, After::kFail, "mistakes", reason + "; no attempts left");
    return;
  }
  status_.attempt += 1;
  if (next_variant && variant_index_ + 1 < variants_.size()) {
    start_retreat(now, After::kNextVariant, "", reason);
  } else {
    start_retreat(now, After::kRetry, "", reason);
  }
}

void Planner::handle_events(const Inputs& in, double now) {
  for (EventKind e : in.events) {
    if (!running()) return;
    const Phase p = status_.phase;
    const bool acting = p == Phase::kGrasp || p == Phase::kOperateHandle || p == Phase::kOpen ||
                        p == Phase::kCheck;
    switch (e) {
      case EventKind::kSlip:
        // Procedure 2: open the gripper, back to the initial position, redo the task.
        if (acting) mistake(now, "monitor: SLIP", false);
        break;
      case EventKind::kWrongDirection:
        if (acting) mistake(now, "monitor: WRONG_DIRECTION", true);
        break;
      case EventKind::kLocked:
        start_retreat(now, After::kFail, "locked", "monitor: LOCKED");
        break;
      case EventKind::kBlocked:
        start_retreat(now, After::kFail, "blocked", "monitor: BLOCKED");
        break;
      case EventKind::kSensorLost:
      case EventKind::kComponentLost:
        // Without the sensors or the arm nothing is safe to do but to hold compliantly.
        hold_ = true;
        end_task(Phase::kFailed, e == EventKind::kSensorLost ? "sensor_lost" : "component_lost",
                 std::string("monitor: ") + to_string(e));
        break;
      default:
        break;
    }
  }
}

Outputs Planner::step(const Inputs& in, double now, double period) {
  out_ = Outputs{};
  const double dt = period > 0.0 ? period : s_.loop_period;
  if (in.goal) start(*in.goal, now);
  if (in.cancel && running()) {
    hold_ = true;
    end_task(Phase::kFailed, "cancelled", "cancelled");
  }
  if (running() && !ep_valid_ && in.gripper) {
    // Never a jump: the first equilibrium point is where the arm already is.
    ep_ = in.gripper->X_WG;
    ep_valid_ = true;
  }
  if (running() && !home_valid_ && in.gripper) {
    X_home_ = in.gripper->X_WG;
    home_valid_ = true;
  }
  status_.max_force = std::max(status_.max_force, force_norm(in));
  handle_events(in, now);
  if (running() && now - phase_start_ > s_.phase_timeout && status_.phase != Phase::kRetreat) {
    start_retreat(now, After::kFail, "timeout",
                  std::string(to_string(status_.phase)) + " took longer than phase_timeout");
  }
  switch (status_.phase) {
    case Phase::kPerceive: do_perceive(in, now); break;
    case Phase::kApproach: do_approach(in, now, dt); break;
    case Phase::kGrasp:
    case Phase::kOperateHandle:
    case Phase::kOpen: do_op(in, now, dt); break;
    case Phase::kCheck: do_check(in, now); break;
    case Phase::kRetreat: do_retreat(in, now, dt); break;
    default: break;
  }
  out_.ep_active = ep_valid_ && has_goal_;
  out_.ep_hold = hold_;
  out_.X_WG_eq = ep_;
  out_.stiffness_scale = s_.stiffness_scale;
  status_.variant = variants_.empty() ? "" : variant().name;
  status_.variants_total = static_cast<uint32_t>(variants_.size());
  out_.status = status_;
  return out_;
}

void Planner::do_perceive(const Inputs& in, double now) {
  status_.progress = 0.05;
  if (!in.gripper) {
    if (now - phase_start_ > s_.perceive_timeout)
      end_task(Phase::kFailed, "no_arm", "no arm/gripper_pose within perceive_timeout");
    return;
  }
  const bool ours = in.observation &&
                    (in.observation->task_id.empty() || goal_.task_id.empty() ||
                     in.observation->task_id == goal_.task_id);
  const bool fresh = ours && (!need_fresh_observation_ || in.observation->stamp > last_observation_stamp_);
  if (!ours || !fresh || !in.observation->found) {
    if (now - phase_start_ > s_.perceive_timeout) {
      const std::string why = ours && !in.observation->found ? in.observation->reason
                                                             : "no door/observation for this task";
      end_task(Phase::kFailed, "not_found", "perception: " + why);
    }
    return;
  }
  door_ = *in.observation;
  door_.normal_W.normalize();
  last_observation_stamp_ = door_.stamp;
  need_fresh_observation_ = false;
  if (variants_.empty()) {
    variants_ = patterns_->variants(door_.type, goal_.direction, door_);
    variant_index_ = 0;
    if (variants_.empty()) {
      end_task(Phase::kFailed, "no_pattern", std::string("no door-opening pattern for handle type ") +
                                                 to_string(door_.type));
      return;
    }
  }
  // Seed 001 V: approach with the base until the handle is in the arm's workspace.
  const double dist = (door_.grasp_point_W - shoulder_W()).norm();
  if (dist > s_.reach) {
    if (approach_count_ >= 2) {
      end_task(Phase::kFailed, "out_of_reach", "handle still out of reach after approaching");
      return;
    }
    ++approach_count_;
    // Drive straight at the handle, open loop on the commanded speed, until the handle would sit
    // 0.1 m inside the reach; then look again.
    Eigen::Vector3d d = door_.grasp_point_W - shoulder_W();
    d.z() = 0.0;
    approach_dir_ = d.norm() > 1e-6 ? Eigen::Vector3d(d / d.norm()) : Eigen::Vector3d::Zero();
    approach_duration_ = (dist - (s_.reach - 0.1)) / s_.base_speed;
    enter(Phase::kApproach, now, "approach", "handle out of reach");
    return;
  }
  op_index_ = 0;
  motion_seen_ = false;
  begin_op(now, "attempt " + std::to_string(status_.attempt) + " with " + variant().name);
}

void Planner::do_approach(const Inputs& in, double now, double dt) {
  status_.progress = 0.1;
  // The direction and duration were set on entering the phase (the observation is in W, the frame
  // the arm reports in). The base drives without turning, so B keeps W's axes and the commanded
  // velocity is in W. The base displacement is dead-reckoned from the commands (the shoulder moves
  // with it) and the equilibrium point and the home pose ride along, so the arm keeps its pose on
  // the base instead of reaching back (seen: the way home after a hook, 0.7 m behind, caught the
  // lever and pulled the door 16 degrees open).
  BaseCmd c;
  if (now - phase_start_ < approach_duration_ && approach_dir_.norm() > 0.5) {
    c.vx = s_.base_speed * approach_dir_.x();
    c.vy = s_.base_speed * approach_dir_.y();
    out_.base = c;
    const Eigen::Vector3d step = s_.base_speed * dt * approach_dir_;
    base_offset_W_ += step;
    ep_.translation() += step;
    X_home_.translation() += step;  // home is a pose on the base: else the way home reaches back
    return;
  }
  out_.base = c;  // stop
  need_fresh_observation_ = true;
  enter(Phase::kPerceive, now, "perceive", "approached");
}

void Planner::begin_op(double now, const std::string& reason) {
  const SubOp op = variant().ops[op_index_];
  Phase p = Phase::kGrasp;
  if (op == SubOp::kTwist || op == SubOp::kRotateLever || op == SubOp::kRotateKnob) p = Phase::kOperateHandle;
  if (op == SubOp::kPull || op == SubOp::kPush) p = Phase::kOpen;
  enter(p, now, to_string(op), reason);
  op_start_ = now;
  last_tick_ = now;
  first_call_ = true;
  force_limited_ = false;
  open_success_ = false;
  limit_since_ = -1.0;
  turned_ = 0.0;
  status_.angle = 0.0;
  status_.travel = 0.0;
}

void Planner::do_op(const Inputs& in, double now, double dt) {
  if (!in.gripper) return;  // hold the last equilibrium point until the arm reports again
  OpResult r = OpResult::kRunning;
  switch (variant().ops[op_index_]) {
    case SubOp::kGrasp: r = op_grasp(in, now, dt); break;
    case SubOp::kHook: r = op_hook(in, now, dt); break;
    case SubOp::kTwist: r = op_twist(in, now, dt); break;
    case SubOp::kRotateLever: r = op_rotate(in, now, dt, false); break;
    case SubOp::kRotateKnob: r = op_rotate(in, now, dt, true); break;
    case SubOp::kPull: r = op_pull(in, now, dt); break;
    case SubOp::kPush: r = op_push(in, now, dt); break;
  }
  first_call_ = false;
  if (!running() || status_.phase == Phase::kRetreat) return;
  if (r == OpResult::kMistake) {
    mistake(now, status_.reason, false);
    return;
  }
  if (r != OpResult::kDone) return;
  if (op_index_ + 1 < variant().ops.size()) {
    ++op_index_;
    begin_op(now, status_.reason);  // the transition keeps why the last step ended
  } else {
    enter(Phase::kCheck, now, "check", status_.reason);
  }
}

void Planner::do_check(const Inputs& in, double now) {
  status_.progress = 0.95;
  // Give door/motion a moment to report the last scan.
  if (now - phase_start_ < 0.3) return;
  const bool moved = door_moved(in) || (open_travel_ >= s_.check_travel && travel_proves_motion_);
  if (open_success_ && moved) {
    patterns_->record(door_.type, variant(), true);
    if (s_.keep_holding_after_success) {
      end_task(Phase::kDone, "success", "opened with " + variant().name);
    } else {
      start_retreat(now, After::kDone, "success", "opened with " + variant().name);
    }
    return;
  }
  if (moved && variant().direction == Direction::kPush && open_travel_ < s_.check_travel) {
    // The door moved, but the pushing gripper did not go with it: the push worked the latch and
    // the door swung the other way (seen on the default pull door: unlatched by the push's twist,
    // it came 9 degrees towards the robot once released). Pull next, if the pattern has a pull.
    for (size_t i = variant_index_ + 1; i < variants_.size(); ++i) {
      if (variants_[i].direction != Direction::kPull) continue;
      patterns_->record(door_.type, variant(), false);
      variant_index_ = i - 1;  // the retreat's kNextVariant moves to i
      start_retreat(now, After::kNextVariant, "",
                    "the door moved, but not with the push (the gripper advanced " +
                        std::to_string(static_cast<int>(open_travel_ * 1000.0)) + " mm): pulling next");
      return;
    }
  }
  if (moved) {
    // The door moved but did not reach the goal: an obstacle or a stop (seed 001's blocked door).
    patterns_->record(door_.type, variant(), true);
    start_retreat(now, After::kFail, "partial", "the door moved but stopped before the goal");
    return;
  }
  patterns_->record(door_.type, variant(), false);
  if (variant_index_ + 1 < variants_.size()) {
    start_retreat(now, After::kNextVariant, "", variant().name + " did not move the door");
  } else {
    start_retreat(now, After::kFail, "locked", "no variant moved the door (tried " +
                                                   std::to_string(variants_.size()) + ")");
  }
}

void Planner::do_retreat(const Inputs& in, double now, double dt) {
  if (!in.gripper) return;
  switch (stage_) {
    case 0:
      // Unload first: the equilibrium point goes to where the gripper is, so releasing a handle
      // pressed at 45 N does not make the arm jump.
      ep_ = in.gripper->X_WG;
      set_gripper(GripperCmd::kPosition, s_.open_width, s_.grip_force);
      stage_ = 1;
      stage_start_ = now;
      break;
    case 1:
      if (now - stage_start_ >= 0.5) {
        op_ep0_ = ep_;
        // Out of a grasp: back along the gripper's own approach axis (measured), which follows
        // the handle as the door turns; along the closed door's normal the open fingers drag the
        // handle of a door pulled open (seen: 242 N at 33 degrees). After a hook or a push:
        // straight away from the door (its normal points to the robot) so the way home never
        // sweeps through the handle.
        const auto& ops = variant().ops;
        const bool grasped = std::find(ops.begin(), ops.end(), SubOp::kGrasp) != ops.end();
        const Eigen::Vector3d away = grasped || !door_.found
                                         ? Eigen::Vector3d(-in.gripper->X_WG.linear().col(2))
                                         : Eigen::Vector3d(door_.normal_W);
        op_ep0_.translation() += s_.retreat_distance * away;
        stage_ = 2;
        status_.sub_operation = "back_off";
      }
      break;
    case 2:
      if (step_towards(ep_, op_ep0_, s_.fine_speed * 2.0, s_.coarse_angular_speed, dt)) {
        stage_ = 3;
        status_.sub_operation = "initial_pose";
        // A task that ends on a door it moved stays here, released and backed off: the way home
        // may cross the door left open (seen: 109 N on a door a pull left at 31 degrees). A door
        // that never moved leaves the way home clear.
        if (after_ == After::kDone || (after_ == After::kFail && motion_seen_)) {
          end_task(after_ == After::kDone ? Phase::kDone : Phase::kFailed, after_outcome_,
                   after_reason_);
          return;
        }
      }
      break;
    case 3:
      // Home before the next variant, a retry or the end of a task that did not move the door.
      // A bump on the way (the handle, the door edge): stop there and step away from the door
      // before going on, rather than press through it; a task that ends anyway ends there.
      if (force_norm(in) > s_.force_limit - s_.force_stop_margin) {
        ep_ = in.gripper->X_WG;
        if (door_.found) ep_.translation() += s_.back_off * door_.normal_W;
        if (after_ == After::kFail) {
          end_task(Phase::kFailed, after_outcome_, after_reason_ + "; stopped short of the initial pose (bump)");
          return;
        }
        break;
      }
      if (step_towards(ep_, X_home_, s_.coarse_speed, s_.coarse_angular_speed, dt)) {
        if (after_ == After::kFail) {
          end_task(Phase::kFailed, after_outcome_, after_reason_);
          return;
        }
        if (after_ == After::kNextVariant) ++variant_index_;
        motion_seen_ = false;
        enter(Phase::kPerceive, now, "perceive", after_reason_);
        return;
      }
      break;
  }
}

}  // namespace ajar::planner
