// PullOp alone (ops/pull.hpp) with GraspWorld's handle already held: door and drawer goals, the
// force stop counted in loop steps, the stall, the runaway guard.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>

#include "ajar/planner/ops/pull.hpp"
#include "op_harness.hpp"

namespace ajar::planner {
namespace {

using test::GraspWorld;
using test::OpHarness;
using test::holding;

TEST(PullOp, ADoorIsDecidedAfterTheDecisionTravelAndDoneAtItsAngle) {
  GraspWorld w;
  OpHarness h = holding(w);
  PullOp op(h.settings);
  double decided_at = -1.0;
  const OpResult r = h.run(w, op, 60.0, [&](const PullOp&) {
    if (decided_at < 0.0 && h.status.object_kind != ObjectKind::kUnknown) decided_at = h.status.travel;
  });
  ASSERT_EQ(r, OpResult::kDone) << h.status.reason;
  EXPECT_EQ(h.status.reason, "door turned past door_done_angle (the handle path's angle)");
  EXPECT_EQ(h.status.object_kind, ObjectKind::kDoor);
  EXPECT_TRUE(h.evidence.goal_reached);
  EXPECT_TRUE(h.evidence.door_motion_seen);
  EXPECT_GE(decided_at, h.settings.door_decision_travel);
  EXPECT_LT(decided_at, h.settings.door_decision_travel + 0.01);
  EXPECT_NEAR(w.q, h.settings.door_done_angle, 2.0 * M_PI / 180.0);
  EXPECT_NEAR(h.evidence.open_travel, h.status.travel, 1e-12);
  EXPECT_LT(w.max_force, h.settings.force_limit);
}

TEST(PullOp, ALeverIsOnADoorFromTheStart) {
  GraspWorld w;
  OpHarness h = holding(w, HandleType::kLever);
  PullOp op(h.settings);
  h.step(w, op);  // sets up
  h.step(w, op);
  EXPECT_EQ(h.status.object_kind, ObjectKind::kDoor);
}

// Perception's fixture decides door or drawer before any travel: a drawer front seen holding a
// handle taken for a lever is pulled as a drawer (to drawer_done_travel), not as a lever's door.
TEST(PullOp, AFixtureSeenAsADrawerIsPulledAsADrawerWhateverTheHandle) {
  GraspWorld w;
  w.drawer = true;
  OpHarness h = holding(w, HandleType::kLever);
  h.door.fixture = ObjectKind::kDrawer;
  PullOp op(h.settings);
  h.step(w, op);  // sets up
  h.step(w, op);
  EXPECT_EQ(h.status.object_kind, ObjectKind::kDrawer);
  ASSERT_EQ(h.run(w, op, 60.0), OpResult::kDone) << h.status.reason;
  EXPECT_EQ(h.status.reason, "drawer past drawer_done_travel");
  EXPECT_NEAR(w.q, h.settings.drawer_done_travel, 0.01);
}

TEST(PullOp, AFixtureSeenAsADoorIsADoorFromTheStart) {
  GraspWorld w;
  OpHarness h = holding(w, HandleType::kKnob);
  h.door.fixture = ObjectKind::kDoor;
  PullOp op(h.settings);
  h.step(w, op);  // sets up
  h.step(w, op);
  EXPECT_EQ(h.status.object_kind, ObjectKind::kDoor);
  EXPECT_LT(h.status.travel, h.settings.door_decision_travel);
}

// A knob turns in the fingers: the gripper keeps its yaw (no torque on the grasp) while the handle
// runs on its circle about the hinge. The path's curvature still says door.
TEST(PullOp, AGraspThatDoesNotTurnWithTheDoorIsStillADoorByItsPath) {
  GraspWorld w;
  w.K_rot = 0.0;
  OpHarness h = holding(w, HandleType::kKnob);
  PullOp op(h.settings);
  const OpResult r = h.run(w, op, 60.0);
  ASSERT_EQ(r, OpResult::kDone) << h.status.reason;
  EXPECT_EQ(h.status.object_kind, ObjectKind::kDoor);
  EXPECT_EQ(h.status.reason, "door turned past door_done_angle (the handle path's angle)");
  EXPECT_NEAR(w.q, h.settings.door_done_angle, 2.0 * M_PI / 180.0);
}

// A latched door: the force rises within the first millimetres. The pull ends at probe_force,
// unloaded, with the evidence that the door does not open this way.
TEST(PullOp, ADoorThatDoesNotComeEndsThePullAtTheProbeForce) {
  GraspWorld w;
  w.locked = true;
  OpHarness h = holding(w);
  PullOp op(h.settings);
  ASSERT_EQ(h.run(w, op, 10.0), OpResult::kDone) << h.status.reason;
  EXPECT_TRUE(h.evidence.direction_refused);
  EXPECT_NE(h.status.reason.find("the door does not come this way"), std::string::npos) << h.status.reason;
  EXPECT_LT(w.max_force, h.settings.probe_force + 5.0);
  EXPECT_LT(h.status.travel, h.settings.probe_travel);
}

// A knob's grasp whose yaw leads the door three times over (seen: its point contacts hold no
// torque about the vertical): done at the door's angle by the path, not at a third of it by the yaw.
TEST(PullOp, AKnobYawingAheadOfTheDoorIsDoneByThePathNotTheYaw) {
  GraspWorld w;
  OpHarness h = holding(w, HandleType::kKnob);
  PullOp op(h.settings);
  OpResult r = OpResult::kRunning;
  for (int i = 0; i < 3000 && r == OpResult::kRunning; ++i) {
    r = h.step(w, op, [&](Inputs& in) {
      in.gripper->X_WG.linear() = Eigen::AngleAxisd(-3.0 * w.q, Eigen::Vector3d::UnitZ()) * in.gripper->X_WG.linear();
    });
  }
  ASSERT_EQ(r, OpResult::kDone) << h.status.reason;
  EXPECT_EQ(h.status.reason, "door turned past door_done_angle (the handle path's angle)");
  EXPECT_NEAR(w.q, h.settings.door_done_angle, 2.0 * M_PI / 180.0);
}

// A lever held firmly: its gripper's yaw counts too, and the larger of yaw and path stops the pull
// (the path reads low when the grasp slides along the handle: seen 35 degrees with the leaf at 61).
TEST(PullOp, ALeversPullStopsOnTheLargerOfYawAndPath) {
  GraspWorld w;
  OpHarness h = holding(w, HandleType::kLever);
  PullOp op(h.settings);
  OpResult r = OpResult::kRunning;
  for (int i = 0; i < 3000 && r == OpResult::kRunning; ++i) {
    r = h.step(w, op, [&](Inputs& in) {
      in.gripper->X_WG.linear() = Eigen::AngleAxisd(-0.3 * w.q, Eigen::Vector3d::UnitZ()) * in.gripper->X_WG.linear();
    });
  }
  ASSERT_EQ(r, OpResult::kDone) << h.status.reason;
  EXPECT_EQ(h.status.reason, "door turned past door_done_angle (the handle path's angle)");
  EXPECT_NEAR(w.q * 1.3, h.settings.door_done_angle, 2.0 * M_PI / 180.0);  // the yaw's 35, the door's 27
}

// The same operation pushes a grasped handle on a door that opens away: forward along its arc,
// the compliance loops keeping the force low, done at the door's angle.
TEST(PullOp, PushingAGraspedHandleFollowsTheArcAwayToTheDoneAngle) {
  GraspWorld w;
  w.opens_away = true;
  OpHarness h = holding(w, HandleType::kKnob);
  PullOp op(h.settings, PullOp::Sense::kPush);
  const OpResult r = h.run(w, op, 60.0);
  ASSERT_EQ(r, OpResult::kDone) << h.status.reason;
  EXPECT_EQ(h.status.object_kind, ObjectKind::kDoor);
  EXPECT_EQ(h.status.reason, "door turned past door_done_angle (the handle path's angle)");
  EXPECT_TRUE(h.evidence.goal_reached);
  EXPECT_NEAR(w.q, h.settings.door_done_angle, 2.0 * M_PI / 180.0);
  EXPECT_LT(w.max_force, h.settings.force_limit - h.settings.force_stop_margin);
}

TEST(PullOp, ADrawerIsDoneAtItsTravel) {
  GraspWorld w;
  w.drawer = true;
  OpHarness h = holding(w);
  PullOp op(h.settings);
  ASSERT_EQ(h.run(w, op, 60.0), OpResult::kDone) << h.status.reason;
  EXPECT_EQ(h.status.reason, "drawer past drawer_done_travel");
  EXPECT_EQ(h.status.object_kind, ObjectKind::kDrawer);
  EXPECT_NEAR(w.q, h.settings.drawer_done_travel, 0.01);
}

// The force stop waits pull_limit_steps loop steps above the stop level, at any loop rate: one
// spike is not the limit.
void expect_stop_after_limit_steps(double dt) {
  GraspWorld w;
  OpHarness h = holding(w);
  h.dt = dt;
  h.settings.probe_force = 1000.0;  // the door came some way: past the probe
  PullOp op(h.settings);
  const double over = h.settings.force_limit - h.settings.force_stop_margin + 1.0;
  auto press = [over](Inputs& in) { in.wrench->force_W = Eigen::Vector3d(over, 0, 0); };
  ASSERT_EQ(h.step(w, op), OpResult::kRunning);         // sets up
  ASSERT_EQ(h.step(w, op, press), OpResult::kRunning);  // a spike
  ASSERT_EQ(h.step(w, op), OpResult::kRunning);         // gone
  for (uint32_t i = 1; i < h.settings.pull_limit_steps; ++i)
    ASSERT_EQ(h.step(w, op, press), OpResult::kRunning) << "step " << i << " above the stop level";
  ASSERT_EQ(h.step(w, op, press), OpResult::kDone);
  EXPECT_EQ(h.status.reason, "pull force above force_limit");
  // Unloaded: the equilibrium point pull_unload ahead of the measured gripper, along z_G.
  const Pose& X = w.X_WG;
  EXPECT_NEAR((h.ep.translation() - X.translation() - h.settings.pull_unload * X.linear().col(2)).norm(), 0.0, 1e-9);
}

TEST(PullOp, TheForceStopCountsLoopStepsAt50Hz) { expect_stop_after_limit_steps(0.02); }
TEST(PullOp, TheForceStopCountsLoopStepsAt100Hz) { expect_stop_after_limit_steps(0.01); }

TEST(PullOp, AGripperThatDoesNotAdvanceStallsThePull) {
  GraspWorld w;
  w.reach_min_x = 0.62;  // the arm's reach stops the gripper a few degrees open
  OpHarness h = holding(w);
  h.settings.base_follow_max = 0.0;  // and the base does not back away
  PullOp op(h.settings);
  const OpResult r = h.run(w, op, 60.0);
  ASSERT_EQ(r, OpResult::kDone) << h.status.reason;
  EXPECT_EQ(h.status.reason, "the pull stalled (the gripper did not advance 10 mm in 5 s)");
  EXPECT_FALSE(h.evidence.goal_reached);
  EXPECT_NEAR((h.ep.translation() - w.X_WG.translation()).norm(), 0.0, 1e-9);  // stopped where it is
}

// Stopped by the arm's reach between what counts as open (35 degrees) and a goal set past it
// (40): the door is open, and the check is told so.
TEST(PullOp, AStallPastTheOpenAngleShortOfTheGoalHasOpenedTheDoor) {
  GraspWorld w;
  const double stop = 37.5 * M_PI / 180.0;
  w.reach_min_x = w.handle(stop).x();  // the arm's reach stops the gripper there
  OpHarness h = holding(w);
  h.settings.base_follow_max = 0.0;
  h.settings.door_done_angle = 40.0 * M_PI / 180.0;  // a goal set past what counts as open
  ASSERT_GT(stop, h.settings.door_open_angle);
  ASSERT_LT(stop, h.settings.door_done_angle);
  PullOp op(h.settings);
  ASSERT_EQ(h.run(w, op, 60.0), OpResult::kDone) << h.status.reason;
  EXPECT_EQ(h.status.reason,
            "the pull stalled (the gripper did not advance 10 mm in 5 s), the door past door_open_angle (the handle path's angle)");
  EXPECT_TRUE(h.evidence.goal_reached);
  EXPECT_NEAR(w.q, stop, 1.0 * M_PI / 180.0);
}

// The elbow stops the wrist 0.44 m from the shoulder: without the base the pull stalls some
// degrees open; with it, the base backs away, keeping the wrist pull_keep_wrist_distance from the
// shoulder, and the door reaches its angle. The base stops with the pull.
PullOp pull_at_the_elbow_limit(GraspWorld& w, OpHarness& h) {
  w.min_wrist_distance = 0.44;
  w.shoulder0 = h.shoulder_W;
  PullOp op(h.settings);
  return op;
}

TEST(PullOp, AtTheElbowsLimitWithoutTheBaseThePullStalls) {
  GraspWorld w;
  OpHarness h = holding(w);
  h.settings.base_follow_max = 0.0;
  PullOp op = pull_at_the_elbow_limit(w, h);
  ASSERT_EQ(h.run(w, op, 60.0), OpResult::kDone) << h.status.reason;
  EXPECT_EQ(h.status.reason, "the pull stalled (the gripper did not advance 10 mm in 5 s)");
  EXPECT_LT(w.q, h.settings.door_done_angle - 5.0 * M_PI / 180.0);
}

TEST(PullOp, TheBaseBacksAwaySoTheArmNeverFoldsIntoItsLimits) {
  GraspWorld w;
  OpHarness h = holding(w);
  PullOp op = pull_at_the_elbow_limit(w, h);
  double closest = 1e9;
  const OpResult r = h.run(w, op, 60.0, [&](const PullOp&) {
    const Eigen::Vector3d wrist = w.X_WG.translation() - h.settings.wrist_to_tcp * w.X_WG.linear().col(2);
    closest = std::min(closest, (wrist - h.shoulder_W).norm());
  });
  ASSERT_EQ(r, OpResult::kDone) << h.status.reason;
  EXPECT_EQ(h.status.reason, "door turned past door_done_angle (the handle path's angle)");
  EXPECT_NEAR(w.q, h.settings.door_done_angle, 2.0 * M_PI / 180.0);
  EXPECT_GT(w.base_x, -h.settings.base_follow_max - 1e-9);
  EXPECT_LT(w.base_x, -0.04);  // it did back away (the arc comes 0.34 m towards the robot)
  EXPECT_NEAR(h.shoulder_W.x() - w.shoulder0.x(), w.base_x, 1e-9);
  EXPECT_GT(closest, h.settings.pull_keep_wrist_distance - 0.03);  // the lag of a proportional follower
  EXPECT_LT(w.max_force, h.settings.force_limit - h.settings.force_stop_margin);
  const std::optional<BaseCmd> last_base = test::last_base_command(h.history);
  ASSERT_TRUE(last_base.has_value());
  EXPECT_EQ(last_base->vx, 0.0);  // the last base command stopped it
  EXPECT_EQ(last_base->vy, 0.0);
}

// A grasped push goes away from the robot: the base never backs away from it, however close the
// wrist is to the shoulder.
TEST(PullOp, AGraspedPushNeverBacksTheBaseAway) {
  GraspWorld w;
  w.opens_away = true;
  OpHarness h = holding(w, HandleType::kKnob);
  h.shoulder_W.x() = 0.2;  // the wrist starts closer than pull_keep_wrist_distance
  PullOp op(h.settings, PullOp::Sense::kPush);
  ASSERT_EQ(h.run(w, op, 60.0), OpResult::kDone) << h.status.reason;
  EXPECT_EQ(w.base_x, 0.0);
  EXPECT_EQ(op.base_travel(), 0.0);
}

// The shoulder 1.1 m from the handle: the push would stretch the arm; the base comes after it,
// but stops base_door_clearance before the door's plane (x = 0.7 + the handle's standoff).
TEST(PullOp, AGraspedPushBringsTheBaseAfterTheHandleShortOfTheDoor) {
  GraspWorld w;
  w.opens_away = true;
  OpHarness h = holding(w, HandleType::kKnob);
  h.shoulder_W.x() = -0.4;
  h.settings.base_door_clearance = 0.9;
  PullOp op(h.settings, PullOp::Sense::kPush);
  double farthest_forward = -1.0;
  ASSERT_EQ(h.run(w, op, 60.0, [&](const PullOp&) { farthest_forward = std::max(farthest_forward, h.shoulder_W.x()); }),
            OpResult::kDone) << h.status.reason;
  EXPECT_EQ(h.status.reason, "door turned past door_done_angle (the handle path's angle)");
  EXPECT_GT(op.base_travel(), 0.05);
  // The door's normal is -x: the shoulder stays at x <= 0.7 - 0.9, up to one step of the base.
  EXPECT_LE(farthest_forward, 0.7 - 0.9 + h.settings.base_speed * h.dt + 1e-9);
}

TEST(PullOp, TheEquilibriumPointStopsRunningAheadOfAGripperThatDoesNotFollow) {
  GraspWorld w;
  w.locked = true;
  OpHarness h = holding(w);
  h.settings.force_limit = 1000.0;  // no force stop: the runaway guard alone
  h.settings.probe_force = 1000.0;
  h.settings.pull_stall_time = 1000.0;
  PullOp op(h.settings);
  double farthest = 0.0;
  for (int i = 0; i < 500; ++i) {
    ASSERT_EQ(h.step(w, op), OpResult::kRunning) << h.status.reason;
    farthest = std::max(farthest, (h.ep.translation() - w.X_WG.translation()).norm());
  }
  // At most one step of pull_speed past the guard (the corrections add a little).
  EXPECT_GT(farthest, h.settings.pull_runaway_distance);
  EXPECT_LT(farthest, h.settings.pull_runaway_distance + 0.005);
}

}  // namespace
}  // namespace ajar::planner

namespace ajar::planner {
namespace {

// door/motion's leaf angle as the scan would report it: `offset` [rad] off the world's true
// angle, valid on `points` scan points.
std::function<void(Inputs&)> scan_reports(const test::GraspWorld& w, double offset, uint32_t points, bool valid = true) {
  return [&w, offset, points, valid](Inputs& in) {
    MotionView m;
    m.reference_valid = true;
    m.leaf_angle_valid = valid;
    m.leaf_angle = valid ? std::max(0.0, w.q + offset) : 0.0;
    m.leaf_inlier_points = points;
    in.motion = m;
  };
}

OpResult pull_with(test::GraspWorld& w, test::OpHarness& h, PullOp& op, const std::function<void(Inputs&)>& edit) {
  OpResult r = OpResult::kRunning;
  const double end = h.t + 60.0;
  while (r == OpResult::kRunning && h.t < end) r = h.step(w, op, edit);
  return r;
}

test::OpHarness holding_door(test::GraspWorld& w) {
  test::OpHarness h;
  h.door = test::door_view(HandleType::kPull, w.handle0);
  h.variant = make_variant(HandleType::kPull, Direction::kPull, 0);
  test::hold_handle(w, h);
  h.shoulder_W = Eigen::Vector3d(-0.2, 0.0, 0.91);
  return h;
}

// The scan sees the leaf 10 degrees farther open than the handle's path (a grasp sliding on its
// handle): the pull is done when the scan says door_done_angle, and says so.
TEST(PullOp, TheScansLeafAngleDecidesWhenValid) {
  test::GraspWorld w;
  test::OpHarness h = holding_door(w);
  PullOp op(h.settings);
  const double offset = 10.0 * M_PI / 180.0;
  const OpResult r = pull_with(w, h, op, scan_reports(w, offset, 200));
  ASSERT_EQ(r, OpResult::kDone) << h.status.reason;
  EXPECT_EQ(h.status.reason, "door turned past leaf_done_angle (the scan's leaf angle)");
  EXPECT_NEAR(w.q, h.settings.leaf_done_angle - offset, 2.0 * M_PI / 180.0);
  EXPECT_NEAR(h.status.angle, w.q + offset, 1e-9);
  EXPECT_GT(h.settings.leaf_done_angle, h.settings.door_done_angle);  // the scan aims past the path's goal
  // No twist before this pull: it asked for door/motion's reference as it began.
  ASSERT_FALSE(h.history.empty());
  EXPECT_TRUE(h.history.front().request_motion_reference);
}

// Too few points on the leaf's line, or no valid line: the path's angle, as before.
TEST(PullOp, AScanAngleOnTooFewPointsOrInvalidIsNotUsed) {
  for (const bool valid : {true, false}) {
    test::GraspWorld w;
    test::OpHarness h = holding_door(w);
    PullOp op(h.settings);
    const uint32_t points = valid ? h.settings.leaf_angle_points - 1 : 200;
    const OpResult r = pull_with(w, h, op, scan_reports(w, 10.0 * M_PI / 180.0, points, valid));
    ASSERT_EQ(r, OpResult::kDone) << h.status.reason;
    EXPECT_EQ(h.status.reason, "door turned past door_done_angle (the handle path's angle)") << valid;
    EXPECT_NEAR(w.q, h.settings.door_done_angle, 2.0 * M_PI / 180.0) << valid;
  }
}

// The scan behind the path (it reads the leaf less open): the pull goes on to the scan's goal.
TEST(PullOp, TheScansLeafAngleBehindThePathKeepsPulling) {
  test::GraspWorld w;
  test::OpHarness h = holding_door(w);
  PullOp op(h.settings);
  const double offset = -5.0 * M_PI / 180.0;
  const OpResult r = pull_with(w, h, op, scan_reports(w, offset, 200));
  ASSERT_EQ(r, OpResult::kDone) << h.status.reason;
  EXPECT_EQ(h.status.reason, "door turned past leaf_done_angle (the scan's leaf angle)");
  EXPECT_NEAR(w.q, h.settings.leaf_done_angle - offset, 2.0 * M_PI / 180.0);
}

// The scan saw the leaf 12 degrees behind the path, then missed it from 15 degrees on. A knob's
// pull (its path reads high) goes on from the last leaf angle plus what the path turned since, to
// leaf_done_angle, not done when the path alone says door_done_angle; a pull handle's (its path
// reads low) goes back to the path and its goal.
TEST(PullOp, AMissedLeafKeepsTheLastLeafAngleNotThePathsAlone) {
  for (const HandleType type : {HandleType::kKnob, HandleType::kPull}) {
    test::GraspWorld w;
    test::OpHarness h = holding_door(w);
    h.door.type = type;
    PullOp op(h.settings);
    const double behind = -12.0 * M_PI / 180.0, lost_at = 15.0 * M_PI / 180.0;
    double leaf_last = 0.0;
    const auto edit = [&](Inputs& in) {
      MotionView m;
      m.reference_valid = true;
      const double leaf = std::max(0.0, w.q + behind);
      m.leaf_angle_valid = w.q < lost_at;
      m.leaf_angle = m.leaf_angle_valid ? leaf : 0.0;
      m.leaf_inlier_points = 200;
      if (m.leaf_angle_valid) leaf_last = leaf;
      in.motion = m;
    };
    const bool knob = type == HandleType::kKnob;
    const OpResult r = pull_with(w, h, op, edit);
    ASSERT_EQ(r, OpResult::kDone) << h.status.reason;
    EXPECT_EQ(h.status.reason, knob ? "door turned past leaf_done_angle (the last leaf angle and the path since)"
                                    : "door turned past door_done_angle (the handle path's angle)");
    EXPECT_NEAR(leaf_last, lost_at + behind, 1.0 * M_PI / 180.0);
    // A knob: done when leaf_last + (path now - path then) reached the leaf's goal, the world 12
    // degrees past it. A pull handle: at the path's goal (the world's angle here).
    if (knob) EXPECT_NEAR(w.q, h.settings.leaf_done_angle - behind, 2.0 * M_PI / 180.0);
    else EXPECT_NEAR(w.q, h.settings.door_done_angle, 2.0 * M_PI / 180.0);
  }
}

}  // namespace
}  // namespace ajar::planner
