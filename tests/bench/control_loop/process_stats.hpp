// Where a deployment's components spend wall time, from the kernel's scheduler statistics:
// /proc/PID/task/TID/schedstat gives each thread's time on a CPU and its time waiting on a run
// queue (ready, but no core free) [ns]. Summed over the threads of every process the launch
// started, per component (its --component argument). Two snapshots a window apart give, per wall
// second, how much CPU a component used and how long its threads waited for a core: on two shared
// cores the wait is what a 1 kHz loop's period jitter is made of.
#pragma once

#include <sys/types.h>

#include <cstdint>
#include <map>
#include <string>

namespace ajar::bench::control_loop {

struct ThreadTimes {
  std::string comm;
  int64_t run_ns = 0, wait_ns = 0;
};
// component -> thread id -> times, over the children of `launch` (and their threads) alive now.
using SchedSnapshot = std::map<std::string, std::map<std::string, ThreadTimes>>;
SchedSnapshot sched_snapshot(pid_t launch);

// Per component over a window between two snapshots [s per s of `seconds`]; threads that began
// or ended in the window count what the later (or earlier) snapshot saw of them.
struct SchedShare {
  double cpu = 0, wait = 0;  // its threads' time on a CPU / waiting for one, per wall second
  std::string top_thread;    // the thread that waited longest in the window
  double top_cpu = 0, top_wait = 0;
};
std::map<std::string, SchedShare> sched_window(const SchedSnapshot& before, const SchedSnapshot& after, double seconds);

}  // namespace ajar::bench::control_loop
