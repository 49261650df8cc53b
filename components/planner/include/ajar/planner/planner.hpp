// The door-opening behaviour (issue 7, planner): a state machine stepped by the node at the
// equilibrium point rate, without DDS or clocks (time comes in as `now`, `period` [s]).
//
//   IDLE -> PERCEIVE -> [APPROACH -> PERCEIVE] -> GRASP -> OPERATE_HANDLE -> OPEN -> CHECK
//        -> DONE | RETREAT -> PERCEIVE (next variant or retry) | FAILED
//
// The sub-operations of one attempt come from the door-opening pattern of the handle type
// (pattern.hpp): grasp (seed 000 VI with seed 002 Procedure 1) or hook contact (seed 001 VI-B);
// lever twist with the bang-bang push (seed 001 VI-C) or grasped rotation about the lever / knob
// axis (seed 002 II-B.3); pull (seed 000 VII) or push (seed 001 VI-D). CHECK asks whether the
// door moved (door/motion, or the gripper's own travel); if not, the next variant (other tip,
// turning sense or direction) is tried; when none is left the task fails as locked.
// Monitor events (task/event): SLIP and WRONG_DIRECTION are mistakes -> open the gripper,
// retreat to the initial pose and retry (a bounded number of attempts); LOCKED, BLOCKED,
// SENSOR_LOST and COMPONENT_LOST end the task.
// Not thread-safe: the node serialises calls.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "ajar/planner/controllers.hpp"
#include "ajar/planner/door_path.hpp"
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
  const Pose& equilibrium() const { return ep_; }
  bool running() const;

 private:
  enum class OpResult { kRunning, kDone, kMistake };
  enum class After { kNextVariant, kRetry, kFail, kDone };

  void start(const Goal& g, double now);
  void enter(Phase p, double now, const std::string& sub_op, const std::string& reason);
  void begin_op(double now, const std::string& reason);
  void end_task(Phase p, const std::string& outcome, const std::string& reason);
  void start_retreat(double now, After after, const std::string& outcome, const std::string& reason);
  void handle_events(const Inputs& in, double now);

  void do_perceive(const Inputs& in, double now);
  void do_approach(const Inputs& in, double now, double dt);
  void do_op(const Inputs& in, double now, double dt);
  void do_check(const Inputs& in, double now);
  void do_retreat(const Inputs& in, double now, double dt);

  OpResult op_grasp(const Inputs& in, double now, double dt);
  OpResult op_hook(const Inputs& in, double now, double dt);
  OpResult op_twist(const Inputs& in, double now, double dt);
  OpResult op_rotate(const Inputs& in, double now, double dt, bool knob);
  OpResult op_pull(const Inputs& in, double now, double dt);
  OpResult op_push(const Inputs& in, double now, double dt);

  void set_gripper(GripperCmd::Mode mode, double width, double force);
  bool door_moved(const Inputs& in) const;
  double force_norm(const Inputs& in) const;
  Eigen::Vector3d up() const { return Eigen::Vector3d::UnitZ(); }
  const Variant& variant() const { return variants_[variant_index_]; }
  void mistake(double now, const std::string& reason, bool next_variant);

  PlannerSettings s_;
  std::unique_ptr<PatternSource> patterns_;
  PullController pull_;

  Goal goal_;
  bool has_goal_ = false;
  Status status_;
  Outputs out_;  // being built by the current step
  Pose ep_ = Pose::Identity();
  bool ep_valid_ = false;
  bool hold_ = false;
  Pose X_home_ = Pose::Identity();
  bool home_valid_ = false;
  DoorView door_;
  double observation_stamp_seen_ = -1.0;
  std::vector<Variant> variants_;
  std::size_t variant_index_ = 0;
  std::size_t op_index_ = 0;
  uint32_t max_attempts_ = 3;
  double phase_start_ = 0.0;
  int approach_count_ = 0;
  // Base approach (seed 001 V): displacement dead-reckoned from the commanded base velocity, in W
  // (the base does not turn), kept across tasks since W is the base frame at start.
  Eigen::Vector3d base_offset_W_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d approach_dir_ = Eigen::Vector3d::Zero();
  double approach_duration_ = 0.0;
  Eigen::Vector3d shoulder_W() const { return s_.shoulder_W + base_offset_W_; }
  bool need_fresh_observation_ = false;
  double last_observation_stamp_ = -1.0;

  // Per sub-operation state.
  int stage_ = 0;
  double stage_start_ = 0.0;
  double op_start_ = 0.0;
  bool first_call_ = false;  // the next op call is its first
  double last_tick_ = 0.0;   // twist / Procedure 1 step timer
  Pose op_ep0_ = Pose::Identity();
  Pose op_X0_ = Pose::Identity();  // measured at the start
  Eigen::Vector3d contact_p_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d line_dir_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d pivot_ = Eigen::Vector3d::Zero();
  double turn_sign_ = 1.0;
  double turned_ = 0.0;
  double width_cmd_ = 0.0;
  double limit_since_ = -1.0;
  bool force_limited_ = false;  // the last open/operate step stopped on a force limit
  bool open_success_ = false;   // pull / push reached its goal
  bool travel_proves_motion_ = true;  // the last push or pull's gripper travel counts as door motion
  bool motion_seen_ = false;    // door/motion or travel proved motion during this variant
  double open_travel_ = 0.0;
  Eigen::Vector3d progress_p_ = Eigen::Vector3d::Zero();  // pull: where the gripper last advanced
  double progress_t_ = 0.0;                               // and when
  DoorPath door_path_;                                    // pull: the handle's path (door angle)

  // Retreat.
  After after_ = After::kRetry;
  std::string after_outcome_, after_reason_;
};

}  // namespace ajar::planner
