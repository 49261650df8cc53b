#include "process_stats.hpp"

#include <dirent.h>

#include <fstream>
#include <sstream>
#include <vector>

namespace ajar::bench::control_loop {
namespace {

std::vector<std::string> entries(const std::string& dir) {
  std::vector<std::string> out;
  if (DIR* d = opendir(dir.c_str())) {
    while (const dirent* e = readdir(d)) {
      if (e->d_name[0] >= '0' && e->d_name[0] <= '9') out.emplace_back(e->d_name);
    }
    closedir(d);
  }
  return out;
}

pid_t parent_of(const std::string& pid) {
  std::ifstream f("/proc/" + pid + "/stat");
  std::string line;
  std::getline(f, line);
  const auto close = line.rfind(')');
  if (close == std::string::npos) return -1;
  std::istringstream in(line.substr(close + 2));
  std::string state;
  pid_t ppid = -1;
  in >> state >> ppid;
  return ppid;
}

std::string component_of(const std::string& pid) {
  std::ifstream f("/proc/" + pid + "/cmdline");
  std::string arg, prev, name;
  while (std::getline(f, arg, '\0')) {
    if (prev == "--component") name = arg;
    prev = arg;
  }
  return name;
}

}  // namespace

SchedSnapshot sched_snapshot(pid_t launch) {
  SchedSnapshot out;
  for (const std::string& pid : entries("/proc")) {
    if (parent_of(pid) != launch) continue;
    const std::string name = component_of(pid);
    if (name.empty()) continue;
    auto& threads = out[name];
    for (const std::string& tid : entries("/proc/" + pid + "/task")) {
      std::ifstream f("/proc/" + pid + "/task/" + tid + "/schedstat");
      ThreadTimes t;
      if (!(f >> t.run_ns >> t.wait_ns)) continue;
      std::ifstream c("/proc/" + pid + "/task/" + tid + "/comm");
      std::getline(c, t.comm);
      threads[tid] = t;
    }
  }
  return out;
}

std::map<std::string, SchedShare> sched_window(const SchedSnapshot& before, const SchedSnapshot& after, double seconds) {
  std::map<std::string, SchedShare> out;
  if (seconds <= 0) return out;
  for (const auto& [name, threads] : after) {
    SchedShare& s = out[name];
    const auto b = before.find(name);
    for (const auto& [tid, t] : threads) {
      ThreadTimes t0;
      if (b != before.end()) {
        const auto bt = b->second.find(tid);
        if (bt != b->second.end()) t0 = bt->second;
      }
      const double cpu = (t.run_ns - t0.run_ns) * 1e-9 / seconds, wait = (t.wait_ns - t0.wait_ns) * 1e-9 / seconds;
      s.cpu += cpu;
      s.wait += wait;
      if (wait > s.top_wait) {
        s.top_wait = wait;
        s.top_cpu = cpu;
        s.top_thread = t.comm;
      }
    }
  }
  return out;
}

}  // namespace ajar::bench::control_loop
