// What the F/T node says about its hardware device in the log, throttled so a failing device at
// 1 kHz cannot flood it (used by the node's device thread only, no locking):
//   lost packets   one warning per second with losses: lost in that second, and since start
//                  "lost since start: L of N sent (P %)" (N = received + lost); an info line
//                  when duplicated / reordered packets or non-record datagrams were dropped
//   silence        before the first sample: a warning every 5 s ("no answer yet"); after it, an
//                  error once when no sample came for the timeout (outputs stop), a warning
//                  every 5 s while it lasts, an info line when samples come again
//   rate           a warning once when the device streams 20 % off rate_hz (the filter windows
//                  count samples); expected_rate_hz 0: no check
//   failures       a record the device marks as faulty or a socket error: the first of each
//                  kind of message, then every 1000th
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

#include "ajar/ft_sensor/device.hpp"

namespace spdlog { class logger; }

namespace ajar::ft_sensor {

class DeviceReport {
 public:
  using Steady = std::chrono::steady_clock;
  DeviceReport(std::string device, double expected_rate_hz, std::chrono::milliseconds timeout)
      : device_(std::move(device)), expected_rate_hz_(expected_rate_hz), timeout_(timeout) {}

  void sample(Steady::time_point now, const WrenchReading& reading, const DeviceCounters& counters, spdlog::logger& log);
  void silent(Steady::time_point now, spdlog::logger& log);
  void failure(const std::string& error, spdlog::logger& log);

 private:
  std::string device_;
  double expected_rate_hz_;
  std::chrono::milliseconds timeout_;
  bool started_ = false;
  bool silent_ = false;
  Steady::time_point silent_since_{}, silent_reported_{};
  Steady::time_point window_start_{};
  std::uint64_t window_samples_ = 0, window_lost_ = 0;
  std::uint64_t reported_out_of_order_ = 0, reported_malformed_ = 0;
  bool rate_checked_ = false;
  std::string last_failure_;
  std::uint64_t failures_ = 0;
};

}  // namespace ajar::ft_sensor
