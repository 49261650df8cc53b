// What one trial showed, as the eval's observer took it from the bus (every sample: the observer
// is a component of the lockstep, components/eval/run/include/ajar/eval/lockstep_observer.hpp),
// in plain structs so the judging (judge.hpp) is unit-tested without DDS. Times are sim time [s]; positions in W [m].
#pragma once

#include <array>
#include <string>
#include <vector>

namespace ajar::eval {

struct TruthSample {
  double t = 0;
  double door_angle = 0;           // [rad] sim/truth
  double drawer_travel = 0;        // [m]
  double handle_contact_force = 0; // [N]
};

struct EventSample {
  double t = 0;
  std::string kind;                // SemanticEvent kind_name ("SUCCESS", "LOCKED", ...)
  bool final = false;
  std::string evidence;
};

struct StatusSample {
  double t = 0;
  std::string phase;               // TaskStatus phase_name
  unsigned attempt = 0;
  std::string variant;
  std::string outcome;
  double max_force = 0;            // [N]
};

struct ObservationSample {
  double t = 0;
  bool found = false;
  std::array<double, 3> grasp_point_W{};
  std::array<double, 3> door_normal_W{};
  std::string handle_type;
};

struct TrialRecord {
  std::vector<TruthSample> truth;
  std::vector<EventSample> events;
  std::vector<StatusSample> statuses;      // only those that changed phase, variant, attempt or outcome
  std::vector<ObservationSample> observations;
  double goal_at = -1;                     // [s] task/goal's stamp, -1 none seen
  double peak_wrench_force = 0;            // [N] |f| on ft/wrench_world, largest
  double sim_time = 0;                     // [s] the last sim/truth taken
  bool stopped_at_limit = false;           // eval ended the run at the sim-time limit
  int launch_exit_code = 0;
};

}  // namespace ajar::eval
