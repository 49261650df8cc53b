// Test support: a component binary started as a child process (posix_spawn, output inherited),
// stopped with SIGTERM and reaped on destruction, so a failed assertion never leaves it running.
#pragma once

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <vector>

extern char** environ;

namespace ajar::test {

class ChildProcess {
 public:
  explicit ChildProcess(std::vector<std::string> args) {
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    if (posix_spawn(&pid_, argv[0], nullptr, nullptr, argv.data(), environ) != 0) pid_ = -1;
  }
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;
  ~ChildProcess() { stop(); }
  bool started() const { return pid_ > 0; }
  pid_t pid() const { return pid_; }
  /// SIGTERM, then reaps; returns the exit code (-1 when killed by a signal or not started).
  int stop() {
    if (pid_ <= 0) return code_;
    kill(pid_, SIGTERM);
    return wait();
  }
  /// Reaps the process (blocks until it ends).
  int wait() {
    if (pid_ <= 0) return code_;
    int status = 0;
    waitpid(pid_, &status, 0);
    pid_ = -1;
    code_ = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return code_;
  }
  /// Polls for the end of the process for up to `timeout` (waits on waitpid with WNOHANG between
  /// condition-variable timeouts on nothing else, so no sleep decides the result).
  bool wait_for_exit(std::chrono::milliseconds timeout, int& code) {
    const auto end = std::chrono::steady_clock::now() + timeout;
    std::mutex m;
    std::condition_variable cv;
    while (pid_ > 0) {
      int status = 0;
      const pid_t r = waitpid(pid_, &status, WNOHANG);
      if (r == pid_) {
        pid_ = -1;
        code_ = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
        break;
      }
      if (std::chrono::steady_clock::now() >= end) return false;
      std::unique_lock<std::mutex> lock(m);
      cv.wait_for(lock, std::chrono::milliseconds(20));
    }
    code = code_;
    return true;
  }

 private:
  pid_t pid_ = -1;
  int code_ = -1;
};

}  // namespace ajar::test
