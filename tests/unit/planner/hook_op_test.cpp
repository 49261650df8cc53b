// HookOp alone (ops/hook.hpp) on LeverWorld's lever: the contact sequence of seed 001 VI-B and
// its two misses.
#include <gtest/gtest.h>

#include "ajar/planner/ops/hook.hpp"
#include "op_harness.hpp"

namespace ajar::planner {
namespace {

using test::LeverWorld;
using test::OpHarness;
using Stage = HookOp::Stage;

DoorView lever_view(const LeverWorld& w) {
  DoorView d = test::door_view(HandleType::kLever, w.pivot + Eigen::Vector3d(0, 0.08, 0));
  d.tip_left_W = w.pivot + Eigen::Vector3d(0, w.length, 0);
  d.tip_right_W = w.pivot;
  return d;
}

OpHarness lever_harness(const LeverWorld& w) {
  OpHarness h;
  h.door = lever_view(w);
  h.variant = make_variant(HandleType::kLever, Direction::kPush, 1);  // the left tip: the free end
  return h;
}

TEST(HookOp, ReachesTheDoorBacksOffAndComesDownOntoTheLeverNearItsTip) {
  LeverWorld w;
  OpHarness h = lever_harness(w);
  HookOp op(h.t);
  std::vector<Stage> stages;
  double door_touch_x = 0.0;
  const OpResult r = h.run(w, op, 30.0, [&](const HookOp& o) {
    if (stages.empty() || stages.back() != o.stage()) {
      stages.push_back(o.stage());
      if (o.stage() == Stage::kBackOff) door_touch_x = w.X_WG.translation().x();
    }
  });
  ASSERT_EQ(r, OpResult::kDone) << h.status.reason;
  EXPECT_EQ(stages, (std::vector<Stage>{Stage::kReachPrePose, Stage::kReachDoor, Stage::kBackOff, Stage::kDownToHandle}));
  EXPECT_EQ(h.status.reason, "contact with the handle");
  // Closed gripper from the first step.
  ASSERT_TRUE(h.history.front().gripper.has_value());
  EXPECT_DOUBLE_EQ(h.history.front().gripper->width, 0.0);
  // The door was touched at its face (the lever's 2 cm in front of it), the lever is pressed
  // tip_inset in from the free tip, back_off off the door.
  EXPECT_GT(door_touch_x, w.door_x - 0.03);
  const Eigen::Vector3d p = w.X_WG.translation();
  EXPECT_NEAR(p.y(), h.door.tip_left_W.y() - h.settings.tip_inset, 0.005);
  EXPECT_NEAR(p.x(), door_touch_x - h.settings.back_off, 0.005);
  EXPECT_GT(h.last_in.wrench->force_W.z(), h.settings.contact_force);
}

TEST(HookOp, NoDoorWithinReachIsAMistake) {
  LeverWorld w;
  w.door_x = 2.0;  // nothing in front of the robot
  OpHarness h = lever_harness(w);
  HookOp op(h.t);
  Eigen::Vector3d reach_start = Eigen::Vector3d::Zero();
  const OpResult r = h.run(w, op, 30.0, [&](const HookOp& o) {
    if (o.stage() == Stage::kReachDoor && reach_start.isZero()) reach_start = h.ep.translation();
  });
  ASSERT_EQ(r, OpResult::kMistake);
  EXPECT_EQ(h.status.reason, "reached out without touching the door");
  const double reached = (h.ep.translation() - reach_start).norm();
  EXPECT_NEAR(reached, h.settings.hook_standoff + h.settings.hook_reach_past_standoff, 0.01);
}

TEST(HookOp, NoLeverBelowIsAMistake) {
  LeverWorld w;
  w.no_lever = true;
  OpHarness h = lever_harness(w);
  HookOp op(h.t);
  const OpResult r = h.run(w, op, 30.0);
  ASSERT_EQ(r, OpResult::kMistake);
  EXPECT_EQ(h.status.reason, "moved down without touching the handle");
  EXPECT_EQ(op.stage(), Stage::kDownToHandle);
}

TEST(HookOp, TheRightVariantHooksTheRightTip) {
  LeverWorld w;
  OpHarness h = lever_harness(w);
  h.variant = make_variant(HandleType::kLever, Direction::kPush, -1);
  HookOp op(h.t);
  // Only the pre-pose matters: over the right tip, tip_inset towards the left one.
  h.run(w, op, 30.0);
  EXPECT_NEAR(w.X_WG.translation().y(), h.door.tip_right_W.y() + h.settings.tip_inset, 0.005);
}

}  // namespace
}  // namespace ajar::planner
