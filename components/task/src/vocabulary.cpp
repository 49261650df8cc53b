#include "ajar/task/vocabulary.hpp"

namespace ajar::task {

const char* to_string(Phase p) {
  switch (p) {
    case Phase::kIdle: return "IDLE";
    case Phase::kPerceive: return "PERCEIVE";
    case Phase::kApproach: return "APPROACH";
    case Phase::kGrasp: return "GRASP";
    case Phase::kOperateHandle: return "OPERATE_HANDLE";
    case Phase::kOpen: return "OPEN";
    case Phase::kCheck: return "CHECK";
    case Phase::kRetreat: return "RETREAT";
    case Phase::kDone: return "DONE";
    case Phase::kFailed: return "FAILED";
  }
  return "?";
}

const char* to_string(Operation op) {
  switch (op) {
    case Operation::kNone: return "none";
    case Operation::kGrasp: return "grasp";
    case Operation::kHook: return "hook";
    case Operation::kTwist: return "twist";
    case Operation::kRotateLever: return "rotate_lever";
    case Operation::kRotateKnob: return "rotate_knob";
    case Operation::kPull: return "pull";
    case Operation::kPush: return "push";
  }
  return "?";
}

const char* to_string(Direction d) {
  switch (d) {
    case Direction::kAuto: return "auto";
    case Direction::kPush: return "push";
    case Direction::kPull: return "pull";
  }
  return "?";
}

const char* to_string(Side s) {
  switch (s) {
    case Side::kNone: return "none";
    case Side::kLeft: return "left";
    case Side::kRight: return "right";
    case Side::kDown: return "down";
    case Side::kUp: return "up";
    case Side::kCounterClockwise: return "ccw";
    case Side::kClockwise: return "cw";
  }
  return "?";
}

const char* to_string(ObjectKind k) {
  switch (k) {
    case ObjectKind::kUnknown: return "unknown";
    case ObjectKind::kDoor: return "door";
    case ObjectKind::kDrawer: return "drawer";
  }
  return "?";
}

const char* to_string(Outcome o) {
  switch (o) {
    case Outcome::kNone: return "";
    case Outcome::kSuccess: return "success";
    case Outcome::kPartial: return "partial";
    case Outcome::kLocked: return "locked";
    case Outcome::kBlocked: return "blocked";
    case Outcome::kMistakes: return "mistakes";
    case Outcome::kTimeout: return "timeout";
    case Outcome::kSensorLost: return "sensor_lost";
    case Outcome::kComponentLost: return "component_lost";
    case Outcome::kCancelled: return "cancelled";
    case Outcome::kNotFound: return "not_found";
    case Outcome::kNoArm: return "no_arm";
    case Outcome::kNoPattern: return "no_pattern";
    case Outcome::kOutOfReach: return "out_of_reach";
  }
  return "?";
}

const char* to_string(EventKind k) {
  switch (k) {
    case EventKind::kSuccess: return "SUCCESS";
    case EventKind::kFail: return "FAIL";
    case EventKind::kPartial: return "PARTIAL";
    case EventKind::kSlip: return "SLIP";
    case EventKind::kLocked: return "LOCKED";
    case EventKind::kBlocked: return "BLOCKED";
    case EventKind::kWrongDirection: return "WRONG_DIRECTION";
    case EventKind::kSensorLost: return "SENSOR_LOST";
    case EventKind::kComponentLost: return "COMPONENT_LOST";
  }
  return "?";
}

std::string to_string(const VariantId& v) {
  if (v.empty()) return "";
  return std::string(to_string(v.direction)) + "/" + to_string(v.side);
}

namespace {

// Every value of an enum whose values run from 0 to `last`, matched by its name.
template <class Enum>
bool parse_by_name(std::string_view s, Enum last, Enum& out) {
  for (int i = 0; i <= static_cast<int>(last); ++i) {
    const Enum e = static_cast<Enum>(i);
    if (s == to_string(e)) {
      out = e;
      return true;
    }
  }
  return false;
}

}  // namespace

bool parse(std::string_view s, Direction& out) {
  if (s.empty()) {
    out = Direction::kAuto;
    return true;
  }
  return parse_by_name(s, Direction::kPull, out);
}

bool parse(std::string_view s, Side& out) { return parse_by_name(s, Side::kClockwise, out); }

bool parse(std::string_view s, Operation& out) { return parse_by_name(s, Operation::kPush, out); }

}  // namespace ajar::task
