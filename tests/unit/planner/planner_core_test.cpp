// The planner core against the quasi-static worlds of door_world.hpp, stepped at 50 Hz
// (planner_run.hpp); its retries are in planner_retries_test.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "ajar/planner/planner.hpp"
#include "door_world.hpp"
#include "planner_run.hpp"

namespace ajar::planner {
namespace {

using test::door_view;
using test::GraspWorld;
using test::LeverWorld;
using test::goal;
using test::kDt;
using test::lever_view;
using test::run;
using test::RunResult;

TEST(PlannerSettings, DefaultsAreThePapersNumbers) {
  config::PlannerParameters p;
  PlannerSettings s;
  std::string err;
  ASSERT_TRUE(resolve_settings(p, s, err)) << err;
  EXPECT_NEAR(s.twist_angle, 20.0 * M_PI / 180.0, 1e-12);
  EXPECT_DOUBLE_EQ(s.twist_step, 0.005);
  EXPECT_DOUBLE_EQ(s.twist_period, 0.1);
  EXPECT_DOUBLE_EQ(s.force_limit, 45.0);
  EXPECT_DOUBLE_EQ(s.slip_force, 2.0);
  EXPECT_DOUBLE_EQ(s.push_distance, 0.30);
  EXPECT_DOUBLE_EQ(s.push_force_limit, 30.0);
  EXPECT_DOUBLE_EQ(s.door_decision_travel, 0.20);
  EXPECT_NEAR(s.door_done_angle, 35.0 * M_PI / 180.0, 1e-12);
  EXPECT_DOUBLE_EQ(s.drawer_done_travel, 0.28);
  EXPECT_FALSE(s.has_start_task);
  // The sub-operations' tolerances, named (ops/*.hpp), at the values they had as literals.
  EXPECT_DOUBLE_EQ(s.pre_pose_settle_time, 0.5);
  EXPECT_DOUBLE_EQ(s.release_settle_time, 0.5);
  EXPECT_DOUBLE_EQ(s.twist_motion_delay, 0.5);
  EXPECT_EQ(s.pull_limit_steps, 3u);
  EXPECT_DOUBLE_EQ(s.pull_runaway_distance, 0.08);
  EXPECT_DOUBLE_EQ(s.gripper_closed_width, 0.004);
  EXPECT_DOUBLE_EQ(s.hook_reach_past_standoff, 0.15);
  EXPECT_DOUBLE_EQ(s.hook_reach_below_tip, 0.08);
  EXPECT_DOUBLE_EQ(s.check_wait, 0.3);
  EXPECT_DOUBLE_EQ(s.depart_time, 0.2);
  EXPECT_DOUBLE_EQ(s.grasp_bump_force, 2.0 * s.contact_force);
  EXPECT_DOUBLE_EQ(s.twist_unload, 0.25 * s.back_off);
  EXPECT_DOUBLE_EQ(s.pull_unload, 0.5 * s.back_off);
  EXPECT_DOUBLE_EQ(s.retreat_speed, 2.0 * s.fine_speed);
  EXPECT_DOUBLE_EQ(s.approach_margin, 0.1);
  EXPECT_EQ(s.max_approaches, 2u);
}

TEST(PlannerSettings, TheSubOperationsTolerancesComeFromTheParameters) {
  config::PlannerParameters p;
  p.set_check_wait(0.6);
  p.set_pull_limit_steps(5);
  p.set_pull_runaway_distance(0.05);
  PlannerSettings s;
  std::string err;
  ASSERT_TRUE(resolve_settings(p, s, err)) << err;
  EXPECT_DOUBLE_EQ(s.check_wait, 0.6);
  EXPECT_EQ(s.pull_limit_steps, 5u);
  EXPECT_DOUBLE_EQ(s.pull_runaway_distance, 0.05);
  p.set_release_settle_time(-1.0);
  EXPECT_FALSE(resolve_settings(p, s, err));
  EXPECT_NE(err.find("release_settle_time"), std::string::npos) << err;
}

TEST(PlannerSettings, BadValuesAreReportedWithTheField) {
  config::PlannerParameters p;
  PlannerSettings s;
  std::string err;
  p.set_force_limit(-3);
  EXPECT_FALSE(resolve_settings(p, s, err));
  EXPECT_NE(err.find("force_limit"), std::string::npos);
  p = {};
  p.add_designated_point_w(1.0);
  EXPECT_FALSE(resolve_settings(p, s, err));
  EXPECT_NE(err.find("designated_point_W"), std::string::npos);
  p = {};
  p.set_default_strategy("magic");
  EXPECT_FALSE(resolve_settings(p, s, err));
  p = {};
  p.set_loop_rate_hz(500);
  EXPECT_FALSE(resolve_settings(p, s, err));
  p = {};
  for (double v : {0.7, 0.0, 1.0}) p.add_designated_point_w(v);
  p.set_exit_when_done(true);
  ASSERT_TRUE(resolve_settings(p, s, err)) << err;
  EXPECT_TRUE(s.has_start_task);
  EXPECT_TRUE(s.exit_when_done);
}

TEST(Patterns, ALeverPushAskedForHooksBothTipsThenPushesGrasped) {
  BuiltinPatterns b;
  DoorView d = door_view(HandleType::kLever, {0.7, 0, 1});
  auto push = b.variants(HandleType::kLever, Direction::kPush, d);
  ASSERT_EQ(push.size(), 4u);
  EXPECT_EQ(push[0].name(), "push/left");
  EXPECT_EQ(push[1].name(), "push/right");
  EXPECT_EQ(push[0].ops.front(), Operation::kHook);
  // Then the grasped turn and push, down and up (a lever the twist lets go of, one that
  // unlatches upwards).
  EXPECT_EQ(push[2].name(), "push/down");
  EXPECT_EQ(push[3].name(), "push/up");
  EXPECT_EQ(push[3].ops, (std::vector<Operation>{Operation::kGrasp, Operation::kRotateLever, Operation::kPush}));
  d.hinge_side = 2;  // right hinge: the free end is the right tip
  EXPECT_EQ(b.variants(HandleType::kLever, Direction::kPush, d)[0].name(), "push/right");
}

TEST(Patterns, ALeverOfUnknownDirectionIsGraspedFirstEachTurnPulledThenPushedInPlace) {
  BuiltinPatterns b;
  DoorView d = door_view(HandleType::kLever, {0.7, 0, 1});
  d.hinge_side = 2;
  std::vector<std::string> names;
  const auto all = b.variants(HandleType::kLever, Direction::kAuto, d);
  for (const auto& v : all) names.push_back(v.name());
  EXPECT_EQ(names, (std::vector<std::string>{"pull/down", "push/down", "pull/up", "push/up", "push/right", "push/left"}));
  // Each grasped push differs from the pull before it in direction only: the planner switches to
  // it in place when the pull is refused.
  EXPECT_EQ(all[1].ops, (std::vector<Operation>{Operation::kGrasp, Operation::kRotateLever, Operation::kPush}));
  EXPECT_EQ(all[0].side, all[1].side);
  // Prior knowledge: after pushes worked twice, pushing goes first in each pair.
  b.record(HandleType::kLever, all[1], true);
  b.record(HandleType::kLever, all[1], true);
  const auto learned = b.variants(HandleType::kLever, Direction::kAuto, d);
  EXPECT_EQ(learned[0].name(), "push/down");
  EXPECT_EQ(learned[1].name(), "pull/down");
  // A pull asked for: the grasped pulls only.
  EXPECT_EQ(b.variants(HandleType::kLever, Direction::kPull, d).size(), 2u);
  auto drawer = b.variants(HandleType::kPull, Direction::kAuto, d);
  ASSERT_EQ(drawer.size(), 2u);
  EXPECT_EQ(drawer[0].name(), "pull/none");
}

class PullDoor : public ::testing::TestWithParam<Strategy> {};

TEST_P(PullDoor, DecidesDoorAfter20cmAndStopsAt35Degrees) {
  PlannerSettings s;
  Planner p(s);
  GraspWorld w;
  const DoorView door = door_view(HandleType::kPull, w.handle0);
  double decided_at_travel = -1.0;
  RunResult r = run(p, w, door, goal(Direction::kPull, GetParam()), 60.0,
              [&](double, Inputs&, const Planner& pl) {
                if (decided_at_travel < 0 && pl.status().object_kind != ObjectKind::kUnknown)
                  decided_at_travel = pl.status().travel;
              });
  ASSERT_EQ(p.phase(), Phase::kDone) << p.status().reason;
  EXPECT_EQ(p.status().outcome, task::Outcome::kSuccess);
  EXPECT_EQ(p.status().object_kind, ObjectKind::kDoor);
  EXPECT_GE(decided_at_travel, s.door_decision_travel);
  EXPECT_LT(decided_at_travel, s.door_decision_travel + 0.01);
  EXPECT_GE(w.q, 33.0 * M_PI / 180.0);  // the door turned with the gripper
  EXPECT_LT(w.q, 45.0 * M_PI / 180.0);
  EXPECT_LT(w.max_force, s.force_limit);
}

INSTANTIATE_TEST_SUITE_P(Strategies, PullDoor,
                         ::testing::Values(Strategy::kFused, Strategy::kFtOnly, Strategy::kTactileOnly));

TEST(PlannerCore, APullStalledAtTheArmsReachEndsPartialAndStaysBackedOff) {
  PlannerSettings s;
  s.base_follow_max = 0.0;  // a base that cannot back away
  Planner p(s);
  GraspWorld w;
  w.reach_min_x = 0.55;  // the door stops at about 15 degrees, short of the 35
  double stalled_at = -1.0;
  Eigen::Vector3d stalled_p = Eigen::Vector3d::Zero();
  RunResult r = run(p, w, door_view(HandleType::kPull, w.handle0), goal(Direction::kPull), 120.0,
                    [&](double t, Inputs& in, const Planner& pl) {
                      if (stalled_at < 0 && pl.status().reason.find("stalled") != std::string::npos) {
                        stalled_at = t;
                        stalled_p = in.gripper->X_WG.translation();
                      }
                    });
  ASSERT_EQ(p.phase(), Phase::kFailed) << p.status().reason;
  EXPECT_EQ(p.status().outcome, task::Outcome::kPartial);
  ASSERT_GT(stalled_at, 0.0) << "the pull never reported a stall";
  EXPECT_LT(r.t, stalled_at + 5.0);             // well before phase_timeout
  EXPECT_GT(w.q, 5.0 * M_PI / 180.0);           // the door did move
  EXPECT_LT(w.max_force, s.force_limit);
  // The task ended released and backed off, not on the way home through the open door.
  EXPECT_LT((r.out.X_WG_eq.translation() - stalled_p).norm(), s.retreat_distance + 0.03);
  EXPECT_GT((r.out.X_WG_eq.translation() - test::start_pose().translation()).norm(), 0.05);
}

// The same reach with the base backing away during the pull: the door opens, and the base has
// stopped by the time the task ends.
TEST(PlannerCore, APullNearTheArmsFoldingLimitBacksTheBaseAwayAndOpens) {
  PlannerSettings s;
  Planner p(s);
  GraspWorld w;
  w.reach_min_x = 0.55;
  bool base_moved = false;
  RunResult r = run(p, w, door_view(HandleType::kPull, w.handle0), goal(Direction::kPull), 120.0,
                    [&](double, Inputs&, const Planner&) { base_moved = base_moved || w.base_x < -0.05; });
  ASSERT_EQ(p.phase(), Phase::kDone) << p.status().reason;
  EXPECT_EQ(p.status().outcome, task::Outcome::kSuccess);
  EXPECT_TRUE(base_moved);
  EXPECT_GT(w.q, s.door_done_angle - 2.0 * M_PI / 180.0);
  EXPECT_LT(w.max_force, s.force_limit);
  const std::optional<BaseCmd> last_base = test::last_base_command(r.history);
  ASSERT_TRUE(last_base.has_value());
  EXPECT_EQ(last_base->vx, 0.0);  // the last base command stopped it
  EXPECT_EQ(last_base->vy, 0.0);
}

TEST(PlannerCore, AfterABaseApproachTheWayHomeEndsAtTheStartPoseCarriedByTheBase) {
  PlannerSettings s;
  Planner p(s);
  GraspWorld w;  // a locked door 1.5 m away: approach, grasp, pull to the limit, retreat home
  w.locked = true;
  w.handle0 = Eigen::Vector3d(1.5, 0.0, 1.0);
  w.hinge = Eigen::Vector3d(1.5, 0.59, 1.0);
  Eigen::Vector3d driven = Eigen::Vector3d::Zero();  // the base displacement commanded
  RunResult r = run(p, w, door_view(HandleType::kPull, w.handle0), goal(Direction::kPull), 200.0,
                    [&](double t, Inputs& in, const Planner&) { in.observation->stamp = t; });
  for (const Outputs& o : r.history)
    if (o.base) driven += kDt * Eigen::Vector3d(o.base->vx, o.base->vy, 0.0);
  ASSERT_EQ(p.phase(), Phase::kFailed) << p.status().reason;
  EXPECT_EQ(p.status().outcome, task::Outcome::kLocked);
  ASSERT_GT(driven.x(), 0.5) << "the base never approached";
  const Eigen::Vector3d home = test::start_pose().translation() + driven;
  EXPECT_LT((r.out.X_WG_eq.translation() - home).norm(), 0.01)
      << "ended at " << r.out.X_WG_eq.translation().transpose() << ", home on the base " << home.transpose();
  EXPECT_LT(w.max_force, s.force_limit);
}

// A robot without a moving base (planner.fixed_base): the same pull near the folding limit never
// commands the base, and a handle beyond the reach ends the task at once, without an approach.
TEST(PlannerCore, AFixedBaseIsNeverCommandedAndAHandleOutOfReachEndsTheTaskAtOnce) {
  PlannerSettings s;
  s.fixed_base = true;
  {
    Planner p(s);
    GraspWorld w;
    w.reach_min_x = 0.55;
    RunResult r = run(p, w, door_view(HandleType::kPull, w.handle0), goal(Direction::kPull), 120.0);
    EXPECT_EQ(w.base_x, 0.0);
    for (const Outputs& o : r.history) ASSERT_FALSE(o.base.has_value()) << "a base command on a fixed base";
  }
  Planner p(s);
  GraspWorld w;
  w.handle0 = Eigen::Vector3d(1.5, 0.0, 1.0);
  w.hinge = Eigen::Vector3d(1.5, 0.59, 1.0);
  RunResult r = run(p, w, door_view(HandleType::kPull, w.handle0), goal(Direction::kPull), 30.0);
  ASSERT_EQ(p.phase(), Phase::kFailed) << p.status().reason;
  EXPECT_EQ(p.status().outcome, task::Outcome::kOutOfReach);
  EXPECT_NE(p.status().reason.find("the base is fixed"), std::string::npos) << p.status().reason;
  for (const Outputs& o : r.history) ASSERT_FALSE(o.base.has_value());
}

TEST(PlannerCore, TheDoorIsDoneAt35DegreesOfItsOwnEvenWhenTheGrippersYawLags) {
  PlannerSettings s;
  s.tactile_orientation_gain = 1.0;  // half the default: the gripper's yaw lags the door
  // This lag grows with the angle, and this world's stiff grasp meets the force limit a little
  // past 35 degrees: the goal is set where the test looks.
  s.door_done_angle = 35.0 * M_PI / 180.0;
  Planner p(s);
  GraspWorld w;
  RunResult r = run(p, w, door_view(HandleType::kPull, w.handle0), goal(Direction::kPull, Strategy::kTactileOnly), 60.0);
  ASSERT_EQ(p.phase(), Phase::kDone) << p.status().reason;
  EXPECT_EQ(p.status().object_kind, ObjectKind::kDoor);
  const Eigen::Vector3d z = r.out.X_WG_eq.linear().col(2);
  const double yaw = std::abs(std::atan2(z.y(), z.x()));
  EXPECT_GT(w.q - yaw, 3.0 * M_PI / 180.0) << "the yaw did not lag: this test shows nothing";
  EXPECT_NEAR(w.q * 180.0 / M_PI, 35.0, 1.5);  // the door's own angle, from the handle's path
  EXPECT_LT(w.max_force, s.force_limit);
}

TEST(PlannerCore, DrawerIsDecidedByTheSmallOrientationChangeAndDoneAt25cm) {
  Planner p(PlannerSettings{});
  GraspWorld w;
  w.drawer = true;
  RunResult r = run(p, w, door_view(HandleType::kPull, w.handle0), goal(Direction::kPull), 60.0);
  ASSERT_EQ(p.phase(), Phase::kDone) << p.status().reason;
  EXPECT_EQ(p.status().object_kind, ObjectKind::kDrawer);
  EXPECT_GE(w.q, 0.25);
  EXPECT_LT(w.q, 0.30);
}

TEST(PlannerCore, Procedure1MovesTheArmUpWhileOnlyTheUpperFingerIsLoaded) {
  Planner p(PlannerSettings{});
  GraspWorld w;
  w.locked = true;  // only the grasp matters here
  DoorView door = door_view(HandleType::kPull, w.handle0 - Eigen::Vector3d(0, 0, 0.012));
  double z_at_close = 0.0, z_grasped = 0.0;
  int up_moves = 0;
  double last_z = 0.0;
  run(p, w, door, goal(Direction::kPull), 30.0, [&](double, Inputs& in, const Planner& pl) {
    if (pl.status().sub_operation == "close") {
      const double z = pl.equilibrium().translation().z();
      if (z_at_close == 0.0) z_at_close = z;
      if (last_z != 0.0 && z > last_z + 1e-6) {
        ++up_moves;
        // Procedure 1 line 10: UP loaded, DOWN not.
        EXPECT_GE(in.tactile->force_a, 0.0);
      }
      last_z = z;
    }
    if (pl.status().grasped && z_grasped == 0.0) z_grasped = pl.equilibrium().translation().z();
  });
  EXPECT_GT(up_moves, 0);
  EXPECT_GT(z_grasped, z_at_close + 0.004);
  EXPECT_NEAR(z_grasped, w.handle0.z(), 0.005);
}

TEST(PlannerCore, LeverTwistStopsOnDoorMotionThenPushesTheDoorOpen) {
  PlannerSettings s;
  Planner p(s);
  LeverWorld w;
  bool twisted = false;
  double twist_end_force = 0.0;
  Phase last = Phase::kIdle;
  run(p, w, lever_view(w), goal(Direction::kPush), 60.0, [&](double, Inputs& in, const Planner& pl) {
    if (pl.phase() == Phase::kOperateHandle) twisted = true;
    if (last == Phase::kOperateHandle && pl.phase() == Phase::kOpen)
      twist_end_force = in.wrench->force_W.norm();
    last = pl.phase();
  });
  EXPECT_TRUE(twisted);
  EXPECT_TRUE(w.unlatched);
  EXPECT_EQ(p.phase(), Phase::kDone) << p.status().reason;
  EXPECT_GT(w.door_s, 0.2);
  EXPECT_LT(twist_end_force, s.force_limit);
  EXPECT_LT(w.max_force, s.force_limit + 2.0);
}

// The built-in variants that hook the lever (seed 001's); LeverWorld models no grasp, so the
// grasped push/up that follows them would only miss there.
class HookVariantsOnly : public PatternSource {
 public:
  std::vector<Variant> variants(HandleType type, Direction requested, const DoorView& door) const override {
    std::vector<Variant> out;
    for (const Variant& v : builtin_.variants(type, requested, door))
      if (v.ops.front() == Operation::kHook) out.push_back(v);
    return out;
  }
  void record(HandleType type, const Variant& v, bool success) override { builtin_.record(type, v, success); }

 private:
  BuiltinPatterns builtin_;
};

TEST(PlannerCore, LockedLeverDoorStopsAt45NOnBothTipsAndFailsAsLocked) {
  PlannerSettings s;
  Planner p(s, std::make_unique<HookVariantsOnly>());
  LeverWorld w;
  w.locked = true;
  w.K_z = 1500.0;  // stiff enough to reach 45 N within the twist line
  std::vector<std::string> variants;
  int limit_stops = 0;
  run(p, w, lever_view(w), goal(Direction::kPush), 120.0, [&](double, Inputs&, const Planner& pl) {
    if (variants.empty() || variants.back() != task::to_string(pl.status().variant)) variants.push_back(task::to_string(pl.status().variant));
    if (pl.status().reason.find("force_limit") != std::string::npos && pl.phase() == Phase::kCheck &&
        pl.status().sub_operation == "check")
      ++limit_stops;
  });
  EXPECT_EQ(p.phase(), Phase::kFailed);
  EXPECT_EQ(p.status().outcome, task::Outcome::kLocked);
  EXPECT_NE(std::find(variants.begin(), variants.end(), "push/left"), variants.end());
  EXPECT_NE(std::find(variants.begin(), variants.end(), "push/right"), variants.end());
  EXPECT_GT(limit_stops, 0);
  EXPECT_LT(w.max_force, s.force_limit + 10.0);  // one step past the limit at most
}

TEST(PlannerCore, EnvironmentEventsEndTheTask) {
  Planner p(PlannerSettings{});
  GraspWorld w;
  run(p, w, door_view(HandleType::kPull, w.handle0), goal(Direction::kPull), 60.0,
      [&](double, Inputs& in, const Planner& pl) {
        if (pl.phase() == Phase::kOpen && pl.status().travel > 0.05) in.events.push_back(EventKind::kBlocked);
      });
  EXPECT_EQ(p.phase(), Phase::kFailed);
  EXPECT_EQ(p.status().outcome, task::Outcome::kBlocked);
  EXPECT_FALSE(p.status().grasped);
}

TEST(PlannerCore, NoObservationFailsAfterTheTimeout) {
  PlannerSettings s;
  s.perceive_timeout = 1.0;
  Planner p(s);
  GraspWorld w;
  Inputs in = w.step(Outputs{}, kDt);
  in.goal = goal(Direction::kPull);
  p.step(in, 0.0, kDt);
  Outputs o;
  for (double t = kDt; t < 2.0 && !o.finished; t += kDt) o = p.step(w.step(o, kDt), t, kDt);
  EXPECT_EQ(p.phase(), Phase::kFailed);
  EXPECT_EQ(p.status().outcome, task::Outcome::kNotFound);
}

// Perception answers "not found" (the robot's own arm hides the handle): after look_back_after
// the base backs away from the designated point by look_back_distance, once, and the task goes
// on with the handle seen from there; the base displacement rides on the way home as any approach.
TEST(PlannerCore, AHandleNotFoundIsLookedForAgainFromFartherBackOnce) {
  PlannerSettings s;
  s.perceive_timeout = 20.0;
  Planner p(s);
  GraspWorld w;
  DoorView hidden;
  hidden.task_id = "t1";
  hidden.found = false;
  hidden.reason = "no handle: 0 clusters in front of the door";
  Inputs in = w.step(Outputs{}, kDt);
  in.goal = goal(Direction::kPull);
  in.observation = hidden;
  Outputs o = p.step(in, 0.0, kDt);
  Eigen::Vector3d driven = Eigen::Vector3d::Zero();
  double first_base_t = -1.0, t = kDt, farthest_back = 0.0;
  bool backed = false;
  // Not found until the base has backed away and stopped, then found (stamped after that).
  for (; t < 12.0 && !o.finished; t += kDt) {
    in = w.step(o, kDt);
    backed = backed || (driven.x() < -0.29 && !o.base);  // seen from there on
    in.observation = backed ? door_view(HandleType::kLever, w.handle0) : hidden;
    in.observation->task_id = "t1";
    in.observation->stamp = t;
    o = p.step(in, t, kDt);
    if (o.base) {
      if (first_base_t < 0.0) first_base_t = t;
      driven += kDt * Eigen::Vector3d(o.base->vx, o.base->vy, 0.0);
      farthest_back = std::min(farthest_back, driven.x());
    }
    if (p.phase() != Phase::kPerceive && p.phase() != Phase::kApproach) break;
  }
  EXPECT_NEAR(first_base_t, s.look_back_after, 2 * kDt) << "the base did not back away after look_back_after";
  // (From there the handle is out of reach: the usual approach then drives in again.)
  EXPECT_NEAR(farthest_back, -s.look_back_distance, 0.02) << "the base backed away " << farthest_back << " m";
  EXPECT_NEAR(driven.y(), 0.0, 1e-9);
  EXPECT_NE(p.phase(), Phase::kFailed) << p.status().reason;
  EXPECT_NE(p.phase(), Phase::kPerceive) << "the handle seen after backing away started no attempt";
  // Once per task: still not found after backing away, the task fails at perceive_timeout.
  Planner q(s);
  GraspWorld w2;
  in = w2.step(Outputs{}, kDt);
  in.goal = goal(Direction::kPull);
  in.observation = hidden;
  o = q.step(in, 0.0, kDt);
  double backed_total = 0.0;
  for (t = kDt; t < 40.0 && !o.finished; t += kDt) {
    in = w2.step(o, kDt);
    in.observation = hidden;
    in.observation->stamp = t;
    o = q.step(in, t, kDt);
    if (o.base) backed_total += kDt * std::abs(o.base->vx);
  }
  EXPECT_EQ(q.phase(), Phase::kFailed);
  EXPECT_EQ(q.status().outcome, task::Outcome::kNotFound);
  EXPECT_NEAR(backed_total, s.look_back_distance, 0.02) << "backed away more than once";
}

}  // namespace
}  // namespace ajar::planner
