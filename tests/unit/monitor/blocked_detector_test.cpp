// BlockedDetector alone: travel and |F| in OPEN at 100 Hz. Defaults: 0.5 s window, full at 0.9 of
// it, less than 5 mm progress, at least 25 N having risen by 2 N, after 5 cm of motion.
#include <gtest/gtest.h>

#include "ajar/monitor/detectors/blocked.hpp"

namespace ajar::monitor {
namespace {

struct Door {
  BlockedDetector d{MonitorSettings{}};
  TaskView t;
  int k = 0;  // time = k * 10 ms
  int raised = 0;
  int first_raised = -1;  // k of the first report
  std::optional<Finding> first;

  Door() { t.phase = Phase::kOpen; }
  bool step(double travel, double force) {
    t.travel = travel;
    auto f = d.step(t, force, k * 0.01);
    if (f && !first) {
      first = f;
      first_raised = k;
    }
    raised += f.has_value();
    ++k;
    return f.has_value();
  }
  // Opens to 0.1 m at `opening` [N], then stands still at `force` for 1 s.
  void open_and_stop(double force, double opening = 10.0) {
    for (int i = 0; i < 50; ++i) step(0.002 * i, opening);
    for (int i = 0; i < 100; ++i) step(0.1, force);
  }
};

TEST(MonitorBlockedDetector, RaisedWhenTheDoorStopsAndTheForceRisesPastTheThreshold) {
  Door s;
  s.open_and_stop(20.0);
  EXPECT_EQ(s.raised, 0);
  const int ramp = s.k;
  for (int j = 1; j <= 20; ++j) s.step(0.1, 20.0 + j);
  ASSERT_TRUE(s.first);
  EXPECT_EQ(s.first_raised - ramp, 4);  // j = 5: 25 N, 5 N above the window's oldest sample
  EXPECT_EQ(s.first->kind, EventKind::kBlocked);
  EXPECT_TRUE(s.first->final);
  EXPECT_EQ(s.first->source, "task/status, ft/wrench_world");
  EXPECT_EQ(s.first->evidence, "moved 0.1 m, then 0 m in 0.5 s while the force rose by 5 N to 25 N");
}

TEST(MonitorBlockedDetector, NotRaisedForASteadyForce) {
  Door s;  // a push against a door that swung off the push line
  s.open_and_stop(34.5, 34.5);
  for (int j = 1; j <= 100; ++j) s.step(0.1, 34.5 + 0.005 * j);
  EXPECT_EQ(s.raised, 0);
}

TEST(MonitorBlockedDetector, NotRaisedBeforeTheDoorMovedOrWhileItMoves) {
  Door still;  // 4 cm: not yet proof that the door moves (LOCKED decides that case)
  for (int j = 0; j < 100; ++j) still.step(0.04, 20.0 + j);
  EXPECT_EQ(still.raised, 0);
  Door moving;  // 1 cm per window
  for (int j = 0; j < 100; ++j) moving.step(0.06 + 0.0002 * j, 20.0 + j);
  EXPECT_EQ(moving.raised, 0);
}

TEST(MonitorBlockedDetector, LeavingOpenForgetsTheWindow) {
  Door s;
  s.open_and_stop(20.0);
  s.t.phase = Phase::kCheck;
  s.step(0.1, 20.0);
  s.t.phase = Phase::kOpen;
  const int back = s.k;
  for (int j = 0; j <= 60; ++j) s.step(0.1, 20.0 + j);
  // The window refills from the return: full only after 0.9 x 0.5 s.
  ASSERT_TRUE(s.first);
  EXPECT_GE(s.first_raised - back, 44);
  EXPECT_LE(s.first_raised - back, 46);
}

TEST(MonitorBlockedDetector, WindowFillFromTheSettings) {
  MonitorSettings cfg;
  cfg.blocked_window_fill = 0.5;
  Door s;
  s.d = BlockedDetector(cfg);
  s.open_and_stop(20.0);
  s.t.phase = Phase::kCheck;
  s.step(0.1, 20.0);
  s.t.phase = Phase::kOpen;
  const int back = s.k;
  for (int j = 0; j <= 60; ++j) s.step(0.1, 20.0 + j);
  ASSERT_TRUE(s.first);
  EXPECT_GE(s.first_raised - back, 24);
  EXPECT_LE(s.first_raised - back, 26);
}

}  // namespace
}  // namespace ajar::monitor
