// Time as the runtime hands it to component cores: nanoseconds since the epoch of the deployment's
// Clock (wall time on hardware, sim time in emulation). Cores never read a system clock; they take
// `now` and `period` as arguments, so unit tests drive them with fixed steps.
#pragma once

#include <chrono>
#include <cstdint>

#include "builtin_interfaces/Time.h"

namespace ajar::runtime {

/// Tag type for time points of the deployment's Clock. It is never asked for now(): the Clock is.
struct ClockEpoch {
  using duration = std::chrono::nanoseconds;
  using rep = duration::rep;
  using period = duration::period;
  using time_point = std::chrono::time_point<ClockEpoch, duration>;
  static constexpr bool is_steady = false;
};

using Duration = std::chrono::nanoseconds;
using Time = ClockEpoch::time_point;

inline double to_seconds(Duration d) { return std::chrono::duration<double>(d).count(); }
inline double to_seconds(Time t) { return to_seconds(t.time_since_epoch()); }
inline Duration from_seconds(double s) {
  return std::chrono::duration_cast<Duration>(std::chrono::duration<double>(s));
}
inline Time time_from_seconds(double s) { return Time(from_seconds(s)); }

inline builtin_interfaces::msg::Time to_msg(Time t) {
  const int64_t ns = t.time_since_epoch().count();
  builtin_interfaces::msg::Time m;
  m.sec(static_cast<int32_t>(ns / 1000000000));
  m.nanosec(static_cast<uint32_t>(ns % 1000000000));
  return m;
}

inline Time from_msg(const builtin_interfaces::msg::Time& m) {
  return Time(Duration(static_cast<int64_t>(m.sec()) * 1000000000 + m.nanosec()));
}

}  // namespace ajar::runtime
