// Tells the emulated world what this component has done, so the world steps past sim time t only
// when every sim-time component has finished its work for t (lockstep emulation, issue 10).
//
// Topic: out `sim/lockstep` ajar::msg::LockstepReport, QoS profile "lockstep" (reliable, keep
// last 1: only the latest report matters). A report holds whether the component is active, the
// sim time of its next periodic step or timer, how many jobs its own worker threads hold, and its
// endpoints' progress (ajar/runtime/progress.hpp). A change seen after a reader's callbacks, a
// periodic step or a timer is reported at once on that thread (report_now: every thread hop is
// on the world's critical path, one per component and step); a change seen inside Fast DDS's
// matching callbacks, which may hold an endpoint's lock, goes out on the reporter's own thread.
// ajar::sim::LockstepBarrier (hw_emulators/sim) is the reader that judges them.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "ajar/runtime/progress.hpp"

namespace ajar::runtime {

class Participant;
class WriterBase;

class LockstepReporter {
 public:
  struct State {
    bool active = false;
    int64_t next_wake_ns = kNoWake;
    uint32_t busy = 0;
    uint64_t generation = 0;  // changes with each of the above (a consistent snapshot is retried)
  };
  using StateFn = std::function<State()>;

  /// Creates the report writer on `topic` with QoS `profile` and starts the reporting thread.
  LockstepReporter(Participant& participant, std::string component, const std::string& topic,
                   const std::string& profile, StateFn state);
  ~LockstepReporter();
  LockstepReporter(const LockstepReporter&) = delete;
  LockstepReporter& operator=(const LockstepReporter&) = delete;

  /// Something changed: a report follows (at once, on the reporting thread). Never blocks.
  void notify();
  /// Something changed: reports it on this thread (waits for a report being sent elsewhere).
  void report_now();
  /// Off: nothing more is reported (the world, which judges the reports, does not report to itself).
  void disable();
  /// The report as it would be sent now.
  ComponentProgress snapshot() const;
  /// Reports sent so far (tests).
  uint64_t reports_sent() const;

 private:
  void run();

  Participant& participant_;
  std::string component_;
  StateFn state_;
  std::shared_ptr<WriterBase> writer_;
  std::function<void(const ComponentProgress&, uint64_t)> publish_;
  void publish_if_changed();  // under publish_mutex_

  std::mutex publish_mutex_;
  ComponentProgress last_;
  bool have_last_ = false;
  std::atomic<bool> enabled_{true};
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  bool dirty_ = true;
  bool stopping_ = false;
  uint64_t sent_ = 0;
  std::thread thread_;
};

}  // namespace ajar::runtime
