// Outcome judging (ajar/eval/judge.hpp) and the world's truth (ajar/sim/world_truth.hpp), on
// fixed records: what the truth says decides, not what the monitor said.
#include <gtest/gtest.h>

#include <cmath>

#include "ajar/eval/judge.hpp"
#include "ajar/sim/world_file.hpp"

namespace ajar::eval {
namespace {

using ajar::config::Trial;

ajar::config::World door_world(bool locked = false, double blocked_at = 0) {
  ajar::config::World w;
  w.set_name("w");
  auto& d = *w.mutable_door();
  d.set_hinge(ajar::config::HINGE_LEFT);
  d.set_opens(ajar::config::PULL);
  d.set_locked(locked);
  d.set_blocked_at(blocked_at);
  d.mutable_handle()->set_kind(ajar::config::LEVER);
  d.mutable_handle()->set_length(0.12);
  w.mutable_robot_start()->set_x(-0.8);
  w.mutable_robot_start()->set_y(-0.25);
  ajar::sim::apply_defaults(w);
  return w;
}

// A door swinging to `peak` rad at 1 rad / 10 s from t = 5 s, sampled at 10 Hz until `end`.
TrialRecord swing(double peak, double end, const std::string& final_kind = "", double final_at = 0) {
  TrialRecord r;
  r.goal_at = 0.5;
  for (double t = 0; t <= end + 1e-9; t += 0.1) {
    const double a = std::clamp((t - 5.0) / 10.0, 0.0, peak);
    r.truth.push_back({t, a, 0.0, t > 4 && t < 6 ? 30.0 : 5.0});
  }
  r.statuses.push_back({0.5, "PERCEIVE", 1, "", "", 0});
  r.statuses.push_back({2.0, "GRASP", 1, "", "", 0});
  r.statuses.push_back({4.0, "OPERATE_HANDLE", 1, "pull/down", "", 10});
  r.statuses.push_back({6.0, "OPEN", 2, "pull/up", "", 20});
  if (!final_kind.empty()) r.events.push_back({final_at, final_kind, true, "evidence"});
  r.sim_time = end;
  r.peak_wrench_force = 25.0;
  return r;
}

Trial judged(const ajar::config::World& w, const TrialRecord& r, double limit = 60) {
  Trial t;
  describe_world(w, t);
  judge(r, ajar::sim::handle_truth(w), limit, t);
  return t;
}

TEST(Judge, OpenedFromTheTruthWhateverTheMonitorSaid) {
  const auto w = door_world();
  const Trial t = judged(w, swing(0.8, 30, "PARTIAL", 20));
  EXPECT_EQ(t.outcome(), ajar::config::OPENED);
  EXPECT_FALSE(t.monitor_agrees());
  EXPECT_EQ(t.monitor_final_event(), "PARTIAL");
  // 35 degrees = 0.611 rad at t = 5 + 6.11 s (10 Hz samples: the first at or past it).
  EXPECT_NEAR(t.opened_at(), 11.2, 0.051);
  EXPECT_NEAR(t.time_to_open(), t.opened_at() - 0.5, 1e-9);
  EXPECT_DOUBLE_EQ(t.peak_force(), 25.0);          // the wrist's
  EXPECT_DOUBLE_EQ(t.peak_contact_force(), 30.0);  // sim/truth's contact sum
  EXPECT_EQ(t.retries(), 1u);
  ASSERT_EQ(t.variants_size(), 2);
  EXPECT_EQ(t.variants(1), "pull/up");
  EXPECT_TRUE(t.failure_phase().empty());
  EXPECT_EQ(t.handle_type(), "lever");
  EXPECT_EQ(t.direction(), "pull");
  EXPECT_TRUE(t.openable());
}

TEST(Judge, SuccessShortOfTheThresholdIsAFailure) {
  const Trial t = judged(door_world(), swing(0.4, 30, "SUCCESS", 20));
  EXPECT_EQ(t.outcome(), ajar::config::FAILED);
  EXPECT_FALSE(t.monitor_agrees());
  EXPECT_EQ(t.failure_phase(), "OPEN");
  EXPECT_DOUBLE_EQ(t.time_to_open(), -1);
}

TEST(Judge, LockedReportedAndFalseLocked) {
  const Trial locked = judged(door_world(true), swing(0.0, 30, "LOCKED", 25));
  EXPECT_EQ(locked.outcome(), ajar::config::REPORTED_LOCKED);
  EXPECT_TRUE(locked.monitor_agrees());
  EXPECT_FALSE(locked.openable());
  const Trial blocked = judged(door_world(false, 0.2), swing(0.2, 30, "BLOCKED", 25));
  EXPECT_EQ(blocked.outcome(), ajar::config::REPORTED_BLOCKED);
  const Trial blocked_as_locked = judged(door_world(false, 0.2), swing(0.2, 30, "LOCKED", 25));
  EXPECT_EQ(blocked_as_locked.outcome(), ajar::config::REPORTED_LOCKED);
  const Trial falsely = judged(door_world(), swing(0.1, 30, "LOCKED", 25));
  EXPECT_EQ(falsely.outcome(), ajar::config::FALSE_LOCKED);
  EXPECT_FALSE(falsely.monitor_agrees());
}

TEST(Judge, OnlyWhatHappenedWithinTheLimitCounts) {
  // Opens at 11.2 s, but the limit is 10 s: the opening and the late verdict do not count.
  TrialRecord r = swing(0.8, 30, "SUCCESS", 20);
  r.stopped_at_limit = true;
  const Trial t = judged(door_world(), r, 10);
  EXPECT_EQ(t.outcome(), ajar::config::TIMED_OUT);
  EXPECT_TRUE(t.monitor_final_event().empty());
  EXPECT_LE(t.sim_time(), 10.0);
  EXPECT_GT(t.sim_time(), 9.8);
  EXPECT_EQ(t.launch_exit_code(), -1);
}

TEST(Judge, DrawerThresholdIsTravel) {
  ajar::config::World w;
  w.set_name("d");
  w.mutable_drawer();
  ajar::sim::apply_defaults(w);
  TrialRecord r;
  r.goal_at = 0;
  for (double t = 0; t <= 20; t += 0.5) r.truth.push_back({t, 0.0, std::min(0.3, t * 0.02), 3.0});
  const Trial t = judged(w, r);
  EXPECT_EQ(t.fixture(), "drawer");
  EXPECT_EQ(t.handle_type(), "bar");
  EXPECT_EQ(t.outcome(), ajar::config::OPENED);
  EXPECT_NEAR(t.time_to_open(), 12.5, 1e-9);
}

TEST(Judge, PerceptionErrorAgainstTheTrueHandle) {
  const auto w = door_world();
  const auto truth = ajar::sim::handle_truth(w);
  // Robot at (-0.8, -0.25) in D, yaw 0: the handle mount is 0.8 ahead and 0.25 to the left; a
  // left-hinged lever points left (+y); its grip axis is 6 cm before the door face.
  EXPECT_NEAR(truth.segment_a_W[0], 0.74, 1e-9);
  EXPECT_NEAR(truth.segment_a_W[1], 0.25, 1e-9);
  EXPECT_NEAR(truth.segment_b_W[1], 0.37, 1e-9);
  EXPECT_NEAR(truth.grip_point_W[1], 0.25 + 0.7 * 0.12, 1e-9);
  EXPECT_NEAR(truth.door_normal_W[0], -1.0, 1e-12);
  TrialRecord r = swing(0.8, 30);
  ObservationSample miss;
  miss.t = 1.0;
  r.observations.push_back(miss);
  ObservationSample seen;
  seen.t = 1.5;
  seen.found = true;
  seen.grasp_point_W = {0.75, 0.30, 1.0};  // 1 cm off the lever's axis
  seen.door_normal_W = {-std::cos(0.05), std::sin(0.05), 0};
  seen.handle_type = "lever";
  r.observations.push_back(seen);
  const Trial t = judged(w, r);
  const auto& p = t.perception_check();
  EXPECT_EQ(p.observations(), 2u);
  EXPECT_EQ(p.found(), 1u);
  EXPECT_TRUE(p.first_found());
  EXPECT_NEAR(p.handle_position_error(), 0.01, 1e-9);
  EXPECT_NEAR(p.door_normal_error_deg(), 0.05 * 180 / M_PI, 1e-9);
  EXPECT_TRUE(p.handle_type_right());
}

TEST(WorldTruth, YawAndOffsetMoveTheHandleInW) {
  auto w = door_world();
  w.mutable_robot_start()->set_yaw(0.1);
  const auto t = ajar::sim::handle_truth(w);
  // A robot turned 0.1 rad to its left sees the door normal turned 0.1 rad to its right.
  EXPECT_NEAR(std::atan2(-t.door_normal_W[1], -t.door_normal_W[0]), -0.1, 1e-12);
  EXPECT_NEAR(std::hypot(t.segment_a_W[0], t.segment_a_W[1]), std::hypot(0.74, 0.25), 1e-9);
}

}  // namespace
}  // namespace ajar::eval
