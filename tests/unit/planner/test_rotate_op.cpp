// RotateOp alone (ops/rotate.hpp): the arc about the lever's pivot or the knob's axis, its sense
// per side, and the force stop. The gripper follows the equilibrium point (FreeWorld): the
// rotation's geometry is what is tested, the handle's stop is a force.
#include <gtest/gtest.h>

#include "ajar/planner/ops/rotate.hpp"
#include "op_harness.hpp"

namespace ajar::planner {
namespace {

using test::FreeWorld;
using test::OpHarness;

// A lever along y on the door plane x = 0.70 (normal -x), pivot at y = -0.05, grasped at y = 0.03.
OpHarness grasped_lever(int side) {
  OpHarness h;
  const Eigen::Vector3d grasp(0.70, 0.03, 1.0);
  h.door = test::door_view(HandleType::kLever, grasp);
  h.door.tip_left_W = Eigen::Vector3d(0.70, 0.07, 1.0);
  h.door.tip_right_W = Eigen::Vector3d(0.70, -0.05, 1.0);  // the pivot: farther from the grasp
  h.variant = make_variant(HandleType::kLever, Direction::kPull, side);
  h.ep.translation() = grasp;
  return h;
}

TEST(RotateOp, TurnsTheLeversFreeEndDownAboutItsPivotByTheTurnAngle) {
  OpHarness h = grasped_lever(1);
  ASSERT_EQ(h.variant.side, task::Side::kDown);
  FreeWorld w;
  w.X_WG = h.ep;
  RotateOp op(RotateOp::Handle::kLever);
  const Eigen::Vector3d pivot = h.door.tip_right_W;
  const double r0 = (h.ep.translation() - pivot).norm();
  const OpResult r = h.run(w, op, 10.0);
  ASSERT_EQ(r, OpResult::kDone) << h.status.reason;
  EXPECT_EQ(h.status.reason, "handle turned");
  EXPECT_NEAR(h.status.angle, h.settings.lever_turn_angle, 1e-9);
  const Eigen::Vector3d v = h.ep.translation() - pivot;
  EXPECT_NEAR(v.norm(), r0, 1e-9);  // on the arc
  EXPECT_LT(v.z(), 0.0);            // the free end went down
  EXPECT_NEAR(std::atan2(-v.z(), v.y()), h.settings.lever_turn_angle, 1e-6);
  EXPECT_NEAR(h.ep.translation().x(), 0.70, 1e-9);  // about an axis along the door normal
  // At turn_speed: the angle over the loop steps it took (the first only sets up).
  EXPECT_NEAR(h.t, h.dt + h.settings.lever_turn_angle / h.settings.turn_speed + h.dt, 2 * h.dt);
}

TEST(RotateOp, TheOtherSideTurnsTheFreeEndUp) {
  OpHarness h = grasped_lever(-1);
  ASSERT_EQ(h.variant.side, task::Side::kUp);
  FreeWorld w;
  w.X_WG = h.ep;
  RotateOp op(RotateOp::Handle::kLever);
  ASSERT_EQ(h.run(w, op, 10.0), OpResult::kDone);
  EXPECT_GT(h.ep.translation().z(), 1.0);
}

TEST(RotateOp, AKnobTurnsAboutItsCentreCounterClockwiseSeenFromTheRobot) {
  OpHarness h;
  h.door = test::door_view(HandleType::kKnob, Eigen::Vector3d(0.70, 0.0, 1.0));
  h.variant = make_variant(HandleType::kKnob, Direction::kPull, 1);
  ASSERT_EQ(h.variant.side, task::Side::kCounterClockwise);
  h.ep.translation() = h.door.knob_center_W;
  FreeWorld w;
  w.X_WG = h.ep;
  const Eigen::Vector3d finger_a0 = h.ep.linear().col(1);
  RotateOp op(RotateOp::Handle::kKnob);
  ASSERT_EQ(h.run(w, op, 10.0), OpResult::kDone) << h.status.reason;
  EXPECT_NEAR(h.status.angle, h.settings.knob_turn_angle, 1e-9);
  EXPECT_NEAR((h.ep.translation() - h.door.knob_center_W).norm(), 0.0, 1e-9);  // turned in place
  // The robot looks along +x (-n): a turn it sees counter-clockwise is a negative rotation
  // about +x.
  const Eigen::Vector3d finger_a = h.ep.linear().col(1);
  const double about_x = std::atan2(finger_a0.cross(finger_a).dot(Eigen::Vector3d::UnitX()), finger_a0.dot(finger_a));
  EXPECT_NEAR(about_x, -h.settings.knob_turn_angle, 1e-6);
}

TEST(RotateOp, TheForceStopLevelEndsTheTurn) {
  OpHarness h = grasped_lever(1);
  FreeWorld w;
  w.X_WG = h.ep;
  RotateOp op(RotateOp::Handle::kLever);
  ASSERT_EQ(h.step(w, op), OpResult::kRunning);  // sets up
  ASSERT_EQ(h.step(w, op), OpResult::kRunning);  // turns one step
  w.force_W = Eigen::Vector3d(0, 0, h.settings.force_limit - h.settings.force_stop_margin + 0.1);
  ASSERT_EQ(h.step(w, op), OpResult::kDone);
  EXPECT_EQ(h.status.reason, "handle rotation above force_limit");
  EXPECT_NEAR(h.status.angle, h.settings.turn_speed * h.dt, 1e-12);
}

}  // namespace
}  // namespace ajar::planner
