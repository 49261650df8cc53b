// What `ajar report` plots, read from a trace of a task (an eval trial's MCAP, or any `ajar record`
// of the task topics): sim/truth, ft/wrench_world, arm/gripper_pose, tactile/frame, task/status,
// task/event, task/goal. Samples are decoded with the compiled IDL types; times are the samples'
// header stamps (sim time in an emulated run) [s]; forces [N], torques [N m], positions in W [m].
#pragma once

#include <array>
#include <string>
#include <vector>

namespace ajar::eval {

struct TraceSeries {
  struct Truth { double t, door_angle, drawer_travel, latch_angle; };
  struct Wrench { double t; std::array<double, 3> f, tau; };
  struct Pose { double t; std::array<double, 3> measured, equilibrium; double width; };
  struct Label { double t; std::string text; };
  struct Tactile { double t; std::string label; std::vector<float> pressure; };  // 112 cells [kPa]

  std::vector<Truth> truth;
  std::vector<Wrench> wrench;          // thinned to at most every 10 ms
  std::vector<Pose> gripper;
  std::vector<Label> phases;           // "PERCEIVE", ... at each change (with the variant)
  std::vector<Label> events;           // task/event kind_name
  std::vector<Tactile> tactile;        // the frame nearest each phase change and the peak one
  double goal_at = -1;
  std::string task_id;
  size_t messages = 0;
};

/// Reads `path`; throws std::runtime_error (the trace library's TraceError) naming the file.
TraceSeries read_trace(const std::string& path);

}  // namespace ajar::eval
