// The soak benchmark's view of a component process, from /proc (Linux): resident memory
// (VmRSS of /proc/PID/status, kB), open file descriptors (entries of /proc/PID/fd) and threads
// (entries of /proc/PID/task). A process that is gone reads as not alive.
#pragma once

#include <dirent.h>
#include <sys/types.h>

#include <cstdint>
#include <cstdlib>
#include <string>

#include "../../support/proc_children.hpp"

namespace ajar::soak {

struct ProcSample {
  bool alive = false;
  int64_t rss_kb = 0;   // VmRSS [kB]
  int64_t fds = 0;      // open file descriptors
  int64_t threads = 0;  // tasks (threads) of the process
};

/// Entries of a /proc directory but "." and "..", -1 when it cannot be opened.
inline int64_t count_dir_entries(const std::string& path) {
  DIR* d = opendir(path.c_str());
  if (d == nullptr) return -1;
  int64_t n = 0;
  while (dirent* e = readdir(d)) {
    if (e->d_name[0] == '.' && (e->d_name[1] == 0 || (e->d_name[1] == '.' && e->d_name[2] == 0))) continue;
    ++n;
  }
  closedir(d);
  return n;
}

/// The "VmRSS:" figure of a /proc/PID/status text [kB], -1 when absent.
inline int64_t vm_rss_kb(const std::string& status) {
  const size_t at = status.find("VmRSS:");
  if (at == std::string::npos) return -1;
  return std::strtoll(status.c_str() + at + 6, nullptr, 10);
}

inline ProcSample sample_process(pid_t pid) {
  ProcSample s;
  const std::string dir = "/proc/" + std::to_string(pid);
  const std::string status = ajar::test::read_proc_file(dir + "/status");
  s.rss_kb = vm_rss_kb(status);
  s.fds = count_dir_entries(dir + "/fd");
  s.threads = count_dir_entries(dir + "/task");
  // A zombie has a status but no memory, descriptors or tasks worth the name.
  s.alive = s.rss_kb > 0 && s.fds >= 0 && s.threads > 0 && status.find("State:\tZ") == std::string::npos;
  return s;
}

}  // namespace ajar::soak
