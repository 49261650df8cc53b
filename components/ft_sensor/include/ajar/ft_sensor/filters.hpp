// F/T filter chain of seed 000 section V: a median filter (window 7) removes outliers, then a
// moving average (window 25) removes noise; both windows configurable. Per axis, no allocation
// after construction, O(window) per sample, >= 1 million 6-axis samples/s on one core
// (tests/bench/bench_ft_filters.cpp).
// Start-up: until a window is full, each stage works on the samples it has (median of the n
// available, mean of the n available), so the first outputs are defined; settled() says when
// both windows are full. A step enters the median output after window/2 + 1 samples of the new
// value; the average then ramps over average_window samples.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

namespace ajar::ft_sensor {

// Fx Fy Fz [N], Tx Ty Tz [N m]
using Vector6 = std::array<double, 6>;

// Sliding median of one channel. Even windows (or an even count during start-up) give the mean
// of the two middle values. Inputs must be finite (FtProcessor drops non-finite samples).
class SlidingMedian {
 public:
  explicit SlidingMedian(std::size_t window);
  double push(double value);
  void reset();
  std::size_t window() const { return ring_.size(); }
  std::size_t count() const { return count_; }

 private:
  std::vector<double> ring_;    // arrival order, oldest at head_ once full
  std::vector<double> sorted_;  // the same values, ascending (first count_ entries)
  std::size_t head_ = 0;
  std::size_t count_ = 0;
};

// Moving average of one channel. The running sum is recomputed from the window each time the
// ring wraps, so rounding does not accumulate over hours at 1 kHz.
class MovingAverage {
 public:
  explicit MovingAverage(std::size_t window);
  double push(double value);
  void reset();
  std::size_t window() const { return ring_.size(); }
  std::size_t count() const { return count_; }

 private:
  std::vector<double> ring_;
  std::size_t head_ = 0;
  std::size_t count_ = 0;
  double sum_ = 0.0;
};

// Median then moving average on the 6 axes.
class WrenchFilter {
 public:
  WrenchFilter(std::size_t median_window, std::size_t average_window);
  Vector6 push(const Vector6& raw);
  void reset();
  bool settled() const;
  // Samples a raw value influences the output for: median_window + average_window - 1.
  std::size_t span() const;

 private:
  std::array<SlidingMedian, 6> median_;
  std::array<MovingAverage, 6> average_;
  std::size_t samples_ = 0;  // pushed since reset, saturating at span()
};

}  // namespace ajar::ft_sensor
