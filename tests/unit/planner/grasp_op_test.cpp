// GraspOp alone (ops/grasp.hpp) on GraspWorld's handle: the stages in order, Procedure 1's
// mistakes.
#include <gtest/gtest.h>

#include "ajar/planner/ops/grasp.hpp"
#include "op_harness.hpp"

namespace ajar::planner {
namespace {

using test::GraspWorld;
using test::OpHarness;
using Stage = GraspOp::Stage;

struct GraspRun {
  OpResult result;
  std::vector<Stage> stages;  // each stage once, in the order entered
};

GraspRun grasp(OpHarness& h, GraspWorld& w, double max_time = 30.0) {
  GraspOp op(h.t);
  GraspRun r;
  r.result = h.run(w, op, max_time, [&r](const GraspOp& o) {
    if (r.stages.empty() || r.stages.back() != o.stage()) r.stages.push_back(o.stage());
  });
  return r;
}

TEST(GraspOp, OpensApproachesClosesOnBothFingersAlignsAndDeparts) {
  OpHarness h;
  GraspWorld w;
  w.locked = true;  // only the grasp matters
  h.door = test::door_view(HandleType::kPull, w.handle0);
  const GraspRun r = grasp(h, w);
  ASSERT_EQ(r.result, OpResult::kDone) << h.status.reason;
  EXPECT_EQ(r.stages, (std::vector<Stage>{Stage::kCoarseApproach, Stage::kFineApproach, Stage::kClose,
                                          Stage::kAlign, Stage::kDepart}));
  // The first step opens the gripper; the grasp closes it in force mode.
  ASSERT_TRUE(h.history.front().gripper.has_value());
  EXPECT_EQ(h.history.front().gripper->mode, GripperCmd::kPosition);
  EXPECT_DOUBLE_EQ(h.history.front().gripper->width, h.settings.open_width);
  EXPECT_TRUE(w.grasped);
  EXPECT_TRUE(w.force_mode);
  EXPECT_TRUE(h.status.grasped);
  EXPECT_EQ(h.status.reason, "grasped");
  EXPECT_NEAR((h.ep.translation() - w.handle0).norm(), 0.0, 0.005);
}

// Perception put the grasp point 1.5 cm too deep: the fingers close on the handle, and the arm's
// spring between the equilibrium point and the held handle is 22 N. The align stage gives way to
// it with the F/T loop; tactile alone (no F/T) keeps it.
double force_after_grasp(Strategy strategy) {
  OpHarness h;
  GraspWorld w;
  w.locked = true;
  h.strategy = strategy;
  const Eigen::Vector3d deep = w.handle0 + 0.015 * Eigen::Vector3d::UnitX();  // approach is +x
  h.door = test::door_view(HandleType::kPull, deep);
  const GraspRun r = grasp(h, w);
  EXPECT_EQ(r.result, OpResult::kDone) << h.status.reason;
  EXPECT_TRUE(w.grasped);
  return h.last_in.wrench->force_W.norm();
}

TEST(GraspOp, TheAlignGivesWayToTheSpringBetweenTheEstimateAndTheHeldHandle) {
  EXPECT_GT(force_after_grasp(Strategy::kTactileOnly), 15.0);
  EXPECT_LT(force_after_grasp(Strategy::kFused), 2.0);
}

TEST(GraspOp, HoldsThePrePoseAtLeastTheSettleTime) {
  OpHarness h;
  h.settings.pre_pose_settle_time = 3.0;  // longer than the coarse approach itself (about 1.5 s)
  GraspWorld w;
  w.locked = true;
  h.door = test::door_view(HandleType::kPull, w.handle0);
  GraspOp op(h.t);
  double fine_at = -1.0;
  h.run(w, op, 10.0, [&](const GraspOp& o) {
    if (fine_at < 0.0 && o.stage() == Stage::kFineApproach) fine_at = h.t - h.dt;
  });
  EXPECT_GT(fine_at, 3.0 - 1e-9);
  EXPECT_LT(fine_at, 3.0 + 2 * h.dt);
}

TEST(GraspOp, AGripperThatClosesWithoutTouchingIsAMistake) {
  OpHarness h;
  GraspWorld w;
  w.slippery = true;  // the fingers never feel the handle
  h.door = test::door_view(HandleType::kPull, w.handle0);
  const GraspRun r = grasp(h, w);
  ASSERT_EQ(r.result, OpResult::kMistake);
  EXPECT_EQ(h.status.reason, "gripper closed without touching the handle");
  EXPECT_FALSE(h.status.grasped);
  // Procedure 1 closed gripper_interval per step down to gripper_closed_width.
  std::vector<double> widths;
  for (const Outputs& o : h.history)
    if (o.gripper && o.gripper->mode == GripperCmd::kPosition && o.gripper->width < h.settings.open_width)
      widths.push_back(o.gripper->width);
  ASSERT_GT(widths.size(), 10u);
  for (std::size_t i = 1; i < widths.size(); ++i) EXPECT_NEAR(widths[i - 1] - widths[i], h.settings.gripper_interval, 1e-9);
  EXPECT_LT(widths.back(), h.settings.gripper_closed_width + h.settings.gripper_interval);
}

TEST(GraspOp, FingersNotBothLoadedWithinTheTimeoutIsAMistake) {
  OpHarness h;
  h.settings.grasp_timeout = 1.0;
  GraspWorld w;
  w.slippery = true;
  h.door = test::door_view(HandleType::kPull, w.handle0);
  const GraspRun r = grasp(h, w);
  ASSERT_EQ(r.result, OpResult::kMistake);
  EXPECT_NE(h.status.reason.find("grasp_timeout"), std::string::npos) << h.status.reason;
}

}  // namespace
}  // namespace ajar::planner

namespace ajar::planner {
namespace {
// A vertical pull handle (x_H up): the fingers close across it, horizontally, and every
// equilibrium point on the way is a rotation (seen: quaternions 9 % off unit sent to the arm, refused).
TEST(GraspOp, UprightPullHandleTurnsTheFingersAcrossItWithValidPoses) {
  OpHarness h;
  test::GraspWorld w;
  w.locked = true;
  h.door = test::door_view(HandleType::kPull, w.handle0);
  h.door.X_WH.linear().col(0) = -Eigen::Vector3d::UnitZ();  // fingers end along +y_W: a 90-degree turn
  h.door.X_WH.linear().col(1) = -Eigen::Vector3d::UnitX().cross(-Eigen::Vector3d::UnitZ());
  GraspOp op(h.t);
  h.run(w, op, 4.0, [&](const GraspOp&) {
    const Eigen::Matrix3d R = h.ep.linear();
    ASSERT_TRUE(R.allFinite());
    ASSERT_NEAR((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-6) << "at " << h.t;
  });
  EXPECT_NEAR(std::abs(h.ep.linear().col(1).dot(Eigen::Vector3d::UnitY())), 1.0, 1e-3);
}
}  // namespace
}  // namespace ajar::planner
