// SensorWatchdog alone: arrival times of tactile, wrench and gripper samples. Defaults: 0.5 s
// for a stream seen during the task, 10 s for one never seen since the task began.
#include <gtest/gtest.h>

#include "ajar/monitor/detectors/sensor_watchdog.hpp"

namespace ajar::monitor {
namespace {

TEST(MonitorSensorWatchdog, RaisedOnceWhenAStreamIsSilentPastTheDeadline) {
  SensorWatchdog d{MonitorSettings{}};
  d.start(0.0);
  const StreamArrivals last{1.0, 1.6, 1.6};  // tactile stopped at 1.0 s
  EXPECT_FALSE(d.step(true, last, 1.5));    // 0.5 s: not past the deadline
  auto f = d.step(true, last, 1.51);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->kind, EventKind::kSensorLost);
  EXPECT_TRUE(f->final);
  EXPECT_EQ(f->source, "tactile/features");
  EXPECT_EQ(f->evidence, "no tactile/features sample for 0.51 s (sensor_deadline 0.5 s)");
  EXPECT_FALSE(d.step(true, last, 3.0));
  EXPECT_FALSE(d.step(true, {1.0, 1.0, 1.0}, 3.0));
}

TEST(MonitorSensorWatchdog, EachStreamIsWatchedAndTheFirstSilentOneNamed) {
  const char* names[] = {"tactile/features", "ft/wrench_world", "arm/gripper_pose"};
  for (int silent = 0; silent < 3; ++silent) {
    SensorWatchdog d{MonitorSettings{}};
    d.start(0.0);
    StreamArrivals last{2.0, 2.0, 2.0};
    (silent == 0 ? last.tactile : silent == 1 ? last.wrench : last.gripper) = 1.0;
    auto f = d.step(true, last, 2.0);
    ASSERT_TRUE(f) << silent;
    EXPECT_EQ(f->source, names[silent]);
  }
  SensorWatchdog both{MonitorSettings{}};
  both.start(0.0);
  EXPECT_EQ(both.step(true, {1.0, 1.0, 2.0}, 2.0)->source, "tactile/features");
}

TEST(MonitorSensorWatchdog, NotRaisedOutsideATask) {
  SensorWatchdog d{MonitorSettings{}};
  d.start(0.0);
  EXPECT_FALSE(d.step(false, {1.0, 1.0, 1.0}, 5.0));
  EXPECT_TRUE(d.step(true, {1.0, 1.0, 1.0}, 5.0));  // nothing latched while idle
}

TEST(MonitorSensorWatchdog, AStreamNeverSeenGetsTheStartupDeadlineFromTheTaskStart) {
  SensorWatchdog d{MonitorSettings{}};
  d.start(2.0);
  EXPECT_FALSE(d.step(true, {11.9, -1.0, 11.9}, 11.9));  // 9.9 s since the task began
  auto f = d.step(true, {12.1, -1.0, 12.1}, 12.1);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->source, "ft/wrench_world");
  EXPECT_NE(f->evidence.find("never since the task began; sensor_startup_deadline 10 s"), std::string::npos);
}

TEST(MonitorSensorWatchdog, DeadlinesFromTheSettings) {
  MonitorSettings s;
  s.sensor_deadline = 2.0;
  s.sensor_startup_deadline = 1.0;  // never below sensor_deadline
  SensorWatchdog d{s};
  d.start(0.0);
  EXPECT_FALSE(d.step(true, {0.0, -1.0, 1.0}, 1.9));
  EXPECT_TRUE(d.step(true, {0.0, -1.0, 2.05}, 2.05));
}

}  // namespace
}  // namespace ajar::monitor
