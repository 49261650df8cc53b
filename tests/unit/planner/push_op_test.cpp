// PushOp alone (ops/push.hpp) against LeverWorld's door face: the goal, the force stop, and when
// the gripper's travel counts as door motion.
#include <gtest/gtest.h>

#include "ajar/planner/ops/push.hpp"
#include "op_harness.hpp"

namespace ajar::planner {
namespace {

using test::LeverWorld;
using test::OpHarness;

// The closed gripper against the door face at y = 0.2 (beside the lever), pressing lightly.
OpHarness at_the_door(const LeverWorld& w) {
  OpHarness h;
  h.door = test::door_view(HandleType::kLever, w.pivot + Eigen::Vector3d(0, 0.08, 0));
  h.variant = make_variant(HandleType::kLever, Direction::kPush, 1);
  h.ep.translation() = Eigen::Vector3d(w.door_x + 0.003, 0.2, 1.0);
  return h;
}

TEST(PushOp, AnUnlatchedDoorIsPushedThePushDistance) {
  LeverWorld w;
  w.unlatched = true;
  OpHarness h = at_the_door(w);
  PushOp op;
  const double x0 = h.ep.translation().x();
  const OpResult r = h.run(w, op, 30.0);
  ASSERT_EQ(r, OpResult::kDone) << h.status.reason;
  EXPECT_EQ(h.status.reason, "pushed push_distance");
  EXPECT_TRUE(h.evidence.goal_reached);
  EXPECT_NEAR(h.ep.translation().x() - x0, h.settings.push_distance, h.settings.push_speed * h.dt + 1e-9);
  EXPECT_GT(w.door_s, 0.25);
  EXPECT_NEAR(h.evidence.open_travel, h.status.travel, 1e-12);
  // door/motion sees the door (LeverWorld's scan compares 500 points): the travel proves nothing
  // by itself, the scan does.
  EXPECT_FALSE(h.evidence.travel_proves_motion);
  EXPECT_FALSE(h.evidence.door_motion_seen);
}

TEST(PushOp, ALatchedDoorStopsThePushAtItsForceLimitAndUnloads) {
  LeverWorld w;
  OpHarness h = at_the_door(w);
  PushOp op;
  const OpResult r = h.run(w, op, 30.0);
  ASSERT_EQ(r, OpResult::kDone) << h.status.reason;
  EXPECT_EQ(h.status.reason, "push force above push_force_limit");
  EXPECT_FALSE(h.evidence.goal_reached);
  EXPECT_LT(h.status.travel, 0.01);
  // back_off behind the measured gripper, towards the robot (+n = -x).
  EXPECT_NEAR(h.ep.translation().x(), w.X_WG.translation().x() - h.settings.back_off, 1e-9);
  EXPECT_LT(w.max_force, h.settings.push_force_limit + w.K_n * h.settings.push_speed * h.dt + 1e-6);
}

TEST(PushOp, WithoutAScanOfTheDoorTheGrippersTravelProvesMotion) {
  LeverWorld w;
  w.unlatched = true;
  OpHarness h = at_the_door(w);
  PushOp op;
  auto no_scan = [](Inputs& in) { in.motion.reset(); };
  OpResult r = OpResult::kRunning;
  while (r == OpResult::kRunning && h.t < 30.0) r = h.step(w, op, no_scan);
  ASSERT_EQ(r, OpResult::kDone) << h.status.reason;
  EXPECT_TRUE(h.evidence.travel_proves_motion);
  EXPECT_TRUE(h.evidence.door_motion_seen);
}

}  // namespace
}  // namespace ajar::planner
