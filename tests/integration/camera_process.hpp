// Camera integration tests: a component binary started in the background (posix_spawn), its output
// in a log file, stopped with SIGTERM and waited for with a timeout (no sleeps: waitpid polling is
// bounded by a deadline and paced by a condition wait).
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <fstream>
#include <mutex>
#include <sstream>
#include <string>
#include <vector>

extern char** environ;

namespace ajar::camera_test {

inline std::string env_or(const char* name, const char* fallback) {
  const char* v = std::getenv(name);
  return v ? v : fallback;
}
// AJAR_BUILD_DIR, else the build directory this test binary sits in (<build>/tests/<test>): CTest
// may not pass the environment through.
inline std::string build_dir() {
  if (const char* d = std::getenv("AJAR_BUILD_DIR")) return d;
  char exe[4096];
  const ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
  if (n <= 0) return "build";
  std::string path(exe, static_cast<std::size_t>(n));
  for (int up = 0; up < 2; ++up) path = path.substr(0, path.find_last_of('/'));
  return path;
}
inline std::string source_dir() { return env_or("AJAR_SOURCE_DIR", "."); }

class BackgroundProcess {
 public:
  BackgroundProcess(const std::vector<std::string>& argv, const std::string& log_path) : log_path_(log_path) {
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    if (posix_spawn(&pid_, args[0], &actions, nullptr, args.data(), environ) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&actions);
  }
  ~BackgroundProcess() {
    if (pid_ > 0 && !exited_) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }
  bool started() const { return pid_ > 0; }
  bool running() {
    if (pid_ <= 0 || exited_) return false;
    int status = 0;
    if (waitpid(pid_, &status, WNOHANG) == pid_) record(status);
    return !exited_;
  }
  // SIGTERM, then the exit code (-1 on timeout or a signal death).
  int terminate(std::chrono::seconds timeout) {
    if (pid_ <= 0) return -1;
    if (!exited_) kill(pid_, SIGTERM);
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    std::mutex m;
    std::condition_variable never;
    std::unique_lock<std::mutex> lock(m);
    while (running() && std::chrono::steady_clock::now() < deadline) {
      never.wait_for(lock, std::chrono::milliseconds(20));  // pacing of the waitpid poll
    }
    return exited_ ? exit_code_ : -1;
  }
  std::string log() const {
    std::ifstream in(log_path_);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }

 private:
  void record(int status) {
    exited_ = true;
    exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  pid_t pid_ = -1;
  bool exited_ = false;
  int exit_code_ = -1;
  std::string log_path_;
};

}  // namespace ajar::camera_test
