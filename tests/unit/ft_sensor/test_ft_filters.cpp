// Median (7) then moving average (25), seed 000 section V: outliers vanish, a step ramps.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "ajar/ft_sensor/filters.hpp"

namespace ajar::ft_sensor {
namespace {

double brute_median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return (n % 2) ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

TEST(FtFilters, SlidingMedianMatchesBruteForceIncludingDuplicatesAndStartUp) {
  for (std::size_t window : {1u, 2u, 6u, 7u, 25u}) {
    SlidingMedian median(window);
    std::mt19937 rng(42);
    std::uniform_int_distribution<int> pick(-5, 5);  // many duplicates
    std::vector<double> history;
    for (int i = 0; i < 500; ++i) {
      const double v = pick(rng) * 0.5;
      history.push_back(v);
      const std::size_t n = std::min(history.size(), window);
      const std::vector<double> last(history.end() - static_cast<long>(n), history.end());
      ASSERT_DOUBLE_EQ(median.push(v), brute_median(last)) << "window " << window << " i " << i;
    }
  }
}

TEST(FtFilters, MedianOfSevenRemovesUpToThreeConsecutiveOutliers) {
  SlidingMedian median(7);
  for (int i = 0; i < 7; ++i) median.push(1.0);
  EXPECT_EQ(median.push(100.0), 1.0);
  EXPECT_EQ(median.push(-50.0), 1.0);
  EXPECT_EQ(median.push(100.0), 1.0);
  EXPECT_EQ(median.push(1.0), 1.0);
  for (int i = 0; i < 7; ++i) median.push(1.0);
  // Four in a row are no longer outliers: the fourth one passes.
  median.push(9.0);
  median.push(9.0);
  EXPECT_EQ(median.push(9.0), 1.0);
  EXPECT_EQ(median.push(9.0), 9.0);
}

TEST(FtFilters, MovingAverageIsTheMeanOfTheLastWindowAndOfTheStartUp) {
  MovingAverage avg(4);
  EXPECT_DOUBLE_EQ(avg.push(4.0), 4.0);
  EXPECT_DOUBLE_EQ(avg.push(2.0), 3.0);
  EXPECT_DOUBLE_EQ(avg.push(0.0), 2.0);
  EXPECT_DOUBLE_EQ(avg.push(2.0), 2.0);
  EXPECT_DOUBLE_EQ(avg.push(8.0), 3.0);  // 2 0 2 8
}

TEST(FtFilters, MovingAverageDoesNotDriftOverAnHourAt1kHz) {
  MovingAverage avg(25);
  std::mt19937 rng(1);
  std::normal_distribution<double> noise(1000.0, 300.0);
  for (int i = 0; i < 3'600'000; ++i) avg.push(noise(rng));
  double last = 0.0;
  for (int i = 0; i < 25; ++i) last = avg.push(0.1);
  EXPECT_NEAR(last, 0.1, 1e-12);
}

// Step 0 -> 1 at sample k on a settled chain (median 7, average 25): the median passes it 3
// samples late (4 of 7 new values), then the average ramps (j + 1) / 25 over 25 samples.
TEST(FtFilters, StepThroughTheChainRampsAfterTheMedianDelay) {
  WrenchFilter filter(7, 25);
  Vector6 zero{}, step;
  step.fill(1.0);
  step[5] = -2.0;  // each axis on its own
  for (int i = 0; i < 100; ++i) filter.push(zero);
  ASSERT_TRUE(filter.settled());
  std::vector<Vector6> out;
  for (int i = 0; i < 40; ++i) out.push_back(filter.push(step));
  for (int i = 0; i < 3; ++i) EXPECT_DOUBLE_EQ(out[i][0], 0.0) << i;
  for (int j = 0; j < 25; ++j) {
    EXPECT_NEAR(out[3 + j][0], (j + 1) / 25.0, 1e-12) << j;
    EXPECT_NEAR(out[3 + j][5], -2.0 * (j + 1) / 25.0, 1e-12) << j;
  }
  EXPECT_NEAR(out[39][2], 1.0, 1e-12);
}

TEST(FtFilters, SingleOutlierNeverReachesTheOutput) {
  WrenchFilter filter(7, 25);
  Vector6 base = {1.0, -2.0, 3.0, 0.1, -0.2, 0.3};
  for (int i = 0; i < 60; ++i) filter.push(base);
  Vector6 spike = base;
  spike[2] = 500.0;
  spike[4] = -40.0;
  Vector6 y = filter.push(spike);
  for (int i = 0; i < 40; ++i) {
    for (std::size_t a = 0; a < 6; ++a) ASSERT_NEAR(y[a], base[a], 1e-12) << "axis " << a << " i " << i;
    y = filter.push(base);
  }
}

TEST(FtFilters, SettlesAfterMedianPlusAverageMinusOneSamples) {
  WrenchFilter filter(7, 25);
  EXPECT_EQ(filter.span(), 31u);
  for (int i = 0; i < 30; ++i) {
    filter.push(Vector6{});
    EXPECT_FALSE(filter.settled()) << i;
  }
  filter.push(Vector6{});
  EXPECT_TRUE(filter.settled());
  filter.reset();
  EXPECT_FALSE(filter.settled());
}

TEST(FtFilters, ZeroWindowIsRejected) {
  EXPECT_THROW(SlidingMedian(0), std::invalid_argument);
  EXPECT_THROW(MovingAverage(0), std::invalid_argument);
}

}  // namespace
}  // namespace ajar::ft_sensor
