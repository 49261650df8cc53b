// What the monitor and its detectors (ajar/monitor/detectors/) share: the planner's task as the
// monitor sees it, the event kinds, and a detector's finding before the monitor stamps it.
#pragma once

#include <cstdint>
#include <string>

#include "ajar/task/vocabulary.hpp"

namespace ajar::monitor {

// The words shared with the planner are ajar/task/vocabulary.hpp's.
using task::EventKind;
using task::ObjectKind;
using task::Operation;
using task::Outcome;
using task::Phase;
using task::VariantId;
using task::active;  // a task runs from its first status until DONE or FAILED
// The gripper loads the handle or the door: the phases whose forces and motion count.
bool acting(Phase p);

// The latest task/status (idl/msg/ajar/TaskStatus.idl): its typed fields only, never its
// display strings.
struct TaskView {
  std::string task_id;
  Phase phase = Phase::kIdle;
  Operation operation = Operation::kNone;  // the sub-operation acting (GRASP, OPERATE_HANDLE, OPEN)
  VariantId variant;                       // being tried; empty before the first
  uint32_t variants_total = 0;
  ObjectKind object_kind = ObjectKind::kUnknown;
  double angle = 0.0;       // [rad] gripper orientation change since the opening started
  double travel = 0.0;      // [m] gripper travel (world frame, a distance) since the opening started
  uint32_t attempt = 0;
  bool grasped = false;
  Outcome outcome = Outcome::kNone;
};

// What the task achieved so far: the verdict's input, and carried by every event.
struct TaskFigures {
  double max_force = 0.0;   // [N] largest |F| of ft/wrench_world (world frame) during the task
  double max_travel = 0.0;  // [m] largest TaskView::travel in OPEN or CHECK
  double max_angle = 0.0;   // [rad] largest TaskView::angle in OPEN or CHECK
  ObjectKind object_kind = ObjectKind::kUnknown;  // the latest known during the task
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
