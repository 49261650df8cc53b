// What a shipped golden trace (hw_emulators/traces/*.mcap) keeps of a recorded run, so each stays
// a few MB: every device sample (hw/*: the drivers' inputs, at their full rates, 1 kHz F/T
// included), every task and perception sample, and the drivers' outputs, except that the F/T
// driver's three 1 kHz outputs (ft/wrench, ft/wrench_world, ft/status) are kept at 100 Hz: the
// output of every tenth raw sample, the one whose stamp starts a 10 ms period of sim time. Noisy
// doubles at 1 kHz hardly compress (4 channels were 9 of the 15 MB of a door run); the driver
// still filters every raw sample in a replay, and the golden test compares the outputs it keeps.
// Used by the recorder of the traces (ajar_trace_world) and by the golden test's regeneration
// (AJAR_REGENERATE_GOLDEN=1), so both write the same sampling.
#pragma once

#include <cstdint>
#include <cstring>
#include <string_view>

namespace ajar::trace {

// The stamp of a sample whose first member is a builtin_interfaces/Time (or a std_msgs/Header):
// CDR with its 4-byte encapsulation header, then int32 sec, uint32 nanosec. 0 if too short.
inline uint64_t leading_stamp_ns(const uint8_t* cdr, uint64_t size) {
  if (size < 12) return 0;
  int32_t sec = 0;
  uint32_t nsec = 0;
  std::memcpy(&sec, cdr + 4, 4);
  std::memcpy(&nsec, cdr + 8, 4);
  return static_cast<uint64_t>(sec) * 1000000000ull + nsec;
}

constexpr uint64_t kGoldenFtOutputPeriodNs = 10'000'000;  // 100 Hz of sim time
constexpr uint64_t kGoldenFtRawPeriodNs = 1'000'000;      // the 1 kHz raw period it is cut from

// Whether a golden trace keeps a sample of `topic` (channel name, "/ft/wrench") with this stamp.
inline bool golden_keeps(std::string_view topic, uint64_t stamp_ns) {
  if (topic == "/ft/wrench" || topic == "/ft/wrench_world" || topic == "/ft/status") {
    return stamp_ns % kGoldenFtOutputPeriodNs < kGoldenFtRawPeriodNs;
  }
  return true;
}

}  // namespace ajar::trace
