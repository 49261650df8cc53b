// RetreatOp alone (ops/retreat.hpp) with a free gripper (FreeWorld): release, settle, back off
// the way that fits the variant, then home; a bump on the way home.
#include <gtest/gtest.h>

#include "ajar/planner/ops/retreat.hpp"
#include "op_harness.hpp"

namespace ajar::planner {
namespace {

using test::FreeWorld;
using test::OpHarness;
using Result = RetreatOp::Result;

// The gripper at the handle, 0.35 m in front of the home pose.
OpHarness at_the_handle(FreeWorld& w) {
  OpHarness h;
  h.door = test::door_view(HandleType::kLever, Eigen::Vector3d(0.70, 0.0, 1.0));
  h.ep.translation() = Eigen::Vector3d(0.70, 0.0, 1.0);
  w.X_WG = h.ep;
  return h;
}

struct Steps {
  std::vector<Result> results;
  Result last = Result::kRunning;
};

Steps retreat(OpHarness& h, FreeWorld& w, RetreatOp& op, const Pose& home, double max_time) {
  Steps s;
  const double end = h.t + max_time;
  while (s.last != Result::kHome && h.t < end) {
    Result r = Result::kRunning;
    struct Adapter {
      RetreatOp& op;
      const Pose& home;
      Result& r;
      OpResult step(OpContext& c) {
        r = op.step(c, home);
        return OpResult::kRunning;
      }
    } adapter{op, home, r};
    h.step(w, adapter);
    s.results.push_back(r);
    s.last = r;
  }
  return s;
}

TEST(RetreatOp, ReleasesSettlesBacksOffAlongTheGrippersAxisOutOfAGraspThenGoesHome) {
  FreeWorld w;
  OpHarness h = at_the_handle(w);
  const Pose home = test::start_pose();
  RetreatOp op(true);
  const Steps s = retreat(h, w, op, home, 30.0);
  ASSERT_EQ(s.last, Result::kHome);
  // The first step opens the gripper; nothing moves for release_settle_time.
  ASSERT_TRUE(h.history.front().gripper.has_value());
  EXPECT_DOUBLE_EQ(h.history.front().gripper->width, h.settings.open_width);
  const int settle_steps = static_cast<int>(std::lround(h.settings.release_settle_time / h.dt));
  for (int i = 0; i < settle_steps; ++i)
    EXPECT_NEAR(h.history[i].X_WG_eq.translation().x(), 0.70, 1e-12) << "step " << i;
  // Backed off once, retreat_distance along -z_G (towards the robot here), then home.
  const auto backed = std::find(s.results.begin(), s.results.end(), Result::kBackedOff);
  ASSERT_NE(backed, s.results.end());
  const std::size_t i = static_cast<std::size_t>(backed - s.results.begin());
  EXPECT_NEAR(h.history[i].X_WG_eq.translation().x(), 0.70 - h.settings.retreat_distance, 1e-4);
  EXPECT_EQ(std::count(s.results.begin(), s.results.end(), Result::kBackedOff), 1);
  EXPECT_NEAR((h.ep.translation() - home.translation()).norm(), 0.0, 1e-4);
  EXPECT_EQ(h.status.sub_operation, "initial_pose");
}

TEST(RetreatOp, AfterAHookItBacksOffAlongTheDoorNormal) {
  FreeWorld w;
  OpHarness h = at_the_handle(w);
  h.door.normal_W = Eigen::Vector3d(-1, 1, 0).normalized();  // a door seen at 45 degrees
  RetreatOp op(false);
  const Steps s = retreat(h, w, op, test::start_pose(), 30.0);
  const auto backed = std::find(s.results.begin(), s.results.end(), Result::kBackedOff);
  ASSERT_NE(backed, s.results.end());
  const Eigen::Vector3d p = h.history[static_cast<std::size_t>(backed - s.results.begin())].X_WG_eq.translation();
  const Eigen::Vector3d expected = Eigen::Vector3d(0.70, 0.0, 1.0) + h.settings.retreat_distance * h.door.normal_W;
  EXPECT_NEAR((p - expected).norm(), 0.0, 1e-4);
}

TEST(RetreatOp, ABumpOnTheWayHomeStopsTheEquilibriumPointOffTheDoor) {
  FreeWorld w;
  OpHarness h = at_the_handle(w);
  RetreatOp op(true);
  Steps s;
  for (int i = 0; i < 500 && s.last != Result::kBackedOff; ++i) s = retreat(h, w, op, test::start_pose(), h.dt);
  ASSERT_EQ(op.stage(), RetreatOp::Stage::kHome);
  const Eigen::Vector3d gripper = h.ep.translation();  // where FreeWorld puts it in the next step
  w.force_W = Eigen::Vector3d(0, 0, h.settings.force_limit);
  s = retreat(h, w, op, test::start_pose(), h.dt);
  EXPECT_EQ(s.last, Result::kBumped);
  EXPECT_NEAR((h.ep.translation() - (gripper + h.settings.back_off * h.door.normal_W)).norm(), 0.0, 1e-9);
}

// A bump while backing off (the frame of a door pushed open): the back-off ends there, the
// equilibrium point where the gripper is, not pressed on into it.
TEST(RetreatOp, ABumpBackingOffEndsTheBackOffWhereTheGripperIs) {
  FreeWorld w;
  OpHarness h = at_the_handle(w);
  RetreatOp op(true);
  Steps s;
  for (int i = 0; i < 500 && op.stage() != RetreatOp::Stage::kBackOff; ++i) s = retreat(h, w, op, test::start_pose(), h.dt);
  ASSERT_EQ(op.stage(), RetreatOp::Stage::kBackOff);
  for (int i = 0; i < 5; ++i) s = retreat(h, w, op, test::start_pose(), h.dt);  // a few steps on the way back
  ASSERT_EQ(s.last, Result::kRunning);
  w.force_W = Eigen::Vector3d(h.settings.force_limit, 0, 0);
  s = retreat(h, w, op, test::start_pose(), h.dt);
  EXPECT_EQ(s.last, Result::kBackedOff);
  EXPECT_EQ(op.stage(), RetreatOp::Stage::kHome);
  EXPECT_NEAR((h.ep.translation() - w.X_WG.translation()).norm(), 0.0, 1e-9);
}

}  // namespace
}  // namespace ajar::planner
