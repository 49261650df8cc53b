// What the monitor and its detectors (ajar/monitor/detectors/) share: the planner's task as the
// monitor sees it, the event kinds, and a detector's finding before the monitor stamps it.
#pragma once

#include <cstdint>
#include <string>

namespace ajar::monitor {

// Numbering equals ajar::msg::SemanticEvent_Constants.
enum class EventKind : uint8_t {
  kSuccess = 0, kFail = 1, kPartial = 2, kSlip = 3, kLocked = 4, kBlocked = 5,
  kWrongDirection = 6, kSensorLost = 7, kComponentLost = 8
};
const char* to_string(EventKind k);

// Numbering equals ajar::msg::TaskStatus_Constants.
enum class Phase : uint8_t {
  kIdle = 0, kPerceive = 1, kApproach = 2, kGrasp = 3, kOperateHandle = 4, kOpen = 5, kCheck = 6,
  kRetreat = 7, kDone = 8, kFailed = 9
};
// A task runs from its first status until DONE or FAILED.
bool active(Phase p);
// The gripper loads the handle or the door: the phases whose forces and motion count.
bool acting(Phase p);

// The latest task/status (idl/msg/ajar/TaskStatus.idl).
struct TaskView {
  std::string task_id;
  Phase phase = Phase::kIdle;
  std::string sub_operation;
  std::string variant;      // "<direction>/<tip or turn>", e.g. "push/left"
  uint32_t variants_total = 0;
  uint8_t object_kind = 0;  // 0 unknown, 1 door, 2 drawer
  double angle = 0.0;       // [rad] gripper orientation change since the opening started
  double travel = 0.0;      // [m] gripper travel (world frame, a distance) since the opening started
  uint32_t attempt = 0;
  bool grasped = false;
  std::string outcome;
};

// What the task achieved so far: the verdict's input, and carried by every event.
struct TaskFigures {
  double max_force = 0.0;   // [N] largest |F| of ft/wrench_world (world frame) during the task
  double max_travel = 0.0;  // [m] largest TaskView::travel in OPEN or CHECK
  double max_angle = 0.0;   // [rad] largest TaskView::angle in OPEN or CHECK
  uint8_t object_kind = 0;  // the latest known during the task: 0 unknown, 1 door, 2 drawer
  bool door_moved = false;  // door motion seen while a variant acted
};

// A detector's conclusion; the monitor adds the task and its figures (monitor.hpp, Event).
struct Finding {
  EventKind kind = EventKind::kFail;
  bool final = false;
  std::string source;    // the topics that decided it
  std::string evidence;  // the thresholds and the values that crossed them
};

// Evidence numbers: three significant digits, enough to compare with the settings.
std::string format_number(double v);

}  // namespace ajar::monitor
