// PullOp with GraspWorld's handle already held, after a handle turn or a refusal: a turned lever or
// knob held until probe_travel, the equilibrium point a refused pull leaves, the probe's force
// against the motion, and a knob's angle by its chord once the scan lost the leaf.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "ajar/planner/ops/pull.hpp"
#include "op_harness.hpp"

namespace ajar::planner {
namespace {

using test::GraspWorld;
using test::holding;
using test::OpHarness;

// A lever turned before the pull is held turned until the latch is clear (probe_travel out): the
// loops give no way about the approach axis there, and do beyond (a lever's spring turned back
// past its latch angle re-latches the door; held all the way, a grasp is forced off its lever).
TEST(PullOp, ATurnedLeverIsHeldTurnedUntilProbeTravelThenLeftToTheLoops) {
  GraspWorld w;
  OpHarness h = holding(w, HandleType::kLever);
  h.variant.ops = {Operation::kGrasp, Operation::kRotateLever, Operation::kPull};
  h.strategy = Strategy::kFtOnly;
  PullOp op(h.settings);
  const Eigen::Vector3d z0 = h.ep.linear().col(2);
  const Eigen::Vector3d x0 = h.ep.linear().col(0);
  const auto turn_about_z = [&]() {  // the equilibrium point's turn about the approach axis [rad]
    const Eigen::Vector3d x = h.ep.linear().col(0);
    return std::atan2(x0.cross(x).dot(z0), x0.dot(x));
  };
  // The lever's spring: 0.5 N m about the approach axis on the sensor, all along.
  const auto spring = [](Inputs& in) { in.wrench->torque_W += 0.5 * in.gripper->X_WG.linear().col(2); };
  double turn_inside = 0.0;
  OpResult r = OpResult::kRunning;
  for (int i = 0; i < 3000 && r == OpResult::kRunning && h.status.travel < 0.1; ++i) {
    r = h.step(w, op, spring);
    if (h.status.travel < h.settings.probe_travel) turn_inside = std::max(turn_inside, std::abs(turn_about_z()));
  }
  ASSERT_GE(h.status.travel, 0.1) << h.status.reason;
  EXPECT_LT(turn_inside, 1e-6);
  EXPECT_GT(std::abs(turn_about_z()), 1.0 * M_PI / 180.0);
}

// A knob turned before the pull, the gripper measured 10 degrees behind the equilibrium point
// about the approach axis (the knob's spring holds it back): the equilibrium point keeps that
// lead until probe_travel, takes the gripper's orientation there (the turn let go), and no loop
// turns it about the axis after.
TEST(PullOp, ATurnedKnobIsHeldUntilProbeTravelThenItsTurnLetGo) {
  GraspWorld w;
  OpHarness h = holding(w, HandleType::kKnob);
  h.variant.ops = {Operation::kGrasp, Operation::kRotateKnob, Operation::kPull};
  h.strategy = Strategy::kFtOnly;
  const Eigen::Vector3d z0 = h.ep.linear().col(2);
  const Eigen::Matrix3d lag = Eigen::AngleAxisd(-10.0 * M_PI / 180.0, z0).toRotationMatrix();
  const auto behind = [&](Inputs& in) {
    in.gripper->X_WG.linear() = lag * in.gripper->X_WG.linear();
    in.wrench->torque_W += 0.5 * z0;  // the knob's spring on the sensor
  };
  // The turn from a to b about the approach axis [rad] (the loops may still tilt about the others).
  const auto angle = [&](const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
    const Eigen::Vector3d xa = a.col(0), xb = b.col(0);
    return std::abs(std::atan2(xa.cross(xb).dot(z0), xa.dot(xb)));
  };
  PullOp op(h.settings);
  const Eigen::Matrix3d R_start = h.ep.linear();
  double moved_inside = 0.0, moved_after = 0.0, at_let_go = 1.0;
  std::optional<Eigen::Matrix3d> R_let_go;
  OpResult r = OpResult::kRunning;
  for (int i = 0; i < 3000 && r == OpResult::kRunning && h.status.travel < 0.1; ++i) {
    r = h.step(w, op, behind);
    if (h.status.travel < h.settings.probe_travel) {
      moved_inside = std::max(moved_inside, angle(R_start, h.ep.linear()));
    } else if (!R_let_go) {
      R_let_go = h.ep.linear();
      at_let_go = angle(h.ep.linear(), h.last_in.gripper->X_WG.linear());
    } else {
      moved_after = std::max(moved_after, angle(*R_let_go, h.ep.linear()));
    }
  }
  ASSERT_GE(h.status.travel, 0.1) << h.status.reason;
  ASSERT_TRUE(R_let_go.has_value());
  EXPECT_LT(moved_inside, 1e-6);
  EXPECT_LT(at_let_go, 1e-3);
  EXPECT_LT(moved_after, 0.3 * M_PI / 180.0);  // held: unheld, the spring turns it by degrees (the lever above)
}

// A knob's leaf seen by the scan up to 12 degrees, then lost (the arm across it): the angle goes
// on as the TCP's chord from the start on the circle that leaf angle and chord gave, and the pull
// is done with the leaf at leaf_done_angle.
TEST(PullOp, AKnobsLostLeafGoesOnByTheChordOnItsCircle) {
  GraspWorld w;
  w.K_rot = 0.0;
  OpHarness h = holding(w, HandleType::kKnob);
  h.variant.ops = {Operation::kGrasp, Operation::kRotateKnob, Operation::kPull};
  h.settings.leaf_angle_delay = 0.0;
  PullOp op(h.settings);
  OpResult r = OpResult::kRunning;
  for (int i = 0; i < 5000 && r == OpResult::kRunning; ++i) {
    r = h.step(w, op, [&](Inputs& in) {
      MotionView m;
      m.reference_valid = true;
      m.leaf_angle_valid = w.q < 12.0 * M_PI / 180.0;
      m.leaf_angle = m.leaf_angle_valid ? w.q : 0.0;
      m.leaf_inlier_points = m.leaf_angle_valid ? 50 : 0;
      in.motion = m;
    });
  }
  ASSERT_EQ(r, OpResult::kDone) << h.status.reason;
  EXPECT_EQ(h.status.reason, "door turned past leaf_done_angle (the chord on the circle of the last leaf angle)");
  EXPECT_NEAR(w.q, h.settings.leaf_done_angle, 1.5 * M_PI / 180.0);
}

// The refused pull lets the spring go at the measured gripper, not pull_unload ahead of it: the
// other direction takes over still holding the handle and must not start against a load into the
// door (a heavy leaf's inertia then reads as a stop within probe_travel). The orientation stays
// the equilibrium point's: it holds a turned handle turned.
TEST(PullOp, ARefusedPullLeavesTheEquilibriumPointAtTheGripper) {
  GraspWorld w;
  w.locked = true;
  OpHarness h = holding(w);
  PullOp op(h.settings);
  // The gripper measured 5 degrees behind the equilibrium point about its approach axis, as a
  // turned handle's spring holds it back.
  const auto lagging = [](Inputs& in) {
    in.gripper->X_WG.linear() = in.gripper->X_WG.linear() * Eigen::AngleAxisd(-5.0 * M_PI / 180.0, Eigen::Vector3d::UnitZ());
  };
  OpResult r = OpResult::kRunning;
  Pose ep_before = h.ep;
  for (int i = 0; i < 500 && r == OpResult::kRunning; ++i) {
    ep_before = h.ep;
    r = h.step(w, op, lagging);
  }
  ASSERT_EQ(r, OpResult::kDone) << h.status.reason;
  ASSERT_TRUE(h.evidence.direction_refused);
  EXPECT_LT((h.ep.translation() - h.last_in.gripper->X_WG.translation()).norm(), 1e-9);
  // Its orientation stays where it was, holding the handle turned, not the gripper's.
  EXPECT_LT(Eigen::AngleAxisd(h.ep.linear().transpose() * ep_before.linear()).angle(), 1e-9);
  EXPECT_GT(Eigen::AngleAxisd(h.ep.linear().transpose() * h.last_in.gripper->X_WG.linear()).angle(), 1.0 * M_PI / 180.0);
}

// A grasped push taking over from a refused pull starts with the pull's load still on the sensor,
// along the push: that is no refusal, the probe reads only the force against the motion.
TEST(PullOp, AForceAlongTheMotionIsNoRefusal) {
  GraspWorld w;
  w.opens_away = true;
  OpHarness h = holding(w);
  h.variant = make_variant(HandleType::kPull, Direction::kPush, 0);
  PullOp op(h.settings, PullOp::Sense::kPush);
  int steps = 0;
  OpResult r = OpResult::kRunning;
  for (; steps < 3000 && r == OpResult::kRunning; ++steps) {
    r = h.step(w, op, [&](Inputs& in) {
      // 26 N along +z_G (the push's way) for the first 0.3 s, as a decaying pull leaves it.
      if (steps < 15) in.wrench->force_W += 26.0 * in.gripper->X_WG.linear().col(2);
    });
  }
  ASSERT_EQ(r, OpResult::kDone) << h.status.reason;
  EXPECT_FALSE(h.evidence.direction_refused) << h.status.reason;
  EXPECT_TRUE(h.evidence.goal_reached) << h.status.reason;
}

// A grasped knob holds no torque about the vertical (K_rot 0: its two finger contacts pivot on
// the round knob), and a torque about the vertical on the sensor (1 N m, the arm's load)
// turns the loops' gripper on. Past probe_travel a knob's grasped push keeps the heading it began
// with; unheld, the loops turn it (seen: 37 degrees on a knob door at 23, the wrist then at the
// latch-side jamb, 53 N sideways).
double knob_push_heading_change_deg(double steer_rate) {
  GraspWorld w;
  w.opens_away = true;
  w.K_rot = 0.0;
  OpHarness h = holding(w, HandleType::kKnob);
  h.strategy = Strategy::kFtOnly;  // the tactile theta of GraspWorld would hold the yaw itself
  h.settings.knob_steer_rate = steer_rate;
  const Eigen::Vector3d z0 = h.ep.linear().col(2);
  PullOp op(h.settings, PullOp::Sense::kPush);
  OpResult r = OpResult::kRunning;
  while (r == OpResult::kRunning && w.q < 0.4 && h.t < 60.0)
    r = h.step(w, op, [](Inputs& in) { in.wrench->torque_W += 1.0 * Eigen::Vector3d::UnitZ(); });
  EXPECT_EQ(r, OpResult::kRunning) << h.status.reason;
  EXPECT_GE(w.q, 0.4);  // the door went 23 degrees with the heading held
  const Eigen::Vector3d z = h.ep.linear().col(2);
  return std::abs(std::atan2(z0.x() * z.y() - z0.y() * z.x(), z0.x() * z.x() + z0.y() * z.y())) * 180.0 / M_PI;
}

TEST(PullOp, AKnobsGraspedPushKeepsTheHeadingItBeganWith) {
  EXPECT_LT(knob_push_heading_change_deg(PlannerSettings{}.knob_steer_rate), 0.5);
  EXPECT_GT(knob_push_heading_change_deg(1e-9), 10.0);  // unheld: the loops turn it
}

}  // namespace
}  // namespace ajar::planner
