// StreamGuard (ajar/runtime/stream_guard.hpp): what a driver takes of a device stream whose stamps
// make no sense (out of order, a restart) or that floods (README "Faults").
#include "ajar/runtime/stream_guard.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace ajar::runtime {
namespace {

using V = StreamGuard::Verdict;

TEST(StreamGuard, OutOfOrderIsDroppedAFarStepBackIsARestart) {
  StreamGuard g(1000.0);
  EXPECT_EQ(g.check(10.000), V::kTake);
  EXPECT_EQ(g.check(10.001), V::kTake);
  EXPECT_EQ(g.check(10.0005), V::kStampBack);  // before the last taken
  EXPECT_EQ(g.check(std::nan("")), V::kStampBack);
  EXPECT_EQ(g.check(10.002), V::kTake);
  EXPECT_EQ(g.stamp_back_dropped(), 2u);
  EXPECT_EQ(g.check(2.0), V::kRestart);  // 8 s back: a looped trace
  EXPECT_EQ(g.check(2.001), V::kTake);
  EXPECT_EQ(g.restarts(), 1u);
}

TEST(StreamGuard, ATenfoldFloodIsTakenAtMostAtFourThirdsOfTheRate) {
  StreamGuard g(1000.0);
  int taken = 0;
  for (int i = 0; i < 10000; ++i) taken += g.check(1.0 + i * 1e-4) == V::kTake;  // 1 s at 10 kHz
  EXPECT_LE(taken, 1334);
  EXPECT_GE(taken, 1000);
  EXPECT_EQ(g.flood_dropped(), static_cast<uint64_t>(10000 - taken));
  EXPECT_TRUE(StreamGuard::should_log(1));
  EXPECT_FALSE(StreamGuard::should_log(2));
  EXPECT_TRUE(StreamGuard::should_log(1001));
}

// What the world sends: 30 Hz frames every 33 steps of 1 ms (30.3 Hz), 1 kHz with a quarter period
// of jitter, and a slower stream, all taken whole; a lockstep run must not lose one.
TEST(StreamGuard, NominalStreamsAreTakenWhole) {
  StreamGuard frames(30.0), jittery(1000.0), slow(100.0);
  for (int i = 0; i < 3000; ++i) {
    ASSERT_EQ(frames.check(i * 0.033), V::kTake) << i;
    ASSERT_EQ(jittery.check(i * 1e-3 + (i % 2 ? 0.12e-3 : -0.12e-3)), V::kTake) << i;
    ASSERT_EQ(slow.check(i * 0.02), V::kTake) << i;
  }
  StreamGuard unchecked(0.0);
  EXPECT_EQ(unchecked.check(1.0), V::kTake);
  EXPECT_EQ(unchecked.check(1.0), V::kTake);  // no rate: duplicates pass, only order is judged
}

}  // namespace
}  // namespace ajar::runtime
