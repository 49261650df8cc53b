// The Clock every periodic loop of a component runs on: WallClock on hardware, SimClock in
// emulation (driven by rosgraph_msgs/Clock samples on topic `clock`, see NodeContext).
#pragma once

#include <atomic>
#include <condition_variable>
#include <functional>
#include <mutex>

#include "ajar/runtime/time.hpp"

namespace ajar::runtime {

class Clock {
 public:
  virtual ~Clock() = default;
  virtual Time now() const = 0;
  /// Blocks until now() >= t or interrupt() was called. Returns false when interrupted.
  virtual bool sleep_until(Time t) = 0;
  /// As sleep_until(t), but also returns (true) as soon as `wake_early()` holds; it is checked
  /// whenever the time changes and on poke(). Used by timers when a sooner one is added.
  virtual bool sleep_until(Time t, const std::function<bool()>& wake_early) = 0;
  /// Has every sleeper check its wake_early condition.
  virtual void poke() = 0;
  /// Wakes every sleeper; later sleeps return false at once. Used on shutdown.
  virtual void interrupt() = 0;
  virtual bool is_sim() const = 0;
};

/// Wall time: stamps are system time (so they read as dates, as in ROS 2), sleeping uses the
/// steady clock so a wall-time jump does not stall a loop.
class WallClock final : public Clock {
 public:
  Time now() const override;
  bool sleep_until(Time t) override;
  bool sleep_until(Time t, const std::function<bool()>& wake_early) override;
  void poke() override;
  void interrupt() override;
  bool is_sim() const override { return false; }

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  bool interrupted_ = false;
};

/// Sim time: advances only when set() is called (by the `clock` subscription). Before the first
/// sample now() is zero, and sleepers wait.
class SimClock final : public Clock {
 public:
  Time now() const override;
  bool sleep_until(Time t) override;
  bool sleep_until(Time t, const std::function<bool()>& wake_early) override;
  void poke() override;
  void interrupt() override;
  bool is_sim() const override { return true; }
  /// Advances the clock; a time that goes backwards (trace looped) is taken as is.
  void set(Time t);

 private:
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  Time now_{};
  bool interrupted_ = false;
};

}  // namespace ajar::runtime
