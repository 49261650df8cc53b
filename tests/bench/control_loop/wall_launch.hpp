// deployments/sim.pbtxt on wall time, run by the real `ajar launch`: the same components, rates and
// parameters, with `clock: CLOCK_WALL` and the world in its real-time mode (`lockstep: false`:
// steps paced by the wall clock at 1 kHz, each with the newest torque command it has), as a
// robot's deployment runs. The file is written to /tmp with its relative paths made absolute.
#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

namespace ajar::bench::control_loop {

// The wall-time variant of `deployment` (a CLOCK_SIM lockstep file); throws naming what it could
// not read or change. `kinect_off`: the world renders no Kinect frames (a diagnosis only: without
// frames perception finds no handle and the task does not get past PERCEIVE).
std::string wall_time_variant(const std::string& deployment, bool kinect_off = false);

class Launch {
 public:
  // Starts `ajar` (the binary) `launch FILE --domain D`, output to `log` (appended), in a process
  // group of its own so that stop() can end what it started and nothing else. `rt_priority` > 0:
  // under `chrt -f PRIO`, so the launch and every component (fork and exec keep the policy) run
  // SCHED_FIFO.
  Launch(const std::string& ajar, const std::string& file, int domain, const std::string& log, int rt_priority = 0);
  ~Launch() { stop(); }
  Launch(const Launch&) = delete;
  Launch& operator=(const Launch&) = delete;
  pid_t pid() const { return pid_; }
  bool running();  // false once it has exited (its exit status in exit_status())
  int exit_status() const { return status_; }
  // SIGINT (the launch stops every component), then after 20 s SIGKILL to its process group.
  void stop();

 private:
  pid_t pid_ = -1;
  bool exited_ = false;
  int status_ = -1;
};

}  // namespace ajar::bench::control_loop
