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

// The observation the turn starts from was taken with the hand on the lever and calls it a bar:
// its grasp point in the middle, both tips as far from it (the right one a hair nearer). The
// pivot is the tip farther from the gripper, which holds the free end, never the free end itself.
TEST(RotateOp, ALeverSeenAsABarInTheHandStillTurnsAboutThePivotAwayFromTheGripper) {
  OpHarness h = grasped_lever(1);
  h.door.grasp_point_W = Eigen::Vector3d(0.70, 0.0100, 1.0);  // mid-bar: 6.00 cm to the left tip, 5.98 to the right
  h.door.tip_left_W = Eigen::Vector3d(0.70, 0.07, 1.0);
  h.door.tip_right_W = Eigen::Vector3d(0.70, -0.0498, 1.0);
  FreeWorld w;
  w.X_WG = h.ep;  // the gripper holds the lever 4 cm from its free (left) end
  RotateOp op(RotateOp::Handle::kLever);
  const Eigen::Vector3d pivot = h.door.tip_right_W;
  const double r0 = (h.ep.translation() - pivot).norm();
  ASSERT_EQ(h.run(w, op, 10.0), OpResult::kDone) << h.status.reason;
  const Eigen::Vector3d v = h.ep.translation() - pivot;
  EXPECT_NEAR(v.norm(), r0, 1e-9);  // on the arc about the right tip
  EXPECT_LT(v.z(), -0.05);          // the free end went well down (0.08 m from the pivot, 70 degrees)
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
  EXPECT_EQ(h.status.reason, "handle turned");
  // Measured on the gripper, which follows one loop step behind.
  const double one_step = h.settings.turn_speed * h.dt;
  EXPECT_NEAR(h.status.angle, h.settings.knob_turn_angle, one_step + 1e-9);
  EXPECT_NEAR((h.ep.translation() - h.door.knob_center_W).norm(), 0.0, 1e-9);  // turned in place
  // The robot looks along +x (-n): a turn it sees counter-clockwise is a negative rotation
  // about +x.
  const Eigen::Vector3d finger_a = h.ep.linear().col(1);
  const double about_x = std::atan2(finger_a0.cross(finger_a).dot(Eigen::Vector3d::UnitX()), finger_a0.dot(finger_a));
  EXPECT_NEAR(about_x, -h.settings.knob_turn_angle, 2 * one_step + 1e-6);
}

// A gripper that lags its equilibrium point's turn by 15 % (the knob's spring against the arm's
// rotational compliance), and whose turn stops at `stop` [rad] (the knob's end).
struct LaggingKnobWorld {
  Pose X_WG = test::start_pose();
  Pose ep0 = test::start_pose();
  Eigen::Vector3d axis = -Eigen::Vector3d::UnitX();  // the door normal
  double stop = 10.0;
  Inputs step(const Outputs& out, double) {
    const double commanded = turn_about(ep0.linear(), out.X_WG_eq.linear(), axis);
    const double turned = std::clamp(0.85 * commanded, -stop, stop);
    X_WG = out.X_WG_eq;
    X_WG.linear() = Eigen::AngleAxisd(turned, axis).toRotationMatrix() * ep0.linear();
    Inputs in;
    GripperView g;
    g.X_WG = X_WG;
    g.X_WG_eq = out.X_WG_eq;
    in.gripper = g;
    in.wrench = WrenchView{};
    return in;
  }
};

OpHarness grasped_knob() {
  OpHarness h;
  h.door = test::door_view(HandleType::kKnob, Eigen::Vector3d(0.70, 0.0, 1.0));
  h.variant = make_variant(HandleType::kKnob, Direction::kPull, 1);
  h.ep.translation() = h.door.knob_center_W;
  return h;
}

TEST(RotateOp, AKnobTurnsUntilTheGripperMeasuredTheAngleLeadingItAtMostTheLead) {
  OpHarness h = grasped_knob();
  LaggingKnobWorld w;
  w.ep0 = h.ep;
  RotateOp op(RotateOp::Handle::kKnob);
  double largest_lead = 0.0;
  const OpResult r = h.run(w, op, 10.0, [&](const RotateOp&) {
    const double commanded = std::abs(turn_about(w.ep0.linear(), h.ep.linear(), w.axis));
    const double measured = std::abs(turn_about(w.ep0.linear(), w.X_WG.linear(), w.axis));
    largest_lead = std::max(largest_lead, commanded - measured);
  });
  ASSERT_EQ(r, OpResult::kDone) << h.status.reason;
  EXPECT_EQ(h.status.reason, "handle turned");
  EXPECT_GE(h.status.angle, h.settings.knob_turn_angle);  // measured, not commanded
  EXPECT_GT(largest_lead, 0.1);                            // the command went past the angle
  EXPECT_LE(largest_lead, h.settings.turn_max_lead + 1e-6);
}

// A knob turned against its stop: the fingers slide round it and their forces fall. The turn is
// refused (a mistake the planner takes as "not this way"), not carried on until the grasp is lost.
TEST(RotateOp, FingersSlidingRoundTheHandleRefuseTheTurn) {
  OpHarness h = grasped_knob();
  FreeWorld w;
  w.X_WG = h.ep;
  RotateOp op(RotateOp::Handle::kKnob);
  double grip = 18.0;
  OpResult r = OpResult::kRunning;
  while (r == OpResult::kRunning && h.t < 5.0) {
    r = h.step(w, op, [&](Inputs& in) {
      in.tactile->force_a = grip + 1.0;
      in.tactile->force_b = grip;
    });
    if (h.t > 0.6) grip = std::max(5.0, grip - 0.2);  // sliding from 0.6 s on
  }
  ASSERT_EQ(r, OpResult::kMistake) << h.status.reason;
  EXPECT_TRUE(h.evidence.turn_refused);
  EXPECT_NE(h.status.reason.find("does not turn this way"), std::string::npos) << h.status.reason;
  EXPECT_LT(h.t, 1.5);  // 40 % down, well before the turn's end
}

// A lever turning as it should loads one finger and unloads the other: the turn goes on.
TEST(RotateOp, ALeverShiftingItsLoadBetweenTheFingersIsNotRefused) {
  OpHarness h = grasped_lever(1);
  FreeWorld w;
  w.X_WG = h.ep;
  RotateOp op(RotateOp::Handle::kLever);
  OpResult r = OpResult::kRunning;
  while (r == OpResult::kRunning && h.t < 10.0) {
    r = h.step(w, op, [&](Inputs& in) {
      in.tactile->force_a = 20.0 + 12.0 * std::min(1.0, h.t);
      in.tactile->force_b = 20.0 - 12.0 * std::min(1.0, h.t);
    });
  }
  ASSERT_EQ(r, OpResult::kDone) << h.status.reason;
  EXPECT_EQ(h.status.reason, "handle turned");
  EXPECT_FALSE(h.evidence.turn_refused);
}

TEST(RotateOp, SteadyFingersKeepTheTurnGoing) {
  OpHarness h = grasped_knob();
  FreeWorld w;
  w.X_WG = h.ep;
  RotateOp op(RotateOp::Handle::kKnob);
  OpResult r = OpResult::kRunning;
  while (r == OpResult::kRunning && h.t < 10.0) {
    r = h.step(w, op, [&](Inputs& in) {
      in.tactile->force_a = 17.0 + std::sin(h.t * 7.0);  // the grasp's wobble
      in.tactile->force_b = 18.5;
    });
  }
  ASSERT_EQ(r, OpResult::kDone) << h.status.reason;
  EXPECT_FALSE(h.evidence.turn_refused);
}

TEST(RotateOp, AKnobAtItsStopShortOfTheAngleEndsAfterTheExtraTime) {
  OpHarness h = grasped_knob();
  LaggingKnobWorld w;
  w.ep0 = h.ep;
  w.stop = 1.0;  // 57 degrees
  RotateOp op(RotateOp::Handle::kKnob);
  ASSERT_EQ(h.run(w, op, 20.0), OpResult::kDone) << h.status.reason;
  EXPECT_EQ(h.status.reason, "knob turned only 57 of 70 degrees");
  EXPECT_NEAR(h.t, h.settings.knob_turn_angle / h.settings.turn_speed + h.settings.turn_extra_time, 0.1);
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

// A held lever that turns about its real pivot, in the door plane x = 0.70: the gripper is where
// the lever lets it be (the point of the lever's circle nearest the equilibrium point), and the
// arm's spring between the two is the force on the F/T sensor.
struct HeldLeverWorld {
  Eigen::Vector3d pivot{0.70, -0.03, 1.0};  // real: 2 cm in from the tip perception saw
  double radius = 0.06;                     // the grasp at y = 0.03
  double K = 1500.0;                        // [N/m]
  double max_force = 0.0;
  Pose X_WG = test::start_pose();
  Inputs step(const Outputs& out, double) {
    Eigen::Vector3d v = out.X_WG_eq.translation() - pivot;
    v.x() = 0.0;
    X_WG = out.X_WG_eq;
    X_WG.translation() = pivot + radius * v.normalized();
    Inputs in;
    GripperView g;
    g.X_WG = X_WG;
    g.X_WG_eq = out.X_WG_eq;
    in.gripper = g;
    WrenchView w;
    w.force_W = K * (X_WG.translation() - out.X_WG_eq.translation());
    in.wrench = w;
    max_force = std::max(max_force, w.force_W.norm());
    return in;
  }
};

double peak_force_of_turn(Strategy strategy) {
  OpHarness h = grasped_lever(1);  // perceived pivot: the seen tip at y = -0.05
  h.strategy = strategy;
  HeldLeverWorld w;
  w.X_WG = h.ep;
  RotateOp op(RotateOp::Handle::kLever);
  EXPECT_EQ(h.run(w, op, 10.0), OpResult::kDone) << h.status.reason;
  return w.max_force;
}

// The turn about perception's pivot, 2 cm off the real one, drags the grasp off the lever's
// circle: the compliant turn gives way across the arc, a rigid one (tactile alone) builds up.
TEST(RotateOp, TheTurnGivesWayToAPivotPerceptionMisplaced) {
  EXPECT_GT(peak_force_of_turn(Strategy::kTactileOnly), 20.0);
  EXPECT_LT(peak_force_of_turn(Strategy::kFused), 10.0);
}

// A lever at its stop in the sense it is turned: the gripper twists round it in place, its TCP
// where the grasp left it (seen: 2 mm of travel for the equilibrium point's 3.7 cm). `follow` is
// the share of the equilibrium point's travel the TCP makes: 0 for a lever that stays, about 0.6
// for one that turns against its spring (seen: 2.4 cm for 3.6).
struct FollowingWorld {
  double follow = 0.0;
  Pose X_WG = test::start_pose();
  Eigen::Vector3d p0 = Eigen::Vector3d::Zero();
  bool started = false;
  Inputs step(const Outputs& out, double) {
    if (!started) p0 = out.X_WG_eq.translation();
    started = true;
    X_WG = out.X_WG_eq;  // the orientation follows (it twists round the lever)
    X_WG.translation() = p0 + follow * (out.X_WG_eq.translation() - p0);
    Inputs in;
    GripperView g;
    g.X_WG = X_WG;
    g.X_WG_eq = out.X_WG_eq;
    in.gripper = g;
    in.wrench = WrenchView{};
    in.tactile = TactileView{};
    return in;
  }
};

TEST(RotateOp, ALeverTheGripperTwistsRoundInPlaceRefusesTheTurn) {
  OpHarness h = grasped_lever(1);  // grasped 8 cm from the pivot
  FollowingWorld w;
  w.X_WG = h.ep;
  RotateOp op(RotateOp::Handle::kLever);
  const Pose ep0 = h.ep;
  double refused_at = -1.0;
  const OpResult r = h.run(w, op, 10.0, [&](const RotateOp& o) {
    if (refused_at < 0.0 && o.stage() == RotateOp::Stage::kUnwinding) refused_at = h.t;
  });
  ASSERT_EQ(r, OpResult::kMistake) << h.status.reason;
  EXPECT_TRUE(h.evidence.turn_refused);
  EXPECT_NE(h.status.reason.find("does not turn this way"), std::string::npos) << h.status.reason;
  // Refused at an arc of lever_follow_arc: 3 cm of 8 cm is 0.375 rad, 0.72 s at 30 deg/s.
  const double at = h.settings.lever_follow_arc / 0.08 / h.settings.turn_speed;
  EXPECT_NEAR(refused_at, at, 3 * h.dt);
  EXPECT_LT(h.status.angle, h.settings.lever_turn_angle / 2);
  // Then turned back to where it began before the mistake, untwisting the grasp (as fast).
  EXPECT_LT((h.ep.translation() - ep0.translation()).norm(), 1e-3);
  EXPECT_LT(rotation_angle(h.ep.linear(), ep0.linear()), 2e-3);
  EXPECT_NEAR(h.t, 2 * at, 6 * h.dt);
}

TEST(RotateOp, ALeverTheGripperFollowsBehindTheEquilibriumPointTurnsToTheEnd) {
  OpHarness h = grasped_lever(1);
  FollowingWorld w;
  w.follow = 0.5;  // below the 0.6 seen, well above lever_follow_ratio
  w.X_WG = h.ep;
  RotateOp op(RotateOp::Handle::kLever);
  ASSERT_EQ(h.run(w, op, 10.0), OpResult::kDone) << h.status.reason;
  EXPECT_EQ(h.status.reason, "handle turned");
  EXPECT_FALSE(h.evidence.turn_refused);
}

}  // namespace
}  // namespace ajar::planner
