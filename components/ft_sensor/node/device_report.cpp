#include "device_report.hpp"

#include <spdlog/spdlog.h>

#include <cmath>

namespace ajar::ft_sensor {

namespace {
double seconds(std::chrono::steady_clock::duration d) { return std::chrono::duration<double>(d).count(); }
}  // namespace

void DeviceReport::sample(Steady::time_point now, const WrenchReading& reading, const DeviceCounters& c,
                          spdlog::logger& log) {
  if (silent_ && started_) {
    log.info("{}: samples again after {:.2f} s of silence (streaming requested {} times)", device_,
             seconds(now - silent_since_), c.restarts);
    silent_ = false;
    window_start_ = now;  // the silence is not part of the rate
    window_samples_ = window_lost_ = 0;
  }
  if (!started_) {
    started_ = true;
    silent_ = false;
    window_start_ = now;
    log.info("{}: first sample", device_);
  }
  ++window_samples_;
  window_lost_ += reading.lost_before;
  const double span = seconds(now - window_start_);
  if (span < 1.0) return;
  if (window_lost_ > 0) {
    const std::uint64_t sent = c.readings + c.bad_status + c.lost;
    log.warn("{}: {} packets lost in the last {:.1f} s ({} received); lost since start: {} of {} sent ({:.2f} %). "
             "Check the cabling and that nothing else loads the link",
             device_, window_lost_, span, window_samples_, c.lost, sent, sent ? 100.0 * c.lost / sent : 0.0);
  }
  if (c.out_of_order != reported_out_of_order_ || c.malformed != reported_malformed_) {
    // A duplicated start request (sent again while the box was not answering yet) makes the box
    // number its stream from 1 again: a packet or two from behind, not a loss.
    log.info("{}: dropped since start: {} packets duplicated or from behind, {} datagrams that were not a record",
             device_, c.out_of_order, c.malformed);
    reported_out_of_order_ = c.out_of_order;
    reported_malformed_ = c.malformed;
  }
  if (!rate_checked_ && expected_rate_hz_ > 0) {
    rate_checked_ = true;
    const double rate = (window_samples_ + window_lost_) / span;
    if (std::fabs(rate - expected_rate_hz_) > 0.2 * expected_rate_hz_) {
      log.warn("{}: the device streams at {:.0f} Hz but rate_hz is {:.0f}: set the box's RDT output rate or "
               "rate_hz so they agree (the filter windows count samples)", device_, rate, expected_rate_hz_);
    }
  }
  window_start_ = now;
  window_samples_ = window_lost_ = 0;
}

void DeviceReport::silent(Steady::time_point now, spdlog::logger& log) {
  if (!started_) {  // still starting: the box may come up after the driver
    if (!silent_ || seconds(now - silent_reported_) >= 5.0) {
      log.warn("{}: no answer yet ({} ms without a sample); requesting streaming again every {} ms", device_,
               timeout_.count(), timeout_.count());
      silent_reported_ = now;
    }
    silent_ = true;
    silent_since_ = now;
    return;
  }
  if (!silent_) {
    silent_ = true;
    silent_since_ = silent_reported_ = now;
    log.error("{}: silent, no sample for {} ms: F/T outputs stopped (consumers of ft/wrench and ft/wrench_world "
              "miss their deadline and hold); requesting streaming again every {} ms. Check the box's power, "
              "cable and address", device_, timeout_.count(), timeout_.count());
    return;
  }
  if (seconds(now - silent_reported_) >= 5.0) {
    silent_reported_ = now;
    log.warn("{}: still silent after {:.1f} s", device_, seconds(now - silent_since_));
  }
}

void DeviceReport::failure(const std::string& error, spdlog::logger& log) {
  if (error != last_failure_ || failures_ % 1000 == 0) {
    log.error("{} ({} device failures so far)", error, failures_ + 1);
    last_failure_ = error;
  }
  ++failures_;
}

}  // namespace ajar::ft_sensor
