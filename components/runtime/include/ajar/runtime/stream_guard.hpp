// What a driver does with device samples whose stamps make no sense (README "Faults: ... a sensor
// that floods or sends nonsense"). No DDS; stamps in seconds of the device's clock (sim time in
// emulation). One guard per input stream, called once per sample before the sample is used:
//   kTake      use it
//   kRestart   stamped more than kRestartS before the last sample taken: the source started again
//              (a looped trace, a device reset); use it, the stream starts over from it
//   kStampBack stamped before the last sample taken, by at most kRestartS: out of order, or the
//              device's clock stepped back; drop it (the driver's last output stands)
//   kFlood     the stream comes faster than its nominal rate (a device set to 10 kHz, a bus
//              replaying twice, a loop): a sample stamped less than kMinInterval (3/4) of the
//              nominal period after the last one taken is dropped, so the outputs (and filters
//              whose windows count samples) stay within 4/3 of the nominal rate: a 10x flood of a
//              1 kHz stream comes out at 1.25 kHz. Jitter up to a quarter period is taken, and so
//              is a stream up to a third faster than nominal (a world whose step does not divide
//              the period, e.g. 30 Hz frames every 33 steps of 1 ms), or slower.
//              (A schedule that took samples exactly at the nominal rate dropped one frame in 50
//              of such a 30.3 Hz stream, which would change a lockstep run.)
// Counts what it dropped; should_log() says when to log a drop (the first, then every 1000th), so
// a broken bus does not flood the log either.
#pragma once

#include <cmath>
#include <cstdint>

namespace ajar::runtime {

class StreamGuard {
 public:
  enum class Verdict { kTake, kRestart, kStampBack, kFlood };
  static constexpr double kRestartS = 1.0;  // [s] further back than this is a new start, not disorder
  static constexpr double kMinInterval = 0.75;  // of the nominal period: closer is a flood

  /// `nominal_rate_hz` <= 0: no flood check (stamps only).
  explicit StreamGuard(double nominal_rate_hz = 0.0)
      : period_(nominal_rate_hz > 0.0 ? 1.0 / nominal_rate_hz : 0.0) {}

  Verdict check(double stamp_s) {
    if (!std::isfinite(stamp_s)) return drop(stamp_back_);
    if (!started_) return take(stamp_s);
    if (stamp_s < last_) {
      if (last_ - stamp_s > kRestartS) {
        ++restarts_;
        take(stamp_s);
        return Verdict::kRestart;
      }
      ++stamp_back_;
      return Verdict::kStampBack;
    }
    if (period_ > 0.0 && stamp_s - last_ < kMinInterval * period_) {
      ++flood_;
      return Verdict::kFlood;
    }
    return take(stamp_s);
  }

  std::uint64_t stamp_back_dropped() const { return stamp_back_; }
  std::uint64_t flood_dropped() const { return flood_; }
  std::uint64_t dropped() const { return stamp_back_ + flood_; }
  std::uint64_t restarts() const { return restarts_; }
  double last_taken() const { return last_; }
  double nominal_period() const { return period_; }
  /// Log the n-th drop of a kind (n counted from 1)? The first, then every 1000th.
  static bool should_log(std::uint64_t n) { return n % 1000 == 1; }

 private:
  Verdict take(double stamp_s) {
    started_ = true;
    last_ = stamp_s;
    return Verdict::kTake;
  }
  Verdict drop(std::uint64_t& counter) {
    ++counter;
    return Verdict::kStampBack;
  }

  double period_;
  bool started_ = false;
  double last_ = 0.0;
  std::uint64_t stamp_back_ = 0, flood_ = 0, restarts_ = 0;
};

}  // namespace ajar::runtime
