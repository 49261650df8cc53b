// WrongDirectionDetector alone: a grasped handle rotation and the force it reaches.
#include <gtest/gtest.h>

#include "ajar/monitor/detectors/wrong_direction.hpp"
#include "variants.hpp"

namespace ajar::monitor {
namespace {

using namespace test;

TaskView rotating(Operation operation = Operation::kRotateLever) {
  TaskView t;
  t.phase = Phase::kOperateHandle;
  t.operation = operation;
  t.variant = kPullUp;
  t.attempt = 1;
  t.travel = 0.004;
  return t;
}

// Defaults: 0.9 x 45 N = 40.5 N before 0.015 m.
TEST(MonitorWrongDirectionDetector, RaisedOncePerAttemptWhenARotationReachesTheForceBeforeMoving) {
  WrongDirectionDetector d{MonitorSettings{}};
  TaskView t = rotating();
  EXPECT_FALSE(d.step(t, 40.4));
  auto f = d.step(t, 40.5);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->kind, EventKind::kWrongDirection);
  EXPECT_FALSE(f->final);  // a mistake: the planner turns the other way
  EXPECT_EQ(f->source, "ft/wrench_world, task/status");
  EXPECT_EQ(f->evidence, "rotate_lever reached 40.5 N after 0.004 m (< wrong_direction_travel 0.015 m)");
  EXPECT_FALSE(d.step(t, 44.0));  // the same attempt
  t.attempt = 2;
  EXPECT_TRUE(d.step(t, 44.0));
  t.variant = kPullDown;
  EXPECT_TRUE(d.step(t, 44.0));
}

TEST(MonitorWrongDirectionDetector, NotRaisedOnceTheHandleMovedOrForOtherMotions) {
  WrongDirectionDetector d{MonitorSettings{}};
  TaskView t = rotating(Operation::kRotateKnob);
  t.travel = 0.015;  // the handle turned: its stop, not the wrong way
  EXPECT_FALSE(d.step(t, 50.0));
  t = rotating(Operation::kTwist);  // a twist's stop is the handle's
  EXPECT_FALSE(d.step(t, 50.0));
  t = rotating();
  t.phase = Phase::kOpen;
  EXPECT_FALSE(d.step(t, 50.0));
  t = rotating(Operation::kRotateKnob);
  t.travel = 0.0149;
  EXPECT_TRUE(d.step(t, 50.0));
}

TEST(MonitorWrongDirectionDetector, ForceFromTheFractionOfTheLimit) {
  MonitorSettings s;
  s.force_limit = 30.0;
  s.wrong_direction_force_fraction = 0.5;
  WrongDirectionDetector d{s};
  EXPECT_FALSE(d.step(rotating(), 14.9));
  EXPECT_TRUE(d.step(rotating(), 15.0));
}

}  // namespace
}  // namespace ajar::monitor
