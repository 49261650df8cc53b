#include <gtest/gtest.h>

#include <thread>

#include "ajar/runtime/clock.hpp"

using ajar::runtime::SimClock;
using ajar::runtime::time_from_seconds;

TEST(RuntimeClock, SimClockSleeperWakesWhenTimeReachesTarget) {
  SimClock clock;
  std::atomic<bool> woke{false};
  std::thread sleeper([&] {
    EXPECT_TRUE(clock.sleep_until(time_from_seconds(2.0)));
    woke = true;
  });
  clock.set(time_from_seconds(1.0));
  EXPECT_EQ(clock.now(), time_from_seconds(1.0));
  EXPECT_FALSE(woke.load());  // 1 s < 2 s: the sleeper cannot have returned
  clock.set(time_from_seconds(2.5));
  sleeper.join();
  EXPECT_TRUE(woke.load());
}

TEST(RuntimeClock, InterruptReleasesSleepers) {
  SimClock clock;
  std::thread sleeper([&] { EXPECT_FALSE(clock.sleep_until(time_from_seconds(100.0))); });
  clock.interrupt();
  sleeper.join();
}

TEST(RuntimeClock, WallClockSleepsUntilTarget) {
  ajar::runtime::WallClock clock;
  const auto target = clock.now() + std::chrono::milliseconds(20);
  EXPECT_TRUE(clock.sleep_until(target));
  EXPECT_GE(clock.now(), target);
}
