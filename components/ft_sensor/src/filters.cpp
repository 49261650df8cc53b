#include "ajar/ft_sensor/filters.hpp"

#include <stdexcept>

namespace ajar::ft_sensor {

namespace {
std::size_t checked_window(std::size_t window, const char* what) {
  if (window == 0) throw std::invalid_argument(std::string(what) + " window must be at least 1");
  return window;
}
}  // namespace

SlidingMedian::SlidingMedian(std::size_t window)
    : ring_(checked_window(window, "median")), sorted_(window) {}

void SlidingMedian::reset() {
  head_ = 0;
  count_ = 0;
}

double SlidingMedian::push(double value) {
  const std::size_t w = ring_.size();
  if (count_ < w) {
    // Filling: insertion into the sorted prefix.
    std::size_t i = count_;
    while (i > 0 && sorted_[i - 1] > value) {
      sorted_[i] = sorted_[i - 1];
      --i;
    }
    sorted_[i] = value;
    ring_[head_] = value;
    ++count_;
  } else {
    // Full: replace the oldest value in place and bubble it to its sorted position.
    const double old = ring_[head_];
    ring_[head_] = value;
    std::size_t i = 0;
    while (sorted_[i] != old) ++i;  // present by construction (finite inputs)
    if (value > old) {
      while (i + 1 < w && sorted_[i + 1] < value) {
        sorted_[i] = sorted_[i + 1];
        ++i;
      }
    } else {
      while (i > 0 && sorted_[i - 1] > value) {
        sorted_[i] = sorted_[i - 1];
        --i;
      }
    }
    sorted_[i] = value;
  }
  head_ = head_ + 1 == w ? 0 : head_ + 1;
  const std::size_t n = count_;
  return (n & 1u) ? sorted_[n / 2] : 0.5 * (sorted_[n / 2 - 1] + sorted_[n / 2]);
}

MovingAverage::MovingAverage(std::size_t window) : ring_(checked_window(window, "moving average")) {}

void MovingAverage::reset() {
  head_ = 0;
  count_ = 0;
  sum_ = 0.0;
}

double MovingAverage::push(double value) {
  const std::size_t w = ring_.size();
  if (count_ < w) {
    ++count_;
  } else {
    sum_ -= ring_[head_];
  }
  ring_[head_] = value;
  sum_ += value;
  head_ = head_ + 1 == w ? 0 : head_ + 1;
  if (head_ == 0) {
    // Exact sum once per window (one add per sample on average) bounds the drift of -= / +=.
    double exact = 0.0;
    for (std::size_t i = 0; i < count_; ++i) exact += ring_[i];
    sum_ = exact;
  }
  return sum_ / static_cast<double>(count_);
}

WrenchFilter::WrenchFilter(std::size_t median_window, std::size_t average_window)
    : median_{SlidingMedian(median_window), SlidingMedian(median_window), SlidingMedian(median_window),
              SlidingMedian(median_window), SlidingMedian(median_window), SlidingMedian(median_window)},
      average_{MovingAverage(average_window), MovingAverage(average_window),
               MovingAverage(average_window), MovingAverage(average_window),
               MovingAverage(average_window), MovingAverage(average_window)} {}

Vector6 WrenchFilter::push(const Vector6& raw) {
  Vector6 out;
  if (samples_ < span()) ++samples_;
  for (std::size_t a = 0; a < 6; ++a) out[a] = average_[a].push(median_[a].push(raw[a]));
  return out;
}

void WrenchFilter::reset() {
  for (auto& m : median_) m.reset();
  for (auto& a : average_) a.reset();
  samples_ = 0;
}

bool WrenchFilter::settled() const {
  // The average holds only full-window medians once average_window of them came after the
  // median window filled: median_window - 1 + average_window samples.
  return samples_ >= span();
}

std::size_t WrenchFilter::span() const { return median_[0].window() + average_[0].window() - 1; }

}  // namespace ajar::ft_sensor
