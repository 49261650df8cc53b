// The child processes of a process, from /proc (Linux): which pid runs a component that
// `ajar launch` started (build/bin/ajar_<kind> --deployment FILE --component NAME ...). For the
// fault tests, which kill a component and wait for the launch to start it again.
#pragma once

#include <dirent.h>
#include <sys/types.h>

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

namespace ajar::test {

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
    std::ifstream stat(dir + "/stat");
    const std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
    const size_t close = text.rfind(')');  // the command name may hold spaces and parentheses
    if (close == std::string::npos || close + 2 > text.size()) continue;
    std::istringstream rest(text.substr(close + 2));
    char state = 0;
    pid_t ppid = 0;
    rest >> state >> ppid;
    if (ppid != parent || state == 'Z') continue;
    std::ifstream cmd(dir + "/cmdline");
    const std::string args((std::istreambuf_iterator<char>(cmd)), std::istreambuf_iterator<char>());
    if (args.find(std::string("--component") + '\0' + component + '\0') != std::string::npos) found = pid;
  }
  closedir(proc);
  return found;
}

}  // namespace ajar::test
