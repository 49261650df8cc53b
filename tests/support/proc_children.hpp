// The child processes of a process, from /proc (Linux): which pid runs a component that
// `ajar launch` started (build/bin/ajar_<kind> --deployment FILE --component NAME ...). For the
// fault tests, which kill a component and wait for the launch to start it again.
#pragma once

#include <dirent.h>
#include <fcntl.h>
#include <sys/types.h>
#include <unistd.h>

#include <cstdlib>
#include <sstream>
#include <string>

namespace ajar::test {

/// A /proc file's text, empty when it cannot be read. POSIX reads, not a std::ifstream: a process
/// that exits between the open and the read makes read() fail with ESRCH, and libstdc++'s
/// filebuf throws on that ("basic_filebuf::underflow error reading the file: No such process",
/// seen in Faults.Kill.planner while the launch was stopping).
inline std::string read_proc_file(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return {};
  std::string text;
  char buf[4096];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n <= 0) break;  // end, or the process is gone
    text.append(buf, static_cast<size_t>(n));
  }
  ::close(fd);
  return text;
}

/// The pid of a live (not zombie) child of `parent` whose command line has
/// `--component <component>`, or -1.
inline pid_t component_child(pid_t parent, const std::string& component) {
  DIR* proc = opendir("/proc");
  if (proc == nullptr) return -1;
  pid_t found = -1;
  while (dirent* e = readdir(proc)) {
    const pid_t pid = static_cast<pid_t>(std::atoi(e->d_name));
    if (pid <= 0) continue;
    const std::string dir = "/proc/" + std::string(e->d_name);
    const std::string text = read_proc_file(dir + "/stat");
    const size_t close = text.rfind(')');  // the command name may hold spaces and parentheses
    if (close == std::string::npos || close + 2 > text.size()) continue;
    std::istringstream rest(text.substr(close + 2));
    char state = 0;
    pid_t ppid = 0;
    rest >> state >> ppid;
    if (ppid != parent || state == 'Z') continue;
    const std::string args = read_proc_file(dir + "/cmdline");
    if (args.find(std::string("--component") + '\0' + component + '\0') != std::string::npos) found = pid;
  }
  closedir(proc);
  return found;
}

}  // namespace ajar::test
