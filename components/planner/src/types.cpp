#include "ajar/planner/types.hpp"

namespace ajar::planner {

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

bool parse_strategy(const std::string& s, Strategy fallback, Strategy& out) {
  if (s.empty()) { out = fallback; return true; }
  if (s == "fused") { out = Strategy::kFused; return true; }
  if (s == "ft_only") { out = Strategy::kFtOnly; return true; }
  if (s == "tactile_only") { out = Strategy::kTactileOnly; return true; }
  return false;
}

bool parse_direction(const std::string& s, Direction& out) {
  if (s.empty() || s == "auto") { out = Direction::kAuto; return true; }
  if (s == "push") { out = Direction::kPush; return true; }
  if (s == "pull") { out = Direction::kPull; return true; }
  return false;
}

HandleType parse_handle_type(const std::string& s) {
  if (s == "lever") return HandleType::kLever;
  if (s == "knob") return HandleType::kKnob;
  if (s == "pull") return HandleType::kPull;
  if (s == "bar") return HandleType::kBar;
  return HandleType::kUnknown;
}

const char* to_string(Strategy s) {
  switch (s) {
    case Strategy::kFused: return "fused";
    case Strategy::kFtOnly: return "ft_only";
    case Strategy::kTactileOnly: return "tactile_only";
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

const char* to_string(HandleType t) {
  switch (t) {
    case HandleType::kLever: return "lever";
    case HandleType::kKnob: return "knob";
    case HandleType::kPull: return "pull";
    case HandleType::kBar: return "bar";
    case HandleType::kUnknown: return "unknown";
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

}  // namespace ajar::planner
