// Steps a whole Planner against a world of door_world.hpp until its task ends, at 50 Hz, for the
// planner core tests (planner_core_test.cpp, planner_retries_test.cpp).
#pragma once

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include "ajar/planner/planner.hpp"
#include "door_world.hpp"

namespace ajar::planner::test {

inline constexpr double kDt = 0.02;  // [s] 50 Hz

inline Goal goal(Direction d, Strategy s = Strategy::kFused) {
  Goal g;
  g.task_id = "t1";
  g.designated_point_W = Eigen::Vector3d(0.7, 0.0, 1.0);
  g.direction = d;
  g.strategy = s;
  return g;
}

struct RunResult {
  double t = 0.0;
  Outputs out;
  std::vector<Outputs> history;
};

// Steps planner and world until the task ends or `max_time`; `hook` may edit the inputs.
template <class World>
RunResult run(Planner& p, World& w, const DoorView& door, const Goal& g, double max_time,
        const std::function<void(double, Inputs&, const Planner&)>& hook = {}) {
  RunResult r;
  r.out.X_WG_eq = w.X_WG;
  r.out.ep_active = false;
  bool first = true;
  while (r.t < max_time) {
    Outputs ep = r.out;
    if (!ep.ep_active) ep.X_WG_eq = w.X_WG;
    Inputs in = w.step(ep, kDt);
    if (first) in.goal = g;
    first = false;
    DoorView d = door;
    d.task_id = g.task_id;
    in.observation = d;
    if (hook) hook(r.t, in, p);
    const std::string before = std::string(to_string(p.phase())) + "/" + p.status().sub_operation;
    r.out = p.step(in, r.t, kDt);
    const std::string after = std::string(to_string(p.phase())) + "/" + p.status().sub_operation;
    if (std::getenv("AJAR_TEST_VERBOSE") && before != after)
      std::printf("%7.2f %-28s -> %-28s %s | %s\n", r.t, before.c_str(), after.c_str(),
                  task::to_string(p.status().variant).c_str(), p.status().reason.c_str());
    r.history.push_back(r.out);
    r.t += kDt;
    if (r.out.finished) break;
  }
  return r;
}

// Settings for GraspWorld's handle (0.7 m ahead of W's origin) with the shoulder 0.9 m from it,
// where a base approach of sim.pbtxt's robot (reach 1.0) leaves it: a pull then starts with the
// wrist far enough from the shoulder that the base stays until the door has come some way.
inline PlannerSettings grasp_world_settings() {
  PlannerSettings s;
  s.shoulder_W = Eigen::Vector3d(-0.2, 0.0, 0.91);
  s.reach = 1.0;
  return s;
}

inline DoorView lever_view(const LeverWorld& w) {
  DoorView d = door_view(HandleType::kLever, w.pivot + Eigen::Vector3d(0, 0.08, 0));
  d.tip_left_W = w.pivot + Eigen::Vector3d(0, w.length, 0);
  d.tip_right_W = w.pivot;
  return d;
}

}  // namespace ajar::planner::test
