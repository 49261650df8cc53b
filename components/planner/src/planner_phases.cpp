// PERCEIVE, APPROACH (seed 001 V) and CHECK: the phases between the operations of an attempt.
#include <string>

#include "ajar/planner/planner.hpp"

namespace ajar::planner {

using task::Outcome;

void Planner::do_perceive(const Inputs& in, double now) {
  status_.progress = 0.05;
  if (!in.gripper) {
    if (now - phase_start_ > s_.perceive_timeout)
      end_task(Phase::kFailed, Outcome::kNoArm, "no arm/gripper_pose within perceive_timeout");
    return;
  }
  const bool ours = in.observation &&
                    (in.observation->task_id.empty() || goal_.task_id.empty() ||
                     in.observation->task_id == goal_.task_id);
  const bool fresh = ours && (look_ == Look::kAny || in.observation->stamp > last_observation_stamp_);
  if (!ours || !fresh || !in.observation->found) {
    // A retry goes on with what the last attempt started from when no fresh observation of the
    // handle comes (a source that answers once per goal; a door the last attempt left ajar).
    const bool reuse = look_ == Look::kFreshOrLast && door_.found && now - phase_start_ > s_.retry_observation_wait;
    if (!reuse) {
      // Perception answers, and does not find the handle: the robot's own arm may hide it, or it
      // is at the edge of the view. Back away once and look again (planner.proto, look_back_*).
      if (ours && !in.observation->found && !s_.fixed_base && !looked_back_ && s_.look_back_distance > 0.0 &&
          now - phase_start_ > s_.look_back_after) {
        Eigen::Vector3d away = shoulder_W() - goal_.designated_point_W;
        away.z() = 0.0;
        if (away.norm() > 1e-6) {
          looked_back_ = true;
          approach_dir_W_ = away / away.norm();
          approach_duration_ = s_.look_back_distance / s_.base_speed;
          enter(Phase::kApproach, now, "look back", "handle not found: " + in.observation->reason);
          return;
        }
      }
      if (now - phase_start_ > s_.perceive_timeout) {
        const std::string why = ours && !in.observation->found ? in.observation->reason
                                                               : "no door/observation for this task";
        end_task(Phase::kFailed, Outcome::kNotFound, "perception: " + why);
      }
      return;
    }
  } else if (!variants_.empty() && in.observation->type != door_.type) {
    // The variants were made for the handle type first seen; a later look that names another
    // (the hand, or the arm coming home, on the handle: a lever read as a bar grasped in its
    // middle or as a knob in 1 of 4 looks) would hand the operations geometry of another
    // handle. The task goes on with the last observation of its own type.
    last_observation_stamp_ = in.observation->stamp;
  } else {
    door_ = *in.observation;
    door_.normal_W.normalize();
    last_observation_stamp_ = door_.stamp;
  }
  look_ = Look::kAny;
  if (variants_.empty()) {
    variants_ = patterns_->variants(door_.type, goal_.direction, door_);
    variant_index_ = 0;
    if (variants_.empty()) {
      end_task(Phase::kFailed, Outcome::kNoPattern,
               std::string("no door-opening pattern for handle type ") + to_string(door_.type));
      return;
    }
  }
  // Seed 001 V: approach with the base until the handle is in the arm's workspace.
  const double dist = (door_.grasp_point_W - shoulder_W()).norm();
  if (dist > s_.reach) {
    if (s_.fixed_base) {
      end_task(Phase::kFailed, Outcome::kOutOfReach,
               "handle " + std::to_string(dist) + " m from the shoulder, beyond the reach of " +
                   std::to_string(s_.reach) + " m, and the base is fixed (planner.fixed_base)");
      return;
    }
    if (approaches_ >= static_cast<int>(s_.max_approaches)) {
      end_task(Phase::kFailed, Outcome::kOutOfReach, "handle still out of reach after approaching");
      return;
    }
    ++approaches_;
    // Drive straight at the handle, open loop on the commanded speed, until the handle would sit
    // approach_margin inside the reach; then look again.
    Eigen::Vector3d d = door_.grasp_point_W - shoulder_W();
    d.z() = 0.0;
    approach_dir_W_ = d.norm() > 1e-6 ? Eigen::Vector3d(d / d.norm()) : Eigen::Vector3d::Zero();
    approach_duration_ = (dist - (s_.reach - s_.approach_margin)) / s_.base_speed;
    enter(Phase::kApproach, now, "approach", "handle out of reach");
    return;
  }
  op_index_ = 0;
  evidence_.door_motion_seen = false;
  begin_op(now, "attempt " + std::to_string(status_.attempt) + " with " + variant().name());
}

void Planner::do_approach(double now, double dt) {
  status_.progress = 0.1;
  // The direction and duration were set on entering the phase (the observation is in W, the frame
  // the arm reports in). The base drives without turning, so B keeps W's axes and the commanded
  // velocity is in W. The base displacement is dead-reckoned from the commands (the shoulder moves
  // with it) and the equilibrium point and the home pose ride along, so the arm keeps its pose on
  // the base instead of reaching back (seen: the way home after a hook, 0.7 m behind, caught the
  // lever and pulled the door 16 degrees open).
  BaseCmd c;
  if (now - phase_start_ < approach_duration_ && approach_dir_W_.norm() > 0.5) {
    c.vx = s_.base_speed * approach_dir_W_.x();
    c.vy = s_.base_speed * approach_dir_W_.y();
    out_.base = c;
    const Eigen::Vector3d step = s_.base_speed * dt * approach_dir_W_;
    base_offset_W_ += step;
    ep_.translation() += step;
    X_home_.translation() += step;  // home is a pose on the base: else the way home reaches back
    return;
  }
  out_.base = c;  // stop
  look_ = Look::kFresh;
  enter(Phase::kPerceive, now, "perceive", "approached");
}

void Planner::do_check(const Inputs& in, double now) {
  status_.progress = 0.95;
  // Give door/motion a moment to report the last scan.
  if (now - phase_start_ < s_.check_wait) return;
  const AttemptEvidence& e = evidence_;
  // A held handle goes where the door goes: its travel is the evidence, not the scan, which also
  // counts the gripper and the arm where they stand in its plane (seen: a locked lever door
  // "moved" by door/motion after a grasped pull of 3 mm, and the task ended PARTIAL).
  const bool moved = status_.grasped ? e.open_travel >= s_.check_travel
                                     : door_moved(in, e, s_) || (e.open_travel >= s_.check_travel && e.travel_proves_motion);
  const std::string name = variant().name();
  if (e.goal_reached && moved) {
    patterns_->record(door_.type, variant(), true);
    if (s_.keep_holding_after_success) {
      end_task(Phase::kDone, Outcome::kSuccess, "opened with " + name);
    } else {
      start_retreat(now, After::kDone, Outcome::kSuccess, "opened with " + name);
    }
    return;
  }
  if (moved && variant().direction == Direction::kPush && e.open_travel < s_.check_travel) {
    // The door moved, but the pushing gripper did not go with it: the push worked the latch and
    // the door swung the other way (seen on the default pull door: unlatched by the push's twist,
    // it came 9 degrees towards the robot once released). Pull next, if the pattern has a pull.
    for (size_t i = next_variant_after(variant_index_); i < variants_.size(); i = next_variant_after(i)) {
      if (variants_[i].direction != Direction::kPull) continue;
      patterns_->record(door_.type, variant(), false);
      variant_index_ = i - 1;  // the retreat's kNextVariant moves to i
      start_retreat(now, After::kNextVariant, Outcome::kNone,
                    "the door moved, but not with the push (the gripper advanced " +
                        std::to_string(static_cast<int>(e.open_travel * 1000.0)) + " mm): pulling next");
      return;
    }
  }
  if (moved) {
    // The door moved but did not reach the goal: an obstacle or a stop (seed 001's blocked door).
    patterns_->record(door_.type, variant(), true);
    start_retreat(now, After::kFail, Outcome::kPartial, "the door moved but stopped before the goal");
    return;
  }
  patterns_->record(door_.type, variant(), false);
  unmoved_.push_back(variant().id());
  if (lever_locked()) {
    start_retreat(now, After::kFail, Outcome::kLocked, name + " did not move the door; " + lever_locked_reason());
    return;
  }
  if (next_variant_after(variant_index_) < variants_.size()) {
    start_retreat(now, After::kNextVariant, Outcome::kNone, name + " did not move the door");
  } else {
    start_retreat(now, After::kFail, Outcome::kLocked,
                  "no variant moved the door (tried " + std::to_string(variants_.size()) + ")");
  }
}

}  // namespace ajar::planner
