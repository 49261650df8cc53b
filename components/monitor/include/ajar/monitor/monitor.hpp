// Semantic monitor core (issue 7; seed 002 II-C and IV), without DDS. The node feeds it the
// planner's task/status, tactile/features (finger totals [N]), ft/wrench_world (|F| [N]),
// door/motion, sample arrival times and liveliness losses; each step returns the events to
// publish on task/event (reliable, transient local), each with the evidence that decided it.
//
//   SLIP             both finger totals below slip_force_threshold for slip_persistence while the
//                    planner holds the handle (Procedure 2); a mistake: the planner retries.
//   WRONG_DIRECTION  a grasped handle rotation reached the force limit before it moved
//                    wrong_direction_travel; a mistake.
//   LOCKED           the force limit (locked_force) was reached without door motion on both tips
//                    or both turning senses of one direction, or on both directions (seed 001
//                    VI-D), or on every variant; environment: final.
//   BLOCKED          the door moved, then stopped (less than blocked_progress in blocked_window)
//                    while the force rose by blocked_rise to above blocked_force; environment: final.
//   SENSOR_LOST      no tactile, wrench or gripper sample for sensor_deadline during a task.
//   COMPONENT_LOST   a writer the task depends on lost its liveliness during a task.
//   SUCCESS / FAIL / PARTIAL  the semantic state when the task ends: success when the opening
//                    criteria are met (35 deg door, 25 cm drawer, pushed 25 cm with motion),
//                    partial when the door moved, fail when it did not (seed 002 II-C.1).
// Not thread-safe: the node serialises calls.
#pragma once

#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "config/monitor.pb.h"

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

struct TaskView {
  std::string task_id;
  Phase phase = Phase::kIdle;
  std::string sub_operation;
  std::string variant;
  uint32_t variants_total = 0;
  uint8_t object_kind = 0;  // 0 unknown, 1 door, 2 drawer
  double angle = 0.0;       // [rad]
  double travel = 0.0;      // [m]
  uint32_t attempt = 0;
  bool grasped = false;
  std::string outcome;
};

struct Inputs {
  std::optional<TaskView> status;        // latest task/status
  std::optional<double> force_a, force_b;  // [N] latest finger totals
  std::optional<double> force;           // [N] latest |F|
  double force_peak = 0.0;               // [N] largest |F| since the last step
  bool motion_valid = false;             // door/motion reference valid
  uint32_t moved_points = 0;
  // Arrival times [s] of the latest samples on the node's clock; < 0 = none yet.
  double last_tactile = -1.0, last_wrench = -1.0, last_gripper = -1.0;
  std::vector<std::string> liveliness_lost;  // topics whose writer lost liveliness since last step
};

struct Event {
  std::string task_id;
  EventKind kind = EventKind::kFail;
  bool final = false;
  std::string source;
  std::string evidence;
  double opening_angle = 0.0;
  double travel = 0.0;
  double max_force = 0.0;
};

struct MonitorSettings {
  double slip_force_threshold = 0.5;
  double force_limit = 45.0;
  double success_angle = 35.0 * 3.14159265358979323846 / 180.0;
  double success_travel = 0.25;
  double sensor_deadline = 0.5;
  double slip_persistence = 0.05;
  double locked_force = 27.0;
  double motion_travel = 0.05;
  uint32_t motion_points = 20;
  double blocked_window = 0.5;
  double blocked_progress = 0.005;
  double blocked_force = 25.0;
  double blocked_rise = 2.0;
  double sensor_startup_deadline = 10.0;
  double wrong_direction_travel = 0.015;
  double partial_travel = 0.03;
  double push_success_travel = 0.25;
};

bool resolve_settings(const ajar::config::MonitorParameters& p, MonitorSettings& out,
                      std::string& error);

class Monitor {
 public:
  explicit Monitor(MonitorSettings s) : s_(s) {}
  std::vector<Event> step(const Inputs& in, double now);
  const std::set<std::string>& failed_variants() const { return failed_; }

 private:
  struct VariantRecord {
    double peak = 0.0;
    bool motion = false;
    bool wrong_direction = false;
  };
  void reset_task(const TaskView& t, double now);
  void close_variant();
  bool locked_now() const;
  Event make(EventKind k, bool final, const std::string& source, const std::string& evidence) const;

  MonitorSettings s_;
  std::string task_id_;
  bool have_task_ = false;
  TaskView last_;
  double task_start_ = 0.0;
  double max_force_ = 0.0;
  double max_travel_ = 0.0;
  double max_angle_ = 0.0;
  uint8_t kind_ = 0;
  bool any_motion_ = false;
  bool final_sent_ = false;
  bool verdict_sent_ = false;
  bool slip_sent_ = false;
  double slip_since_ = -1.0;
  std::string current_variant_;
  std::map<std::string, VariantRecord> variants_;
  std::set<std::string> failed_;
  std::set<std::string> wrong_sent_;
  std::deque<std::pair<double, double>> travel_window_;  // (time, travel) in OPEN
  std::deque<std::pair<double, double>> force_window_;   // (time, force) in OPEN
  bool sensor_sent_ = false;
  bool component_sent_ = false;
};

}  // namespace ajar::monitor
