// ajar::runtime::SampleHold: "the newest sample stamped strictly before t", the rule that keeps a
// lockstep run the same whatever order one step's samples arrive in (issue 10).
#include <gtest/gtest.h>

#include "ajar/runtime/sample_hold.hpp"

using ajar::runtime::SampleHold;
using ajar::runtime::Time;
using ajar::runtime::time_from_seconds;

namespace {
Time ms(int m) { return time_from_seconds(m * 1e-3); }
}  // namespace

TEST(RuntimeSampleHold, BeforeSkipsTheSampleOfTheSameStep) {
  SampleHold<double> hold;
  hold.put(ms(1), 0.01);
  hold.put(ms(2), 0.02);
  // A trigger stamped 2 ms must not see the 2 ms sample: in another run it arrives after the trigger.
  ASSERT_NE(hold.before(ms(2)), nullptr);
  EXPECT_DOUBLE_EQ(*hold.before(ms(2)), 0.01);
  EXPECT_DOUBLE_EQ(*hold.before(ms(3)), 0.02);
  EXPECT_DOUBLE_EQ(*hold.at_or_before(ms(2)), 0.02);
}

TEST(RuntimeSampleHold, TheSameAnswerWhetherTheSameStepsSampleCameFirstOrNot) {
  SampleHold<double> early, late;
  early.put(ms(1), 1.0);
  late.put(ms(1), 1.0);
  early.put(ms(2), 2.0);              // the 2 ms sample before the 2 ms trigger ...
  const double* a = early.before(ms(2));
  const double* b = late.before(ms(2));  // ... and after it
  ASSERT_TRUE(a && b);
  EXPECT_EQ(*a, *b);
}

TEST(RuntimeSampleHold, NothingBeforeTheFirstSampleAndTheOldestGoes) {
  SampleHold<int, 3> hold;
  EXPECT_EQ(hold.before(ms(5)), nullptr);
  EXPECT_EQ(hold.latest(), nullptr);
  hold.put(ms(5), 5);
  EXPECT_EQ(hold.before(ms(5)), nullptr);  // only a sample of the trigger's own step
  for (int m = 6; m <= 9; ++m) hold.put(ms(m), m);
  EXPECT_EQ(*hold.latest(), 9);
  EXPECT_EQ(*hold.before(ms(9)), 8);
  EXPECT_EQ(hold.before(ms(7)), nullptr);  // 5 and 6 are gone: three kept
  EXPECT_EQ(*hold.at_or_before(ms(7)), 7);
  hold.clear();
  EXPECT_TRUE(hold.empty());
}
