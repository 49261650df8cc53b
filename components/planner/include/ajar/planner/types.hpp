// Plain inputs and outputs of the planner core (no DDS): the node converts the IDL samples into
// these and back. All poses and vectors are in the world frame W (robot base at start: floor,
// x forward, y left, z up) unless a name says otherwise; SI units.
//
// Gripper frame G (TCP): z = approach direction (out of the gripper), fingers close along y
// (finger A on +y, finger B on -y), x = y cross z.
// Wrench convention (contract of components/ft_sensor): the force and torque the environment
// applies to the gripper through the sensor; torque about the sensor origin S, which sits
// `ft_to_tcp` metres behind the TCP along -z_G.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "ajar/task/vocabulary.hpp"

namespace ajar::planner {

using Pose = Eigen::Isometry3d;

// The words shared with the monitor (phases, sub-operations, directions, sides, outcomes, event
// kinds) are ajar/task/vocabulary.hpp's.
using task::Direction;
using task::EventKind;
using task::ObjectKind;
using task::Phase;

enum class Strategy { kFused, kFtOnly, kTactileOnly };
enum class HandleType { kLever, kKnob, kPull, kBar, kUnknown };

// Parses "fused"/"ft_only"/"tactile_only" (empty -> fallback); false on anything else.
bool parse_strategy(const std::string& s, Strategy fallback, Strategy& out);
bool parse_direction(const std::string& s, Direction& out);  // "", "auto", "push", "pull"
HandleType parse_handle_type(const std::string& s);
const char* to_string(Strategy s);
const char* to_string(HandleType t);

struct Goal {
  std::string task_id;
  Eigen::Vector3d designated_point_W = Eigen::Vector3d::Zero();
  Strategy strategy = Strategy::kFused;
  Direction direction = Direction::kAuto;
  uint32_t max_attempts = 0;  // 0 = the planner's parameter
};

// door/observation, reduced to what the planner uses.
struct DoorView {
  std::string task_id;
  double stamp = 0.0;  // [s] header stamp: a later one is a fresh observation
  bool found = false;
  std::string reason;
  Eigen::Vector3d normal_W = -Eigen::Vector3d::UnitX();  // unit, from the door towards the robot
  int hinge_side = 0;                                     // 0 unknown, 1 left, 2 right
  Pose X_WH = Pose::Identity();                           // x along the handle, z out of the door
  Eigen::Vector3d tip_left_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d tip_right_W = Eigen::Vector3d::Zero();
  HandleType type = HandleType::kUnknown;
  Eigen::Vector3d grasp_point_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d approach_W = Eigen::Vector3d::UnitX();  // unit, direction the gripper moves to grasp
  Eigen::Vector3d knob_center_W = Eigen::Vector3d::Zero();
  // What perception saw holding the handle (door/observation's fixture): a door leaf, a drawer
  // front, or kUnknown when it could not tell (the plane above the handle out of view).
  ObjectKind fixture = ObjectKind::kUnknown;
};

// tactile/features, reduced. Forces [N] (m00 sums); angles [rad].
struct TactileView {
  double force_a = 0.0;           // finger A (+y_G), Procedure 1's UP
  double force_b = 0.0;           // finger B (-y_G), DOWN
  double force_difference = 0.0;  // A minus B, summed over both pairs
  double theta = 0.0;             // eq. 9, mean over pads with an oblong contact
  bool theta_valid = false;
  double phi = 0.0, rho = 0.0;    // eq. 10, 11, mean over valid pairs
  bool pair_valid = false;
};

struct WrenchView {
  Eigen::Vector3d force_W = Eigen::Vector3d::Zero();   // [N] on the gripper
  Eigen::Vector3d torque_W = Eigen::Vector3d::Zero();  // [N m] about the sensor origin
};

struct GripperView {
  Pose X_WG = Pose::Identity();     // measured TCP pose
  Pose X_WG_eq = Pose::Identity();  // equilibrium the arm tracks
  double width = 0.0;               // [m]
  double force = 0.0;               // [N]
};

struct MotionView {
  bool reference_valid = false;
  uint32_t moved_points = 0;
  uint32_t compared_points = 0;
  uint32_t receded_points = 0;  // of moved_points, beams now longer (a surface gone away)
  // The door leaf's angle against the reference from the scan (DoorMotion.leaf_angle): the
  // unsigned angle between the closed door's line and the leaf's, both horizontal in W.
  bool leaf_angle_valid = false;
  double leaf_angle = 0.0;          // [rad] >= 0
  uint32_t leaf_inlier_points = 0;  // scan points on the leaf's line
};

struct Inputs {
  std::optional<Goal> goal;  // a new goal this step (edge); replaces the running task
  bool cancel = false;       // stop the running task (FAILED, reason "cancelled")
  std::optional<DoorView> observation;  // latest observation (level)
  std::optional<TactileView> tactile;   // latest samples (level); absent = none yet
  std::optional<WrenchView> wrench;
  std::optional<GripperView> gripper;
  std::optional<MotionView> motion;
  std::vector<EventKind> events;  // monitor events of the running task since the last step
};

struct GripperCmd {
  enum Mode : uint8_t { kPosition = 0, kForce = 1 } mode = kPosition;  // GripperCommand_Constants
  double width = 0.0;      // [m]
  double speed = 0.05;     // [m/s]
  double max_force = 0.0;  // [N]
};

struct BaseCmd {
  double vx = 0.0, vy = 0.0, wz = 0.0;  // [m/s], [rad/s] in the base frame
};

struct Status {
  std::string task_id;
  Phase phase = Phase::kIdle;
  // The pattern's sub-operation acting (in GRASP, OPERATE_HANDLE, OPEN), else kNone.
  task::Operation operation = task::Operation::kNone;
  // For people: the stage of that operation ("coarse_approach", "close", ...) or the step of the
  // phase ("perceive", "release", "back_off", "initial_pose", "check"). No consumer parses it.
  std::string sub_operation;
  task::VariantId variant;    // being tried (direction and side); empty before the pattern is known
  uint32_t variants_total = 0;
  double progress = 0.0;      // [0, 1]
  ObjectKind object_kind = ObjectKind::kUnknown;
  double angle = 0.0;         // [rad] gripper orientation change since the sub-operation started
  double travel = 0.0;        // [m] gripper travel since the sub-operation started
  uint32_t attempt = 0;       // 1-based attempt counter (retries after mistakes)
  double max_force = 0.0;     // [N] largest contact force of the task so far
  bool grasped = false;       // the gripper holds the handle (Procedure 1 succeeded)
  task::Outcome outcome = task::Outcome::kNone;  // on DONE / FAILED
  std::string reason;         // human readable why the last transition happened
};

struct Outputs {
  bool ep_active = false;  // publish arm/equilibrium_point (a task is running or finished holding)
  bool ep_hold = false;    // HOLD mode: the arm holds its current pose compliantly
  Pose X_WG_eq = Pose::Identity();
  double stiffness_scale = 1.0;
  std::optional<GripperCmd> gripper;  // only when it changes
  std::optional<BaseCmd> base;        // while the base moves, and one zero command at the end
  bool request_motion_reference = false;  // edge: publish door/motion_reference
  Status status;
  bool finished = false;  // the task ended this step (edge)
};

}  // namespace ajar::planner
