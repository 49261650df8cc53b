#include "ajar/runtime/clock.hpp"

namespace ajar::runtime {

Time WallClock::now() const {
  return Time(std::chrono::duration_cast<Duration>(std::chrono::system_clock::now().time_since_epoch()));
}

bool WallClock::sleep_until(Time t) {
  // Convert the target to the steady clock once, so a system clock jump cannot stall the loop.
  const auto steady_target = std::chrono::steady_clock::now() + (t - now());
  std::unique_lock<std::mutex> lock(mutex_);
  cv_.wait_until(lock, steady_target, [&] { return interrupted_; });
  return !interrupted_;
}

bool WallClock::sleep_until(Time t, const std::function<bool()>& wake_early) {
  const auto steady_target = std::chrono::steady_clock::now() + (t - now());
  std::unique_lock<std::mutex> lock(mutex_);
  cv_.wait_until(lock, steady_target, [&] { return interrupted_ || wake_early(); });
  return !interrupted_;
}

void WallClock::poke() {
  std::lock_guard<std::mutex> lock(mutex_);
  cv_.notify_all();
}

void WallClock::interrupt() {
  std::lock_guard<std::mutex> lock(mutex_);
  interrupted_ = true;
  cv_.notify_all();
}

Time SimClock::now() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return now_;
}

bool SimClock::sleep_until(Time t) {
  std::unique_lock<std::mutex> lock(mutex_);
  cv_.wait(lock, [&] { return interrupted_ || now_ >= t; });
  return !interrupted_;
}

bool SimClock::sleep_until(Time t, const std::function<bool()>& wake_early) {
  std::unique_lock<std::mutex> lock(mutex_);
  cv_.wait(lock, [&] { return interrupted_ || now_ >= t || wake_early(); });
  return !interrupted_;
}

void SimClock::poke() {
  std::lock_guard<std::mutex> lock(mutex_);
  cv_.notify_all();
}

void SimClock::interrupt() {
  std::lock_guard<std::mutex> lock(mutex_);
  interrupted_ = true;
  cv_.notify_all();
}

void SimClock::set(Time t) {
  std::lock_guard<std::mutex> lock(mutex_);
  now_ = t;
  cv_.notify_all();
}

}  // namespace ajar::runtime
