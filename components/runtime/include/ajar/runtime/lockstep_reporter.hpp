// Tells the emulated world what this component has done, so the world steps past sim time t only
// when every sim-time component has finished its work for t (lockstep emulation, issue 10).
//
// Topic: out `sim/lockstep` ajar::msg::LockstepReport, QoS profile "lockstep" (reliable, keep
// last 1: only the latest report matters). A report holds whether the component is active, the
// sim time of its next periodic step or timer, how many jobs its own worker threads hold, and its
// endpoints' progress (ajar/runtime/progress.hpp). Reports go out on a thread of their own: the
// changes are noticed on DDS listener threads, which must not write to DDS while they hold
// Fast DDS's locks, and a burst of changes (a callback per topic) leaves as one report.
// ajar::sim::LockstepBarrier (hw_emulators/sim) is the reader that judges them.
#pragma once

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
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  bool dirty_ = true;
  bool stopping_ = false;
  uint64_t sent_ = 0;
  std::thread thread_;
};

}  // namespace ajar::runtime
