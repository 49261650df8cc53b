// camera/points rate from frame stamps: 30 Hz in, 5 Hz out takes every 6th frame, with jitter.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "ajar/camera/rate_divider.hpp"

namespace ajar::camera {
namespace {

constexpr std::int64_t kFramePeriodNs = 33'333'333;  // 30 Hz

std::vector<int> taken_frames(RateDivider& divider, int frames, std::int64_t jitter_ns) {
  std::vector<int> taken;
  for (int i = 0; i < frames; ++i) {
    const std::int64_t jitter = (i % 2 == 0 ? 1 : -1) * jitter_ns;  // alternating early / late
    if (divider.take(1'000'000'000 + i * kFramePeriodNs + jitter)) taken.push_back(i);
  }
  return taken;
}

TEST(RateDivider, ThirtyToFiveHertzTakesEverySixthFrame) {
  RateDivider divider(5.0);
  const std::vector<int> taken = taken_frames(divider, 90, 0);
  ASSERT_EQ(taken.size(), 15u);
  for (std::size_t i = 0; i < taken.size(); ++i) EXPECT_EQ(taken[i], static_cast<int>(6 * i));
}

TEST(RateDivider, JitterDoesNotChangeTheRate) {
  RateDivider divider(5.0);
  EXPECT_EQ(taken_frames(divider, 90, 3'000'000).size(), 15u);  // +-3 ms
}

TEST(RateDivider, ZeroRateTakesEveryFrame) {
  RateDivider divider(0.0);
  EXPECT_EQ(taken_frames(divider, 10, 0).size(), 10u);
}

TEST(RateDivider, RestartsAfterAGapOrAClockJumpBack) {
  RateDivider divider(5.0);
  EXPECT_TRUE(divider.take(0));
  EXPECT_FALSE(divider.take(100'000'000));
  EXPECT_TRUE(divider.take(5'000'000'000));    // 5 s gap: taken, schedule restarts here
  EXPECT_FALSE(divider.take(5'100'000'000));
  EXPECT_TRUE(divider.take(5'200'000'000));
  EXPECT_TRUE(divider.take(1'000'000'000));    // sim time reset: taken at once
  EXPECT_FALSE(divider.take(1'033'000'000));
}

}  // namespace
}  // namespace ajar::camera
