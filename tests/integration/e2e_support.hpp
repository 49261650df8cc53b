// Support for the planner / monitor / e2e integration tests: a child process started with
// posix_spawn (SIGTERM and reaped on destruction), a "latest samples" box the DDS listener threads
// fill and the test waits on (condition variable with a timeout, never a sleep), and IDL helpers.
#pragma once

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include "geometry_msgs/Pose.h"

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

/// State shared between DDS listener threads and the test thread.
class Box {
 public:
  template <class Fn>
  void update(Fn&& fn) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      fn();
    }
    cv_.notify_all();
  }
  /// Waits until `pred` (called under the lock) holds. False on timeout.
  bool wait(const std::function<bool()>& pred, std::chrono::milliseconds timeout) {
    std::unique_lock<std::mutex> lock(mutex_);
    return cv_.wait_for(lock, timeout, pred);
  }
  template <class Fn>
  auto read(Fn&& fn) {
    std::lock_guard<std::mutex> lock(mutex_);
    return fn();
  }

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
};

/// A gripper pose pointing along +x (z_G = +x, finger A y_G = +z) at (x, y, z).
inline geometry_msgs::msg::Pose gripper_forward(double x, double y, double z) {
  geometry_msgs::msg::Pose p;
  // Columns x_G = (0, 1, 0), y_G = (0, 0, 1), z_G = (1, 0, 0): quaternion (w, x, y, z) = 0.5 (1, 1, 1, 1).
  p.orientation().w(0.5);
  p.orientation().x(0.5);
  p.orientation().y(0.5);
  p.orientation().z(0.5);
  p.position().x(x);
  p.position().y(y);
  p.position().z(z);
  return p;
}

inline double distance(const geometry_msgs::msg::Pose& a, const geometry_msgs::msg::Pose& b) {
  const double dx = a.position().x() - b.position().x(), dy = a.position().y() - b.position().y(),
               dz = a.position().z() - b.position().z();
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

}  // namespace ajar::test
