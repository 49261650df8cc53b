// One eval trial through the real deployment: the deployment template (deployments/sim.pbtxt by
// default) with the trial's world, designated point, strategy and perception, run by `ajar launch`
// (every component a separate process, the world in lockstep, the Kinect rendered, camera and
// perception in the loop) on the trial's own DDS domain; the eval joins it as the external
// component "observer" (lockstep_observer.hpp) and records an MCAP trace of the task topics.
// The trial ends when the launch ends (the planner exits after the monitor's verdict) or when
// sim/truth passes the sim-time limit (the launch is then stopped); it is judged by judge.hpp.
// Files, under `report_dir`: trials/<stem>.pbtxt (deployment), trials/<stem>.log (the launch's
// output), traces/<stem>.mcap.
#pragma once

#include <atomic>
#include <cstdint>
#include <string>

#include "config/eval.pb.h"

namespace ajar::eval {

struct TrialSpec {
  uint32_t index = 0;
  std::string world_file;           // absolute
  uint64_t world_seed = 0;          // 0 for a given file
  uint64_t point_seed = 1;          // draws the designated point's offset
  std::string strategy = "fused";
  std::string perception = "geometric";
  std::string knowledge_base;       // recognition's, absolute; empty = the template's
  double sim_time_limit = 90;       // [s]
  std::string deployment_template;  // absolute
  std::string report_dir;           // absolute
  int domain = 150;
  uint32_t kinect_downsample = 2;   // 0 = the world's (1 = 640 x 480 rendered)
  bool record_trace = true;
  double stall_timeout = 180;       // [s] wall time without sim progress before the trial is given up
  const std::atomic<bool>* cancel = nullptr;  // set (e.g. by a signal): stop the trial now
};

/// Runs the trial and returns it judged. Never throws for a bad world or a failed run: the
/// trial's `error` says what happened and its outcome is FAILED.
ajar::config::Trial run_trial(const TrialSpec& spec);

/// File stem of a trial: "<index, 4 digits>_<world>_<strategy>".
std::string trial_stem(uint32_t index, const std::string& world, const std::string& strategy);

}  // namespace ajar::eval
