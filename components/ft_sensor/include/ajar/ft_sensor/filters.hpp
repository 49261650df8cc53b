// F/T filter chain of seed 000 section V: a median filter (window 7) removes outliers, then a
// moving average (window 25) removes noise; both windows configurable. No allocation after
// construction; >= 1 million 6-axis samples/s on one core (tests/bench/bench_ft_filters.cpp).
// Start-up: until a window is full, each stage works on the samples it has (median of the n
// available, mean of the n available), so the first outputs are defined; settled() says when
// every output comes from full windows. A step enters the median output after window/2 + 1
// samples of the new value; the average then ramps over average_window samples.
// Even windows (or an even count during start-up) give the mean of the two middle values.
// Inputs must be finite (FtProcessor drops non-finite samples before they get here).
#pragma once

#include <array>
#include <cstddef>
#include <vector>

namespace ajar::ft_sensor {

// Fx Fy Fz [N], Tx Ty Tz [N m]
using Vector6 = std::array<double, 6>;

// Sliding median of one channel for long windows: a sorted copy of the window is kept and the
// oldest value is replaced in place, O(window) per sample.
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

// Median then moving average on the 6 axes.
class WrenchFilter {
 public:
  // Windows up to this length use a branchless sorting network over the 6 axes at once (the data
  // dependent branches of SlidingMedian cost more than the comparisons for short windows).
  static constexpr std::size_t kNetworkMedianMax = 11;

  WrenchFilter(std::size_t median_window, std::size_t average_window);
  Vector6 push(const Vector6& raw);
  void reset();
  bool settled() const { return samples_ >= span(); }
  // Samples a raw value influences the output for: median_window + average_window - 1.
  std::size_t span() const { return median_window_ + average_window_ - 1; }

 private:
  Vector6 median_network(const Vector6& raw);
  Vector6 median_sliding(const Vector6& raw);
  Vector6 average(const Vector6& value);

  std::size_t median_window_;
  std::size_t average_window_;
  std::vector<Vector6> median_ring_;  // network path: last median_window_ raw samples
  std::size_t median_head_ = 0;
  std::size_t median_count_ = 0;
  std::vector<SlidingMedian> sliding_;  // long windows: one per axis
  std::vector<Vector6> average_ring_;
  std::size_t average_head_ = 0;
  std::size_t average_count_ = 0;
  Vector6 sum_{};
  std::size_t samples_ = 0;  // pushed since reset, saturating at span()
};

}  // namespace ajar::ft_sensor
