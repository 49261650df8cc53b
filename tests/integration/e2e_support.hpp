// Support for the planner / monitor / e2e integration tests: the child process of
// tests/support/child_process.hpp, a "latest samples" box the DDS listener threads fill and the
// test waits on (condition variable with a timeout, never a sleep), and IDL helpers.
#pragma once

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include "../support/child_process.hpp"
#include "geometry_msgs/Pose.h"

namespace ajar::test {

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
