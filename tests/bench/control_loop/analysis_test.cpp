// bench_control_loop's rules (analysis.hpp) on hand-made records: which planner step and which
// torque command a raw F/T sample is traced to, and what counts as a missed EPC period.
#include "analysis.hpp"

#include <gtest/gtest.h>

namespace {

using namespace ajar::bench::control_loop;

constexpr int64_t kMs = 1'000'000;  // ns

Sample at(int64_t stamp, int64_t written, int64_t received, uint64_t sequence, uint64_t step = 0) {
  Sample s;
  s.stamp = stamp;
  s.written = written;
  s.received = received;
  s.sequence = sequence;
  s.step = step;
  return s;
}

// World steps at k ms (state and raw F/T stamped k ms, raw written at k ms + 10 us); the arm
// answers each at k ms + 50 us; planner steps begin at 5 and 25 ms.
Recording world(int steps) {
  Recording r;
  for (int k = 0; k < steps; ++k) {
    r.raw.push_back(at(k * kMs, k * kMs + 10'000, k * kMs + 20'000, static_cast<uint64_t>(k + 1)));
    r.torque.push_back(at(k * kMs, k * kMs + 50'000, k * kMs + 60'000, static_cast<uint64_t>(k + 1), static_cast<uint64_t>(k)));
  }
  r.ep.push_back(at(5 * kMs, 5 * kMs + 20'000, 5 * kMs + 100'000, 1));
  r.ep.push_back(at(25 * kMs, 25 * kMs + 20'000, 25 * kMs + 100'000, 2));
  return r;
}

TEST(ControlLoopAnalysis, ARawSampleIsTracedThroughTheFirstPlannerStepAfterItsWrenchArrived) {
  Recording r = world(30);
  // The F/T driver's wrench of raw sample 0 arrives at 0.6 ms; of raw sample 4 at 5.05 ms, after
  // the step of 5 ms began: that one waits for the step of 25 ms.
  r.wrench.push_back(at(0, 500'000, 600'000, 1));
  r.wrench.push_back(at(4 * kMs, 4 * kMs + 500'000, 5 * kMs + 50'000, 2));
  const ControlLoop c = control_loop(r);
  ASSERT_EQ(c.per_sample.count, 2u);
  // Raw 0 (written 0.01 ms) -> EP of 5 ms (arrives at the arm 5.1 ms) -> the torque written at
  // 6.05 ms (the first after 5.1): 6.04 ms. Raw 4 (4.01) -> EP of 25 ms -> torque 26.05: 22.04 ms.
  EXPECT_NEAR(c.per_sample.p50, 6.04, 1e-9);
  EXPECT_NEAR(c.per_sample.max, 22.04, 1e-9);
  // Taking each arrival at its write (no transit), raw 4's wrench (written 4.5 ms) makes the step
  // of 5 ms, and the EP (written 5.02 ms) the torque of 5.05 ms: 1.04 ms.
  EXPECT_NEAR(c.per_sample_at_write.p50, 1.04, 1e-9);
  EXPECT_EQ(c.raw_without_wrench, 28u);  // the raw samples whose wrench is not in the record
  // Per planner step: the step of 5 ms had raw 0's wrench as its newest (raw 4's came later).
  ASSERT_EQ(c.freshest.count, 2u);
  EXPECT_NEAR(c.freshest.p50, 6.04, 1e-9);
}

TEST(ControlLoopAnalysis, EpcPeriodsCountUnansweredAndLateStepsAndLeaveOutWhatTheBenchLost) {
  Recording r = world(10);
  // Step 3 unanswered: the arm's next answer (its next sequence number) is for step 4.
  r.torque.erase(r.torque.begin() + 3);
  for (size_t i = 3; i < r.torque.size(); ++i) --r.torque[i].sequence;
  // Step 6 answered late: at 7.2 ms, after the world wrote step 7's raw F/T (7.01 ms).
  for (Sample& t : r.torque) {
    if (t.step == 6) t.written = 7 * kMs + 200'000;
  }
  // The bench missed the answer to step 8 (a sequence gap): the periods around it are left out.
  for (size_t i = 0; i < r.torque.size(); ++i) {
    if (r.torque[i].step == 8) {
      r.torque.erase(r.torque.begin() + static_cast<long>(i));
      break;
    }
  }
  const EpcLoop e = epc_loop(r, 1.0);
  EXPECT_EQ(e.unanswered, 1u);
  EXPECT_EQ(e.late, 1u);
  EXPECT_EQ(e.bench_lost, 1u);
  // Judged pairs: 0-1, 1-2, 2-4 (2 steps), 4-5, 5-6, 6-7; 8 in (7-9 left out).
  EXPECT_EQ(e.world_steps, 7u);
  EXPECT_NEAR(e.missed_percent, 100.0 * 2 / 7, 1e-9);
  EXPECT_EQ(e.period.count, 6u);
  EXPECT_NEAR(e.period.max, 2.15, 1e-9);  // 5 -> 6: 5.05 ms -> 7.2 ms (2 -> 4 is 2 ms)
  EXPECT_NEAR(e.jitter.max, 1.15, 1e-9);  // that one, and 6 -> 7 (-0.15 ms: answers out of step)
  EXPECT_NEAR(e.world_jitter.max, 0.0, 1e-9);  // the world's writes 1 ms apart
}

TEST(ControlLoopAnalysis, PercentilesAreNearestRank) {
  std::vector<double> v;
  for (int i = 1; i <= 200; ++i) v.push_back(i);
  const Percentiles p = percentiles(v);
  EXPECT_EQ(p.p50, 100);
  EXPECT_EQ(p.p99, 198);
  EXPECT_EQ(p.max, 200);
  EXPECT_EQ(percentiles({}).count, 0u);
}

}  // namespace
