// The offline perception campaign (components/eval/perception): scoring an observation against a
// world's truth, the figures of a set of rows, and the campaign itself on rendered random worlds.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "ajar/eval/campaign.hpp"  // EvalError
#include "ajar/eval/perception_campaign.hpp"
#include "ajar/eval/perception_scoring.hpp"
#include "ajar/sim/random_world.hpp"
#include "ajar/sim/world_truth.hpp"

namespace ajar::eval {
namespace {

using ajar::config::PerceptionRow;

ajar::config::World door_world() {
  // A door with a lever hinged on the robot's left, 1 m ahead, seen straight on.
  ajar::config::World w = ajar::sim::random_world(7, "robot.pbtxt");
  w.clear_drawer();
  auto& d = *w.mutable_door();
  d.set_hinge(ajar::config::HINGE_LEFT);
  d.mutable_handle()->set_kind(ajar::config::LEVER);
  d.mutable_handle()->set_length(0.12);
  w.mutable_robot_start()->set_x(-1.0);
  w.mutable_robot_start()->set_y(0.0);
  w.mutable_robot_start()->set_yaw(0.0);
  return w;
}

// What a perfect perception of `w` reports.
ajar::perception::Observation perfect(const ajar::config::World& w) {
  const auto t = ajar::sim::handle_truth(w);
  ajar::perception::Observation o;
  o.found = true;
  o.handle_type = "lever";
  o.grasp_point_W = Eigen::Vector3d(t.grip_point_W[0], t.grip_point_W[1], t.grip_point_W[2]);
  o.door_normal_W = Eigen::Vector3d(t.door_normal_W[0], t.door_normal_W[1], t.door_normal_W[2]);
  o.hinge_side = ajar::perception::HingeSide::kLeft;
  o.fixture = "door";
  return o;
}

PerceptionRow scored(const ajar::config::World& w, const ajar::perception::Observation& o) {
  PerceptionRow row;
  describe_truth(w, Eigen::Vector3d(0.1, 0, 1.3), Eigen::Vector3d::UnitX(), row);
  score_observation(w, o, row);
  return row;
}

TEST(PerceptionScoring, APerfectObservationScoresRightWithNoError) {
  const auto w = door_world();
  const auto row = scored(w, perfect(w));
  EXPECT_EQ(row.fixture(), "door");
  EXPECT_EQ(row.handle_type(), "lever");
  EXPECT_EQ(row.hinge(), "left");
  EXPECT_TRUE(row.found());
  EXPECT_TRUE(row.type_right());
  EXPECT_TRUE(row.hinge_right());
  EXPECT_TRUE(row.fixture_right());
  EXPECT_NEAR(row.grip_error_m(), 0.0, 1e-9);
  EXPECT_NEAR(row.normal_error_deg(), 0.0, 1e-6);
  EXPECT_NEAR(row.view_angle_deg(), 0.0, 1e-6);
}

TEST(PerceptionScoring, ErrorsAreMeasuredAgainstTheTruth) {
  const auto w = door_world();
  auto o = perfect(w);
  o.handle_type = "knob";
  o.hinge_side = ajar::perception::HingeSide::kRight;
  o.fixture = "drawer";
  o.grasp_point_W += Eigen::Vector3d(-0.03, 0, 0);  // 3 cm towards the robot, off the lever's axis
  const double a = 5.0 * M_PI / 180;
  o.door_normal_W = Eigen::Vector3d(-std::cos(a), std::sin(a), 0);
  const auto row = scored(w, o);
  EXPECT_FALSE(row.type_right());
  EXPECT_FALSE(row.hinge_right());
  EXPECT_FALSE(row.fixture_right());
  EXPECT_NEAR(row.grip_error_m(), 0.03, 1e-9);
  EXPECT_NEAR(row.normal_error_deg(), 5.0, 1e-6);
}

TEST(PerceptionScoring, APullIsAPullHandle) {
  EXPECT_TRUE(same_handle_type("pull_handle", "pull"));
  EXPECT_FALSE(same_handle_type("lever", "bar"));
}

TEST(PerceptionScoring, RatesCountEveryFrameAndErrorsOnlyTheFound) {
  const auto w = door_world();
  std::vector<PerceptionRow> rows(4, scored(w, perfect(w)));
  rows[1] = scored(w, ajar::perception::Observation::not_found("geometric", "no door"));
  rows[2].set_grip_error_m(0.05);
  std::vector<const PerceptionRow*> p;
  for (const auto& r : rows) p.push_back(&r);
  const auto s = summarize_rows(p, true);
  EXPECT_EQ(s.frames(), 4u);
  EXPECT_DOUBLE_EQ(s.found_rate(), 0.75);
  EXPECT_DOUBLE_EQ(s.type_rate(), 0.75);
  EXPECT_DOUBLE_EQ(s.hinge_side_rate(), 0.75);
  EXPECT_DOUBLE_EQ(s.grip_error_p95_m(), 0.05);      // nearest rank of 3 found
  EXPECT_DOUBLE_EQ(s.grip_within_15mm_rate(), 0.5);  // 2 of 4 frames
  ASSERT_EQ(s.per_handle_type().count("door/lever"), 1u);
  EXPECT_EQ(s.per_handle_type().at("door/lever").frames(), 4u);
}

TEST(PerceptionCampaign, BadOptionsSayWhatToChange) {
  PerceptionCampaignOptions o;
  o.worlds = 1;
  o.strategy = "sonar";
  std::ostringstream log;
  EXPECT_THROW(run_perception_campaign(o, log), EvalError);
  o.strategy = "recognition";  // without a knowledge base
  try {
    run_perception_campaign(o, log);
    FAIL() << "recognition ran without a knowledge base";
  } catch (const EvalError& e) {
    EXPECT_NE(std::string(e.what()).find("--knowledge-base"), std::string::npos) << e.what();
  }
  o.strategy = "geometric";
  o.worlds = 0;
  EXPECT_THROW(run_perception_campaign(o, log), EvalError);
  o.worlds = 1;
  o.kinect_downsample = 3;
  EXPECT_THROW(run_perception_campaign(o, log), EvalError);
}

// Issue 13's CTest case: the campaign on 10 worlds of seed 1 with the default deployment's
// geometric strategy, run from the source root (the robot file). It renders 10 Kinect frames.
TEST(PerceptionCampaign, TenWorldsOfSeed1Geometric) {
  PerceptionCampaignOptions o;
  o.worlds = 10;
  o.seed = 1;
  o.strategy = "geometric";
  std::ostringstream log;
  const auto r = run_perception_campaign(o, log);
  ASSERT_EQ(r.rows_size(), 10) << log.str();
  // Measured 2026-12-17 (ajar eval perception --worlds 10 --seed 1 --strategy geometric): found
  // 9 of 10, type right 9 of 10, before and after issue 13's fixes (before: world 4, a drawer
  // front at 0.99 m, had no scan line at the fixed 0.9 m; after: world 2's pull handle is below
  // the view of its 0.75 m start, not found, which is right). The bounds leave one world of margin.
  EXPECT_GE(r.summary().found_rate(), 0.8) << perception_tables(r);
  EXPECT_GE(r.summary().type_rate(), 0.8) << perception_tables(r);
  // The same worlds, the same frames, the same findings (but the wall time).
  PerceptionCampaignOptions again = o;
  again.first = 2;
  again.worlds = 2;
  const auto r2 = run_perception_campaign(again, log);
  for (int i = 0; i < 2; ++i) {
    PerceptionRow a = r.rows(2 + i), b = r2.rows(i);
    a.clear_wall_ms();
    b.clear_wall_ms();
    EXPECT_EQ(a.SerializeAsString(), b.SerializeAsString()) << a.DebugString() << b.DebugString();
  }
}

// Seed 2's world 27: a drawer front with a knob at 1.08 m, 1.12 m from the camera, turned 2
// degrees. Its scan points (the Kinect's noise and 11-bit disparity steps, 4-5 mm there) scatter
// over 2-3 of the door line's 1 cm Hough pixels, and the probabilistic Hough transform gave no
// segment at all ("no door: ... 0 segments", also seed 1's world 13 and seed 2's world 19) until
// the drawn scan was thickened by a pixel (door_line.cpp). A synthetic scatter in
// test_perception_door_line did not reproduce it; the rendered frame does.
TEST(PerceptionCampaign, DrawerFront1m1AwayIsFound) {
  PerceptionCampaignOptions o;
  o.seed = 2;
  o.first = 27;
  o.worlds = 1;
  std::ostringstream log;
  const auto r = run_perception_campaign(o, log);
  ASSERT_EQ(r.rows_size(), 1);
  EXPECT_EQ(r.rows(0).fixture(), "drawer");
  EXPECT_TRUE(r.rows(0).found()) << r.rows(0).reason();
  EXPECT_LT(r.rows(0).normal_error_deg(), 3.0);
  EXPECT_LT(r.rows(0).grip_error_m(), 0.015);
}

}  // namespace
}  // namespace ajar::eval
