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

Vector6 all(double v) {
  Vector6 x;
  x.fill(v);
  return x;
}

TEST(FtFilters, MovingAverageIsTheMeanOfTheLastWindowAndOfTheStartUp) {
  WrenchFilter avg(1, 4);  // median of 1 passes values through
  EXPECT_DOUBLE_EQ(avg.push(all(4.0))[0], 4.0);
  EXPECT_DOUBLE_EQ(avg.push(all(2.0))[1], 3.0);
  EXPECT_DOUBLE_EQ(avg.push(all(0.0))[2], 2.0);
  EXPECT_DOUBLE_EQ(avg.push(all(2.0))[3], 2.0);
  EXPECT_DOUBLE_EQ(avg.push(all(8.0))[5], 3.0);  // 2 0 2 8
}

TEST(FtFilters, MovingAverageDoesNotDriftOverAnHourAt1kHz) {
  WrenchFilter avg(1, 25);
  std::mt19937 rng(1);
  std::normal_distribution<double> noise(1000.0, 300.0);
  for (int i = 0; i < 3'600'000; ++i) avg.push(all(noise(rng)));
  Vector6 last{};
  for (int i = 0; i < 25; ++i) last = avg.push(all(0.1));
  EXPECT_NEAR(last[0], 0.1, 1e-12);
}

// Both median paths (sorting network up to 11, sliding sorted window above) against a brute
// force median + mean, axis by axis, with start-up and duplicates.
TEST(FtFilters, ChainMatchesBruteForceForShortAndLongWindows) {
  for (std::size_t mw : {1u, 2u, 4u, 7u, 11u, 12u, 15u}) {
    const std::size_t aw = 5;
    WrenchFilter filter(mw, aw);
    std::mt19937 rng(3);
    std::uniform_int_distribution<int> pick(-4, 4);
    std::vector<Vector6> raw, med;
    for (int i = 0; i < 300; ++i) {
      Vector6 x;
      for (auto& v : x) v = pick(rng) * 0.25;
      raw.push_back(x);
      Vector6 m;
      for (std::size_t a = 0; a < 6; ++a) {
        std::vector<double> w;
        for (std::size_t k = raw.size() > mw ? raw.size() - mw : 0; k < raw.size(); ++k) w.push_back(raw[k][a]);
        m[a] = brute_median(w);
      }
      med.push_back(m);
      const Vector6 y = filter.push(x);
      for (std::size_t a = 0; a < 6; ++a) {
        double sum = 0;
        std::size_t n = 0;
        for (std::size_t k = med.size() > aw ? med.size() - aw : 0; k < med.size(); ++k, ++n) sum += med[k][a];
        ASSERT_NEAR(y[a], sum / n, 1e-12) << "median window " << mw << " sample " << i << " axis " << a;
      }
    }
  }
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
  EXPECT_THROW(WrenchFilter(0, 25), std::invalid_argument);
  EXPECT_THROW(WrenchFilter(7, 0), std::invalid_argument);
}

}  // namespace
}  // namespace ajar::ft_sensor
