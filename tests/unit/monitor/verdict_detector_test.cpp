// VerdictDetector alone: the task's figures when the planner ends it. Defaults: door 35 deg,
// drawer 0.25 m, each at 0.95; push 0.25 m at 0.8 with motion; partial from 0.03 m.
#include <gtest/gtest.h>

#include <cmath>

#include "ajar/monitor/detectors/verdict.hpp"

namespace ajar::monitor {
namespace {

EventKind verdict(Phase end, TaskFigures f, MonitorSettings s = {}) {
  VerdictDetector d{s};
  TaskView t;
  t.phase = end;
  auto v = d.step(t, f);
  EXPECT_TRUE(v);
  return v ? v->kind : EventKind::kSlip;
}

TaskFigures figures(ObjectKind kind, double angle, double travel, bool door_moved) {
  TaskFigures f;
  f.object_kind = kind;
  f.max_angle = angle;
  f.max_travel = travel;
  f.door_moved = door_moved;
  return f;
}

TEST(MonitorVerdictDetector, SentOnceWhenThePlannerEndsTheTask) {
  VerdictDetector d{MonitorSettings{}};
  TaskView t;
  for (Phase p : {Phase::kIdle, Phase::kOpen, Phase::kCheck, Phase::kRetreat}) {
    t.phase = p;
    EXPECT_FALSE(d.step(t, {}));
  }
  t.phase = Phase::kFailed;
  t.outcome = Outcome::kLocked;
  auto v = d.step(t, figures(ObjectKind::kDoor, 0.0, 0.0, false));
  ASSERT_TRUE(v);
  EXPECT_EQ(v->kind, EventKind::kFail);
  EXPECT_TRUE(v->final);
  EXPECT_EQ(v->source, "task/status, door/motion");
  EXPECT_EQ(v->evidence, "planner FAILED (locked); door turned 0 deg; max force 0 N");
  t.phase = Phase::kDone;
  EXPECT_FALSE(d.step(t, figures(ObjectKind::kDoor, 1.0, 0.3, true)));
}

TEST(MonitorVerdictDetector, ADoorIsOpenAtTheSuccessFractionOfTheAngle) {
  const MonitorSettings s;
  const double at = s.success_fraction * s.success_angle;
  EXPECT_EQ(verdict(Phase::kDone, figures(ObjectKind::kDoor, at, 0.2, true)), EventKind::kSuccess);
  EXPECT_EQ(verdict(Phase::kDone, figures(ObjectKind::kDoor, std::nextafter(at, 0.0), 0.2, true)), EventKind::kPartial);
  EXPECT_EQ(verdict(Phase::kFailed, figures(ObjectKind::kDoor, at, 0.2, true)), EventKind::kPartial);  // not DONE
  EXPECT_EQ(verdict(Phase::kDone, figures(ObjectKind::kDoor, 0.1, 0.02, false)), EventKind::kFail);
}

TEST(MonitorVerdictDetector, ADrawerIsOpenAtTheSuccessFractionOfTheTravel) {
  const MonitorSettings s;
  const double at = s.success_fraction * s.success_travel;
  EXPECT_EQ(verdict(Phase::kDone, figures(ObjectKind::kDrawer, 0.0, at, false)), EventKind::kSuccess);
  EXPECT_EQ(verdict(Phase::kDone, figures(ObjectKind::kDrawer, 0.0, 0.10, false)), EventKind::kPartial);  // 10 cm
  EXPECT_EQ(verdict(Phase::kDone, figures(ObjectKind::kDrawer, 0.0, 0.029, false)), EventKind::kFail);
  EXPECT_EQ(verdict(Phase::kDone, figures(ObjectKind::kDrawer, 0.0, 0.029, true)), EventKind::kPartial);  // motion
}

TEST(MonitorVerdictDetector, APushOfUnknownKindIsOpenAtThePushFractionWithMotion) {
  const MonitorSettings s;
  const double at = s.push_success_fraction * s.push_success_travel;
  EXPECT_EQ(verdict(Phase::kDone, figures(ObjectKind::kUnknown, 0.0, at, true)), EventKind::kSuccess);
  EXPECT_EQ(verdict(Phase::kDone, figures(ObjectKind::kUnknown, 0.0, std::nextafter(at, 0.0), true)), EventKind::kPartial);
}

TEST(MonitorVerdictDetector, FractionsFromTheSettings) {
  MonitorSettings s;
  s.success_fraction = 0.5;
  s.push_success_fraction = 0.4;
  EXPECT_EQ(verdict(Phase::kDone, figures(ObjectKind::kDoor, 0.5 * s.success_angle, 0.0, true), s), EventKind::kSuccess);
  EXPECT_EQ(verdict(Phase::kDone, figures(ObjectKind::kDrawer, 0.0, 0.125, false), s), EventKind::kSuccess);
  EXPECT_EQ(verdict(Phase::kDone, figures(ObjectKind::kUnknown, 0.0, 0.1, true), s), EventKind::kSuccess);
  EXPECT_EQ(verdict(Phase::kDone, figures(ObjectKind::kUnknown, 0.0, 0.099, true), s), EventKind::kPartial);
}

}  // namespace
}  // namespace ajar::monitor
