// Test support: run a command (a separate process) and collect its exit code and output.
// Commands get a hard `timeout` so a hung component fails the test instead of hanging CTest.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <string>

namespace ajar::test {

struct CommandResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr interleaved
};

inline CommandResult run_command(const std::string& command, int timeout_s = 60) {
  CommandResult r;
  const std::string full = "timeout -k 5 " + std::to_string(timeout_s) + " " + command + " 2>&1";
  FILE* pipe = popen(full.c_str(), "r");
  if (pipe == nullptr) return r;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, pipe)) > 0) r.output.append(buf, n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

#ifndef AJAR_SOURCE_DIR_DEFAULT
#define AJAR_SOURCE_DIR_DEFAULT "."
#endif
#ifndef AJAR_BUILD_DIR_DEFAULT
#define AJAR_BUILD_DIR_DEFAULT "build"
#endif

inline std::string build_dir() {
  const char* d = std::getenv("AJAR_BUILD_DIR");
  return d ? d : AJAR_BUILD_DIR_DEFAULT;
}
inline std::string source_dir() {
  const char* d = std::getenv("AJAR_SOURCE_DIR");
  return d ? d : AJAR_SOURCE_DIR_DEFAULT;
}
inline std::string bin(const std::string& name) { return build_dir() + "/bin/" + name; }

}  // namespace ajar::test
