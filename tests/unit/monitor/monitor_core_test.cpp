// The monitor core with scripted task/status, tactile, wrench and motion inputs at 100 Hz.
#include <gtest/gtest.h>

#include "ajar/monitor/monitor.hpp"
#include "variants.hpp"

namespace ajar::monitor {
namespace {

using namespace test;

constexpr double kDt = 0.01;

struct Script {
  Monitor m{MonitorSettings{}};
  double t = 0.0;
  TaskView task;
  Inputs in;
  std::vector<Event> events;

  Script() {
    task.task_id = "t1";
    in.force_a = 10.0;
    in.force_b = 10.0;
    in.force = 5.0;
  }
  // Runs `seconds` with the current inputs; fresh sensor samples every step.
  void run(double seconds) {
    for (double end = t + seconds; t < end - 1e-9; t += kDt) {
      in.status = task;
      in.last_tactile = in.last_wrench = in.last_gripper = t;
      for (auto& e : m.step(in, t)) events.push_back(e);
    }
  }
  int count(EventKind k) const {
    int n = 0;
    for (const auto& e : events) n += e.kind == k;
    return n;
  }
  const Event* find(EventKind k) const {
    for (const auto& e : events)
      if (e.kind == k) return &e;
    return nullptr;
  }
};

TEST(MonitorSettings, DefaultsAndBadValues) {
  MonitorSettings s;
  std::string err;
  config::MonitorParameters p;
  ASSERT_TRUE(resolve_settings(p, s, err));
  EXPECT_DOUBLE_EQ(s.force_limit, 45.0);
  EXPECT_DOUBLE_EQ(s.success_travel, 0.25);
  p.set_sensor_deadline(-1);
  EXPECT_FALSE(resolve_settings(p, s, err));
  EXPECT_NE(err.find("sensor_deadline"), std::string::npos);
}

TEST(Monitor, SlipWhenBothPadsDropWhileGrasped) {
  Script s;
  s.task.phase = Phase::kOpen;
  s.task.operation = Operation::kPull;
  s.task.variant = kPullNone;
  s.task.grasped = false;
  s.in.force_a = s.in.force_b = 0.0;
  s.run(0.5);
  EXPECT_EQ(s.count(EventKind::kSlip), 0);  // not grasped: not a slip
  s.task.grasped = true;
  s.in.force_a = 10.0;
  s.in.force_b = 0.1;  // one pad still loaded
  s.run(0.5);
  EXPECT_EQ(s.count(EventKind::kSlip), 0);
  s.in.force_a = 0.2;
  s.run(0.03);  // shorter than slip_persistence
  EXPECT_EQ(s.count(EventKind::kSlip), 0);
  s.run(0.5);
  ASSERT_EQ(s.count(EventKind::kSlip), 1);
  const Event* e = s.find(EventKind::kSlip);
  EXPECT_FALSE(e->final);
  EXPECT_EQ(e->task_id, "t1");
  EXPECT_NE(e->evidence.find("0.2"), std::string::npos);
}

TEST(Monitor, LockedAfterBothTipsReachTheLimitWithoutMotion) {
  Script s;
  s.task.variants_total = 4;
  for (const VariantId v : {kPushLeft, kPushRight}) {
    s.task.variant = v;
    s.task.phase = Phase::kOperateHandle;
    s.task.operation = Operation::kTwist;
    s.in.force = 46.0;
    s.run(0.3);
    s.task.phase = Phase::kOpen;
    s.task.operation = Operation::kPush;
    s.in.force = 31.0;
    s.run(0.3);
    s.task.phase = Phase::kRetreat;
    s.in.force = 1.0;
    s.run(0.3);
    if (v == kPushLeft) {
      EXPECT_EQ(s.count(EventKind::kLocked), 0);
    }
  }
  ASSERT_EQ(s.count(EventKind::kLocked), 1);
  const Event* e = s.find(EventKind::kLocked);
  EXPECT_TRUE(e->final);
  EXPECT_NE(e->evidence.find("push/left"), std::string::npos);
  EXPECT_NE(e->evidence.find("push/right"), std::string::npos);
  s.task.phase = Phase::kFailed;
  s.task.outcome = Outcome::kLocked;
  s.run(0.1);
  EXPECT_EQ(s.count(EventKind::kFail), 1);  // the semantic state: the door did not change
}

// The planner's LOCKED below the force detector's level (its handle turned neither way) is the
// monitor's verdict too when nothing moved.
TEST(Monitor, APlannerLockedBelowTheLockedForceWithoutMotionIsLocked) {
  Script s;
  s.task.variants_total = 4;
  s.task.variant = VariantId{Direction::kPull, Side::kCounterClockwise};
  s.task.phase = Phase::kOperateHandle;
  s.in.force = 4.0;
  s.run(0.5);
  s.task.phase = Phase::kFailed;
  s.task.outcome = Outcome::kLocked;
  s.run(0.1);
  EXPECT_EQ(s.count(EventKind::kLocked), 1);
  EXPECT_EQ(s.count(EventKind::kFail), 0);
}

TEST(Monitor, NotLockedWhenTheOtherVariantMovesTheDoor) {
  Script s;
  s.task.variants_total = 4;
  s.task.variant = kPushLeft;
  s.task.phase = Phase::kOpen;
  s.task.operation = Operation::kPush;
  s.in.force = 31.0;
  s.run(0.3);
  s.task.phase = Phase::kRetreat;
  s.run(0.2);
  s.task.variant = kPullDown;
  s.task.phase = Phase::kOpen;
  s.task.operation = Operation::kPull;
  s.in.force = 30.0;
  s.in.motion_valid = true;
  s.in.moved_points = 150;
  s.in.receded_points = 150;
  for (int i = 0; i < 50; ++i) {
    s.task.travel = 0.01 * i;
    s.run(0.05);
  }
  s.task.phase = Phase::kRetreat;
  s.run(0.2);
  EXPECT_EQ(s.count(EventKind::kLocked), 0);
}

TEST(Monitor, BlockedWhenTheDoorStopsWithARisingForce) {
  Script s;
  s.task.variant = kPullNone;
  s.task.phase = Phase::kOpen;
  s.task.operation = Operation::kPull;
  s.task.object_kind = ObjectKind::kDoor;
  for (int i = 0; i < 30; ++i) {  // moving freely
    s.task.travel = 0.005 * i;
    s.in.force = 8.0;
    s.run(0.05);
  }
  EXPECT_EQ(s.count(EventKind::kBlocked), 0);
  for (int i = 0; i < 40; ++i) {  // stopped, force rising
    s.in.force = 8.0 + 1.0 * i;
    s.run(0.05);
  }
  ASSERT_EQ(s.count(EventKind::kBlocked), 1);
  EXPECT_TRUE(s.find(EventKind::kBlocked)->final);
  s.task.phase = Phase::kFailed;
  s.task.outcome = Outcome::kBlocked;
  s.run(0.1);
  EXPECT_EQ(s.count(EventKind::kPartial), 1);  // the door is partly open
}

TEST(Monitor, NotBlockedWhenAPushStallsWithASteadyForce) {
  // Seen in the lever_push world: the straight push line leaves the swinging door, the gripper
  // stops at 0.23 m with a steady 34 N; the planner ends its push by distance, which is no BLOCKED.
  Script s;
  s.task.variant = kPushRight;
  s.task.phase = Phase::kOpen;
  s.task.operation = Operation::kPush;
  s.task.object_kind = ObjectKind::kDoor;
  for (int i = 0; i < 46; ++i) {
    s.task.travel = 0.005 * i;
    s.in.force = 34.5;  // pushing the door (and its closer) open
    s.run(0.05);
  }
  for (int i = 0; i < 40; ++i) {  // stopped, force steady (rises 0.05 N over the window)
    s.in.force = 34.5 + 0.005 * i;
    s.run(0.05);
  }
  EXPECT_EQ(s.count(EventKind::kBlocked), 0);
}

TEST(Monitor, WrongDirectionWhenAGraspedRotationHitsItsStop) {
  Script s;
  s.task.variant = kPullUp;
  s.task.phase = Phase::kOperateHandle;
  s.task.operation = Operation::kRotateLever;
  s.task.attempt = 1;
  s.task.travel = 0.004;
  s.in.force = 20.0;
  s.run(0.3);
  EXPECT_EQ(s.count(EventKind::kWrongDirection), 0);
  s.in.force = 10.0;
  s.in.force_peak = 44.0;
  s.run(0.3);
  ASSERT_EQ(s.count(EventKind::kWrongDirection), 1);
  EXPECT_FALSE(s.find(EventKind::kWrongDirection)->final);
}

TEST(Monitor, SensorLostWhenASensorStopsDuringATask) {
  Script s;
  s.task.phase = Phase::kGrasp;
  s.run(1.0);
  EXPECT_EQ(s.count(EventKind::kSensorLost), 0);
  for (int i = 0; i < 100; ++i) {
    s.in.status = s.task;
    s.in.last_wrench = s.in.last_gripper = s.t;  // tactile stopped at the last run()
    for (auto& e : s.m.step(s.in, s.t)) s.events.push_back(e);
    s.t += kDt;
  }
  ASSERT_EQ(s.count(EventKind::kSensorLost), 1);
  EXPECT_EQ(s.find(EventKind::kSensorLost)->source, "tactile/features");
}

TEST(Monitor, AStreamNotYetStartedGetsTheStartupDeadline) {
  // In lockstep the world may run several times faster than the drivers start: 3 s of sim time
  // without any ft/wrench_world is a driver still starting (the planner holds), 10 s is lost.
  Script s;
  s.task.phase = Phase::kGrasp;
  s.in.status = s.task;
  s.in.last_wrench = -1.0;  // never seen
  for (int i = 0; i < 300; ++i) {
    s.in.last_tactile = s.in.last_gripper = s.t;
    for (auto& e : s.m.step(s.in, s.t)) s.events.push_back(e);
    s.t += 0.01;
  }
  EXPECT_EQ(s.count(EventKind::kSensorLost), 0);
  for (int i = 0; i < 800; ++i) {
    s.in.last_tactile = s.in.last_gripper = s.t;
    for (auto& e : s.m.step(s.in, s.t)) s.events.push_back(e);
    s.t += 0.01;
  }
  ASSERT_EQ(s.count(EventKind::kSensorLost), 1);
  EXPECT_EQ(s.find(EventKind::kSensorLost)->source, "ft/wrench_world");
  EXPECT_NE(s.find(EventKind::kSensorLost)->evidence.find("never"), std::string::npos);
}

TEST(Monitor, ComponentLostOnLiveliness) {
  Script s;
  s.task.phase = Phase::kOpen;
  s.in.liveliness_lost = {"arm/gripper_pose"};
  s.run(0.05);
  ASSERT_EQ(s.count(EventKind::kComponentLost), 1);
  EXPECT_TRUE(s.find(EventKind::kComponentLost)->final);
}

TEST(Monitor, VerdictsFromTheOpeningCriteria) {
  {
    Script s;
    s.task.variant = kPullNone;
    s.task.phase = Phase::kOpen;
    s.task.operation = Operation::kPull;
    s.task.object_kind = ObjectKind::kDoor;
    for (int i = 0; i <= 36; ++i) {
      s.task.angle = i * 3.14159265358979 / 180.0;
      s.task.travel = 0.01 * i;
      s.run(0.05);
    }
    s.task.phase = Phase::kDone;
    s.task.outcome = Outcome::kSuccess;
    s.run(0.1);
    ASSERT_EQ(s.count(EventKind::kSuccess), 1);
    EXPECT_NEAR(s.find(EventKind::kSuccess)->opening_angle, 36 * 3.14159265358979 / 180.0, 1e-9);
  }
  {
    Script s;  // the planner says done, but the drawer only moved 10 cm: partial
    s.task.variant = kPullNone;
    s.task.phase = Phase::kOpen;
    s.task.object_kind = ObjectKind::kDrawer;
    s.task.travel = 0.10;
    s.run(0.2);
    s.task.phase = Phase::kDone;
    s.run(0.1);
    EXPECT_EQ(s.count(EventKind::kPartial), 1);
    EXPECT_EQ(s.count(EventKind::kSuccess), 0);
  }
}

TEST(Monitor, ANewTaskStartsClean) {
  Script s;
  s.task.phase = Phase::kFailed;
  s.run(0.1);
  EXPECT_EQ(s.count(EventKind::kFail), 1);
  s.task.task_id = "t2";
  s.task.phase = Phase::kPerceive;
  s.run(0.1);
  s.task.phase = Phase::kFailed;
  s.run(0.1);
  EXPECT_EQ(s.count(EventKind::kFail), 2);
  EXPECT_EQ(s.events.back().task_id, "t2");
}

}  // namespace
}  // namespace ajar::monitor
