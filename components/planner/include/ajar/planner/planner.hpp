// The door-opening behaviour (issue 7, planner): a state machine stepped by the node at the
// equilibrium point rate, without DDS or clocks (time comes in as `now`, `period` [s]).
//
//   IDLE -> PERCEIVE -> [APPROACH -> PERCEIVE] -> GRASP -> OPERATE_HANDLE -> OPEN -> CHECK
//        -> DONE | RETREAT -> PERCEIVE (next variant or retry) | FAILED
//
// The sub-operations of one attempt come from the door-opening pattern of the handle type
// (pattern.hpp), each a type of its own with named stages (ops/*.hpp): grasp (seed 000 VI with
// seed 002 Procedure 1) or hook contact (seed 001 VI-B); lever twist with the bang-bang push
// (seed 001 VI-C) or grasped rotation about the lever / knob axis (seed 002 II-B.3); pull
// (seed 000 VII) or push (seed 001 VI-D); and the retreat. The planner holds the one acting in
// a std::variant and keeps only what crosses operations: the equilibrium point, the home pose,
// the observation, the variants and what the attempt proved (AttemptEvidence).
// CHECK asks whether the door moved (door/motion, or the gripper's own travel); if not, the next
// variant (other tip, turning sense or direction) is tried; when none is left the task fails as
// locked. Monitor events (task/event): SLIP and WRONG_DIRECTION are mistakes -> open the gripper,
// retreat to the initial pose and retry (a bounded number of attempts); LOCKED, BLOCKED,
// SENSOR_LOST and COMPONENT_LOST end the task.
// Not thread-safe: the node serialises calls.
#pragma once

#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "ajar/planner/ops/grasp.hpp"
#include "ajar/planner/ops/hook.hpp"
#include "ajar/planner/ops/op_context.hpp"
#include "ajar/planner/ops/pull.hpp"
#include "ajar/planner/ops/push.hpp"
#include "ajar/planner/ops/retreat.hpp"
#include "ajar/planner/ops/rotate.hpp"
#include "ajar/planner/ops/twist.hpp"
#include "ajar/planner/pattern.hpp"
#include "ajar/planner/settings.hpp"
#include "ajar/planner/types.hpp"

namespace ajar::planner {

class Planner {
 public:
  explicit Planner(PlannerSettings settings, std::unique_ptr<PatternSource> patterns = nullptr);

  Outputs step(const Inputs& in, double now, double period);

  const Status& status() const { return status_; }
  Phase phase() const { return status_.phase; }
  const PlannerSettings& settings() const { return s_; }
  PatternSource& patterns() { return *patterns_; }
  void set_patterns(std::unique_ptr<PatternSource> p) { patterns_ = std::move(p); }
  const std::vector<Variant>& variants() const { return variants_; }
  const DoorView& door() const { return door_; }  // the observation the task goes on with
  const Pose& equilibrium() const { return ep_; }
  bool running() const { return task::active(status_.phase); }

 private:
  // What follows a retreat.
  enum class After { kNextVariant, kRetry, kFail, kDone };
  // The operation acting now: one of the variant's sub-operations, or the retreat.
  using ActiveOp = std::variant<std::monostate, GraspOp, HookOp, TwistOp, RotateOp, PullOp, PushOp, RetreatOp>;

  void start(const Goal& g, double now);
  void enter(Phase p, double now, const std::string& sub_op, const std::string& reason);
  void begin_op(double now, const std::string& reason);
  void end_task(Phase p, task::Outcome outcome, const std::string& reason);
  void start_retreat(double now, After after, task::Outcome outcome, const std::string& reason);
  void mistake(double now, const std::string& reason, bool next_variant);
  void handle_events(const Inputs& in, double now);

  void do_perceive(const Inputs& in, double now);
  void do_approach(double now, double dt);
  void do_op(const Inputs& in, double now, double dt);
  void do_check(const Inputs& in, double now);
  void do_retreat(const Inputs& in, double now, double dt);

  OpContext context(const Inputs& in, double now, double dt);
  const Variant& variant() const { return variants_.empty() ? no_variant_ : variants_[variant_index_]; }
  Eigen::Vector3d shoulder_W() const { return s_.shoulder_W + base_offset_W_; }

  PlannerSettings s_;
  std::unique_ptr<PatternSource> patterns_;

  // The task.
  Goal goal_;
  bool has_goal_ = false;
  uint32_t max_attempts_ = 3;
  Status status_;
  Outputs out_;  // being built by the current step
  double phase_start_ = 0.0;  // [s]

  // The arm: the equilibrium point, and the pose the task started from (home), both in W.
  Pose ep_ = Pose::Identity();
  bool ep_valid_ = false;
  bool hold_ = false;
  Pose X_home_ = Pose::Identity();
  bool home_valid_ = false;

  // What perception saw, and the variants of the handle's pattern.
  DoorView door_;
  // Which observation PERCEIVE takes: any; only one stamped after last_observation_stamp_
  // (after a base approach); or such a fresh one, else after retry_observation_wait the last
  // one (back home for a retry).
  enum class Look { kAny, kFresh, kFreshOrLast };
  Look look_ = Look::kAny;
  double last_observation_stamp_ = -1.0;  // [s]
  std::vector<Variant> variants_;
  std::size_t variant_index_ = 0;
  int mistakes_on_variant_ = 0;  // mistakes (SLIP, a slipped twist, ...) on the current variant
  // Sides a grasped turn was refused on (the handle does not turn that way): the variants that
  // turn it so are skipped.
  std::vector<task::Side> refused_sides_;
  // Variants whose pull or push left the door where it was (refused by the probe, or checked
  // without motion): with a lever's only turning sense both ways, the door is locked.
  std::vector<task::VariantId> unmoved_;
  bool lever_locked() const;
  std::string lever_locked_reason() const;
  bool refused(const Variant& v) const;
  bool side_refused(task::Side side) const;  // a turn of this sense was refused in this task
  // The first variant after index i that is not refused; variants_.size() when none is left.
  std::size_t next_variant_after(std::size_t i) const;
  void turn_refused(double now, const std::string& reason);
  // After a grasped pull or push the door refused: the next variant that is the same but for the
  // direction takes over in place, the handle still held and turned. False when there is none.
  bool switch_direction_in_place(double now);
  // After a lever's refused turn: the next variant of the same direction from its grasp on, still
  // holding the handle; false when there is none (the planner then lets go as for a mistake).
  bool turn_again_in_place(double now, const std::string& reason);
  const Variant no_variant_{};  // variant() before the pattern is known

  // Base approach (seed 001 V): displacement dead-reckoned from the commanded base velocity, in W
  // (the base does not turn), kept across tasks since W is the base frame at start.
  int approaches_ = 0;
  bool looked_back_ = false;  // the base backed away once this task to see the handle
  Eigen::Vector3d base_offset_W_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d approach_dir_W_ = Eigen::Vector3d::Zero();
  double approach_duration_ = 0.0;  // [s]
  bool base_commanded_ = false;     // the last step sent the base a non-zero velocity

  // The attempt: which of the variant's operations acts, and what they proved so far.
  std::size_t op_index_ = 0;
  ActiveOp op_;
  AttemptEvidence evidence_;

  // What the retreat leads to.
  After after_ = After::kRetry;
  task::Outcome after_outcome_ = task::Outcome::kNone;
  std::string after_reason_;
};

}  // namespace ajar::planner
