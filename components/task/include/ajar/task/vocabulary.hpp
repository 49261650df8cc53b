// The words the planner and the monitor share (task/status, task/event), without DDS: both cores
// use these types, and their nodes convert them to and from the IDL samples with
// ajar/task/vocabulary_idl.hpp, whose static_asserts hold every numbering here equal to the
// constants of idl/msg/ajar/TaskStatus.idl and SemanticEvent.idl. A consumer never parses a
// display string (phase_name, sub_operation, variant, outcome in the sample): it reads these.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <tuple>

namespace ajar::task {

// The planner's state machine (ajar/planner/planner.hpp). TaskStatus_Constants IDLE ... FAILED.
enum class Phase : uint8_t {
  kIdle = 0, kPerceive = 1, kApproach = 2, kGrasp = 3, kOperateHandle = 4, kOpen = 5, kCheck = 6,
  kRetreat = 7, kDone = 8, kFailed = 9
};
// A task runs from its first status until DONE or FAILED.
constexpr bool active(Phase p) { return p != Phase::kIdle && p != Phase::kDone && p != Phase::kFailed; }

// The sub-operations of a door-opening pattern (seed 002 II-B), the one acting in GRASP,
// OPERATE_HANDLE or OPEN; kNone in the other phases. TaskStatus_Constants OP_*.
enum class Operation : uint8_t {
  kNone = 0,
  kGrasp = 1,        // seed 000 VI: coarse, fine, close (Procedure 1), align, depart
  kHook = 2,         // seed 001 VI-B: reach until contact with the door, back off, down onto the tip
  kTwist = 3,        // seed 001 VI-C: line at +-twist_angle from vertical with the bang-bang push
  kRotateLever = 4,  // grasped lever: arc about the lever pivot (normal to the door)
  kRotateKnob = 5,   // seed 002 II-B.3: arc about the knob axis
  kPull = 6,         // seed 000 VII: pull back along -z_G with the fused loops
  kPush = 7,         // seed 001 VI-D: straight line until push_distance or push_force_limit
};

// Opening direction. On a goal kAuto lets the planner choose; in a status it means no variant
// is being tried yet. TaskStatus_Constants DIRECTION_*.
enum class Direction : uint8_t { kAuto = 0, kPush = 1, kPull = 2 };

// The second choice of a variant, seen from the robot: which lever tip a hook presses (push),
// which way a grasped lever's free end turns (pull), which way a knob turns. TaskStatus SIDE_*.
enum class Side : uint8_t {
  kNone = 0,  // the handle type has no choice (pull handle, bar)
  kLeft = 1, kRight = 2,                     // lever push: the tip hooked
  kDown = 3, kUp = 4,                        // grasped lever: the free end's way
  kCounterClockwise = 5, kClockwise = 6,     // knob
};

// A variant of the pattern: direction x side. Empty (kAuto) while none is tried.
struct VariantId {
  Direction direction = Direction::kAuto;
  Side side = Side::kNone;
  constexpr bool empty() const { return direction == Direction::kAuto; }
  friend constexpr bool operator==(const VariantId& a, const VariantId& b) {
    return a.direction == b.direction && a.side == b.side;
  }
  friend constexpr bool operator!=(const VariantId& a, const VariantId& b) { return !(a == b); }
  friend constexpr bool operator<(const VariantId& a, const VariantId& b) {
    return std::tie(a.direction, a.side) < std::tie(b.direction, b.side);
  }
};

// Seed 000 VII-A's decision. TaskStatus_Constants KIND_*.
enum class ObjectKind : uint8_t { kUnknown = 0, kDoor = 1, kDrawer = 2 };

// Why a task ended (DONE or FAILED); kNone while it runs. TaskStatus_Constants OUTCOME_*.
enum class Outcome : uint8_t {
  kNone = 0,
  kSuccess = 1,        // opened (DONE)
  kPartial = 2,        // the door moved but stopped before the goal
  kLocked = 3,         // no variant moved the door, or the monitor said LOCKED
  kBlocked = 4,        // the monitor said BLOCKED
  kMistakes = 5,       // the attempts ran out on slips or wrong directions
  kTimeout = 6,        // a phase took longer than phase_timeout
  kSensorLost = 7,     // the monitor said SENSOR_LOST
  kComponentLost = 8,  // the monitor said COMPONENT_LOST
  kCancelled = 9,      // task/goal cancelled it
  kNotFound = 10,      // perception found no door or handle
  kNoArm = 11,         // no arm/gripper_pose
  kNoPattern = 12,     // no door-opening pattern for the handle type
  kOutOfReach = 13,    // the handle stayed out of reach after approaching
};

// The monitor's verdicts and exceptions on task/event. SemanticEvent_Constants.
enum class EventKind : uint8_t {
  kSuccess = 0, kFail = 1, kPartial = 2, kSlip = 3, kLocked = 4, kBlocked = 5,
  kWrongDirection = 6, kSensorLost = 7, kComponentLost = 8
};
// SUCCESS, FAIL and PARTIAL judge a finished task; the others are exceptions while it runs.
constexpr bool is_verdict(EventKind k) { return k <= EventKind::kPartial; }

// Names for logs, evidence and the display fields of the samples (phase_name, kind_name, ...):
// "OPERATE_HANDLE", "rotate_lever", "push", "left", "push/left", "success", "WRONG_DIRECTION".
const char* to_string(Phase p);
const char* to_string(Operation op);
const char* to_string(Direction d);
const char* to_string(Side s);
const char* to_string(ObjectKind k);
const char* to_string(Outcome o);
const char* to_string(EventKind k);
// "<direction>/<side>", e.g. "push/left", "pull/none"; "" when empty.
std::string to_string(const VariantId& v);

// The inverse of to_string for the words that are read from files and goals; false on anything else.
bool parse(std::string_view s, Direction& out);  // "push", "pull"; "" and "auto" give kAuto
bool parse(std::string_view s, Side& out);
bool parse(std::string_view s, Operation& out);

}  // namespace ajar::task
