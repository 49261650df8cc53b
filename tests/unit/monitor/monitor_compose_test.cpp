// What the Monitor keeps across its detectors: one final exception per task, WRONG_DIRECTION
// excusing its variant from LOCKED, and the figures the verdict and every event carry.
#include <gtest/gtest.h>

#include "ajar/monitor/monitor.hpp"
#include "variants.hpp"

namespace ajar::monitor {
namespace {

using namespace test;

struct Task {
  Monitor m{MonitorSettings{}};
  int k = 0;  // time = k * 10 ms
  TaskView task;
  Inputs in;
  std::vector<Event> events;

  Task() {
    task.task_id = "t1";
    task.variants_total = 4;
    in.force_a = in.force_b = 10.0;
    in.force = 5.0;
  }
  void run(int steps, bool sensors = true) {
    for (int i = 0; i < steps; ++i, ++k) {
      in.status = task;
      if (sensors) in.last_tactile = in.last_wrench = in.last_gripper = k * 0.01;
      for (auto& e : m.step(in, k * 0.01)) events.push_back(e);
    }
  }
  int count(EventKind kind) const {
    int n = 0;
    for (const auto& e : events) n += e.kind == kind;
    return n;
  }
};

TEST(MonitorCompose, BlockedIsDroppedAfterAFinalExceptionButTheVerdictIsNot) {
  Task r;
  r.task.variant = kPullNone;
  r.task.phase = Phase::kOpen;
  for (int i = 0; i < 30; ++i) {
    r.task.travel = 0.005 * i;
    r.run(5);
  }
  r.run(60, false);  // the sensors stop: SENSOR_LOST, final
  ASSERT_EQ(r.count(EventKind::kSensorLost), 1);
  r.in.last_tactile = r.in.last_wrench = r.in.last_gripper = -1.0;
  for (int i = 0; i < 40; ++i) {  // stopped with a rising force: would be BLOCKED
    r.in.force = 8.0 + i;
    r.run(5);
  }
  EXPECT_EQ(r.count(EventKind::kBlocked), 0);
  r.task.phase = Phase::kFailed;
  r.run(1);
  EXPECT_EQ(r.count(EventKind::kPartial), 1);
}

TEST(MonitorCompose, AWrongDirectionExcusesItsVariantFromLocked) {
  for (bool wrong_direction : {true, false}) {
    Task r;
    r.task.variant = kPullUp;
    r.task.phase = Phase::kOperateHandle;
    r.task.operation = wrong_direction ? Operation::kRotateLever : Operation::kTwist;
    r.in.force = 44.0;
    r.run(30);
    r.task.phase = Phase::kRetreat;
    r.in.force = 1.0;
    r.run(30);
    r.task.variant = kPullDown;
    r.task.phase = Phase::kOpen;
    r.task.operation = Operation::kPull;
    r.in.force = 31.0;
    r.run(30);
    r.task.phase = Phase::kRetreat;
    r.run(1);
    EXPECT_EQ(r.count(EventKind::kWrongDirection), wrong_direction ? 1 : 0);
    EXPECT_EQ(r.count(EventKind::kLocked), wrong_direction ? 0 : 1);
  }
}

// The arm coming into the scan plane shortens beams: moved, not receded, is no door motion.
TEST(MonitorCompose, BeamsTheArmShortensAreNoDoorMotion) {
  Task r;
  r.task.variant = kPullNone;
  r.task.phase = Phase::kOperateHandle;
  r.in.motion_valid = true;
  r.in.moved_points = 200;
  r.in.receded_points = 0;
  r.run(50);
  r.task.phase = Phase::kFailed;
  r.run(1);
  EXPECT_EQ(r.count(EventKind::kFail), 1);
  EXPECT_EQ(r.count(EventKind::kPartial), 0);
}

TEST(MonitorCompose, DoorMotionCountsOnlyWhileAVariantActs) {
  Task r;
  r.task.variant = kPullNone;
  r.task.phase = Phase::kApproach;
  r.in.motion_valid = true;
  r.in.moved_points = 200;  // the arm sweeping through the scan, not the door
  r.in.receded_points = 200;
  r.run(50);
  r.task.phase = Phase::kFailed;
  r.run(1);
  EXPECT_EQ(r.count(EventKind::kFail), 1);
  EXPECT_EQ(r.count(EventKind::kPartial), 0);
}

TEST(MonitorCompose, EventsCarryTheTasksFigures) {
  Task r;
  r.task.variant = kPullNone;
  r.task.phase = Phase::kOpen;
  r.task.grasped = true;
  r.task.travel = 0.12;
  r.task.angle = 0.3;
  r.in.force = 22.0;
  r.run(10);
  r.in.force = 5.0;
  r.in.force_a = r.in.force_b = 0.0;
  r.run(10);
  ASSERT_EQ(r.count(EventKind::kSlip), 1);
  const Event& e = r.events.front();
  EXPECT_EQ(e.task_id, "t1");
  EXPECT_DOUBLE_EQ(e.travel, 0.12);
  EXPECT_DOUBLE_EQ(e.opening_angle, 0.3);
  EXPECT_DOUBLE_EQ(e.max_force, 22.0);
}

}  // namespace
}  // namespace ajar::monitor
