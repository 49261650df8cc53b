// The planner's retries (seed 002 Procedure 2 and what follows a mistake): back home, look again,
// the same variant once more, then the next; bounded by max_attempts.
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
using test::goal;
using test::kDt;
using test::LeverWorld;
using test::lever_view;
using test::run;
using test::RunResult;

TEST(PlannerCore, SlipEventMakesThePlannerReleaseRetreatAndRetry) {
  Planner p(test::grasp_world_settings());
  GraspWorld w;
  bool slipped = false, back_home = false;
  const Pose home = w.X_WG;
  std::size_t slip_step = 0;
  RunResult r = run(p, w, door_view(HandleType::kPull, w.handle0), goal(Direction::kPull), 90.0,
                    [&](double t, Inputs& in, const Planner& pl) {
                      if (!slipped && pl.phase() == Phase::kOpen && pl.status().travel > 0.08) {
                        slipped = true;
                        slip_step = static_cast<std::size_t>(std::lround(t / kDt));
                        w.slippery = true;
                        w.grasped = false;
                        in.events.push_back(EventKind::kSlip);
                      }
                      if (slipped && pl.phase() == Phase::kRetreat) {
                        w.slippery = false;
                        w.q = 0.0;  // the door fell shut while the gripper was away
                      }
                      if (slipped && !back_home && pl.phase() == Phase::kPerceive)
                        back_home = (pl.equilibrium().translation() - home.translation()).norm() < 1e-3;
                    });
  ASSERT_TRUE(slipped);
  // Procedure 2 HANDLEEXCEPTION: gripper.open() at once, then arm.initialPosition().
  ASSERT_LT(slip_step, r.history.size());
  ASSERT_TRUE(r.history[slip_step].gripper.has_value());
  EXPECT_EQ(r.history[slip_step].gripper->mode, GripperCmd::kPosition);
  EXPECT_GE(r.history[slip_step].gripper->width, 0.08);
  EXPECT_FALSE(r.history[slip_step].status.grasped);
  EXPECT_TRUE(back_home);
  EXPECT_EQ(p.status().attempt, 2u);
  EXPECT_EQ(p.phase(), Phase::kDone) << p.status().reason;
}

// A SLIP raised in CHECK after the pull reached its goal takes nothing back: the door is open, the
// task ends a success without a retry (seen on the default door: the retry's way home met the open
// door at 68 N). The pull also unloads at its goal, so CHECK does not go on pulling.
TEST(PlannerCore, ASlipInTheCheckAfterTheGoalIsNotAMistake) {
  Planner p(test::grasp_world_settings());
  GraspWorld w;
  bool slipped = false;
  double check_force = 0.0;
  run(p, w, door_view(HandleType::kPull, w.handle0), goal(Direction::kPull), 90.0,
      [&](double, Inputs& in, const Planner& pl) {
        if (pl.phase() != Phase::kCheck) return;
        if (in.wrench) check_force = std::max(check_force, in.wrench->force_W.norm());
        if (!slipped) {
          slipped = true;
          w.grasped = false;  // the handle let go of
          in.events.push_back(EventKind::kSlip);
        }
      });
  ASSERT_TRUE(slipped);
  EXPECT_EQ(p.phase(), Phase::kDone) << p.status().reason;
  EXPECT_EQ(p.status().outcome, task::Outcome::kSuccess);
  EXPECT_EQ(p.status().attempt, 1u);
  EXPECT_LT(check_force, p.settings().force_limit - p.settings().force_stop_margin);
}

// Back home for a retry, the planner looks again: an observation stamped before it came home
// (made while the gripper was at the door) does not count; a fresh one is taken at once, and
// without one the retry goes on after retry_observation_wait with the observation it had.
TEST(PlannerCore, ARetryTakesAnObservationMadeWithTheArmHome) {
  for (const bool fresh_frames : {true, false}) {
    Planner p(test::grasp_world_settings());
    GraspWorld w;
    bool slipped = false;
    double perceive_from = -1.0, perceive_to = -1.0;
    run(p, w, door_view(HandleType::kPull, w.handle0), goal(Direction::kPull), 90.0,
        [&](double t, Inputs& in, const Planner& pl) {
          if (fresh_frames) in.observation->stamp = t;  // a camera: every frame a new observation
          if (!slipped && pl.phase() == Phase::kOpen && pl.status().travel > 0.08) {
            slipped = true;
            w.slippery = true;
            w.grasped = false;
            in.events.push_back(EventKind::kSlip);
          }
          if (slipped && pl.phase() == Phase::kRetreat) {
            w.slippery = false;
            w.q = 0.0;
          }
          if (slipped && pl.phase() == Phase::kPerceive && perceive_from < 0.0) perceive_from = t;
          if (perceive_from >= 0.0 && perceive_to < 0.0 && pl.phase() != Phase::kPerceive) perceive_to = t;
        });
    ASSERT_TRUE(slipped);
    ASSERT_GE(perceive_to, 0.0) << "the retry never left PERCEIVE";
    const double waited = perceive_to - perceive_from;
    if (fresh_frames) EXPECT_LT(waited, 0.1);
    else EXPECT_NEAR(waited, PlannerSettings{}.retry_observation_wait, 0.05);
    EXPECT_EQ(p.phase(), Phase::kDone) << p.status().reason;
  }
}

// Back home for a retry, perception names the handle another type (a pull handle read as a knob,
// its grasp point 5 cm off): the task goes on with the last observation of the type its variants
// were made for, and opens the door.
TEST(PlannerCore, ARetryIgnoresAnObservationOfAnotherHandleType) {
  Planner p(test::grasp_world_settings());
  GraspWorld w;
  const DoorView first = door_view(HandleType::kPull, w.handle0);
  bool slipped = false, other_seen = false;
  run(p, w, first, goal(Direction::kPull), 90.0, [&](double t, Inputs& in, const Planner& pl) {
    in.observation->stamp = t;  // a camera: every frame a new observation
    if (!slipped && pl.phase() == Phase::kOpen && pl.status().travel > 0.08) {
      slipped = true;
      w.grasped = false;
      w.q = 0.0;
      in.events.push_back(EventKind::kSlip);
    }
    if (slipped && pl.phase() == Phase::kPerceive) {
      in.observation->type = HandleType::kKnob;
      in.observation->grasp_point_W = first.grasp_point_W + Eigen::Vector3d(0.0, 0.05, 0.0);
      other_seen = true;
    }
  });
  ASSERT_TRUE(other_seen);
  EXPECT_EQ(p.door().type, HandleType::kPull);
  EXPECT_NEAR((p.door().grasp_point_W - first.grasp_point_W).norm(), 0.0, 1e-9);
  EXPECT_EQ(p.phase(), Phase::kDone) << p.status().reason;
}

TEST(PlannerCore, SlipRetriesAreBounded) {
  PlannerSettings s = test::grasp_world_settings();
  s.max_attempts = 2;
  Planner p(s);
  GraspWorld w;
  int slips = 0;
  run(p, w, door_view(HandleType::kPull, w.handle0), goal(Direction::kPull), 120.0,
      [&](double, Inputs& in, const Planner& pl) {
        if (pl.phase() == Phase::kOpen && pl.status().travel > 0.05 && w.grasped) {
          w.grasped = false;
          w.q = 0.0;
          in.events.push_back(EventKind::kSlip);
          ++slips;
        }
      });
  EXPECT_EQ(slips, 2);
  EXPECT_EQ(p.phase(), Phase::kFailed);
  EXPECT_EQ(p.status().outcome, task::Outcome::kMistakes);
}

TEST(PlannerCore, TwistBelow2NMeansSlippedOffAndIsRetried) {
  PlannerSettings s;
  Planner p(s);
  LeverWorld w;
  bool removed = false;
  bool saw_retry = false;
  run(p, w, lever_view(w), goal(Direction::kPush), 60.0, [&](double, Inputs&, const Planner& pl) {
    if (!removed && pl.phase() == Phase::kOperateHandle && pl.status().travel > 0.01) {
      w.no_lever = true;  // the end effector slips off the lever
      removed = true;
    }
    if (removed && pl.phase() == Phase::kRetreat && pl.status().reason.find("slip") != std::string::npos)
      saw_retry = true;
    if (removed && pl.phase() == Phase::kPerceive) w.no_lever = false;
  });
  EXPECT_TRUE(saw_retry);
  EXPECT_EQ(p.status().attempt, 2u);
}

// The same variant is retried once; after its second mistake the next variant is tried.
TEST(PlannerCore, ASecondMistakeOnAVariantMovesToTheNext) {
  PlannerSettings s;
  s.max_attempts = 4;
  Planner p(s);
  LeverWorld w;
  w.no_lever = true;  // every twist slips off: the end effector finds nothing
  std::vector<std::string> attempts;  // the variant of each attempt
  run(p, w, lever_view(w), goal(Direction::kPush), 120.0, [&](double, Inputs&, const Planner& pl) {
    if ((pl.phase() == Phase::kGrasp || pl.phase() == Phase::kOperateHandle) && attempts.size() < pl.status().attempt)
      attempts.push_back(task::to_string(pl.status().variant));
  });
  EXPECT_EQ(attempts, (std::vector<std::string>{"push/left", "push/left", "push/right", "push/right"}));
  EXPECT_EQ(p.status().outcome, task::Outcome::kMistakes);
}

// A knob that does not turn counter-clockwise: the fingers slide round it in that turn. The turn
// is refused without spending an attempt, the push that would turn it so too is skipped, and the
// clockwise pull opens the door.
TEST(PlannerCore, AKnobThatDoesNotTurnOneWayIsTurnedTheOtherWithoutTheSameSenseForThePush) {
  Planner p(test::grasp_world_settings());
  GraspWorld w;
  double turn_began = -1.0;
  std::vector<std::string> tried;
  run(p, w, door_view(HandleType::kKnob, w.handle0), goal(Direction::kAuto), 120.0,
      [&](double t, Inputs& in, const Planner& pl) {
        const std::string v = task::to_string(pl.status().variant);
        if (pl.phase() == Phase::kGrasp && (tried.empty() || tried.back() != v)) tried.push_back(v);
        if (pl.phase() != Phase::kOperateHandle) {
          turn_began = -1.0;
          return;
        }
        if (turn_began < 0.0) turn_began = t;
        if (pl.status().variant.side == task::Side::kCounterClockwise && t - turn_began > 0.6) {
          in.tactile->force_a = 6.0;  // sliding round the knob
          in.tactile->force_b = 6.0;
        }
      });
  EXPECT_EQ(tried, (std::vector<std::string>{"pull/ccw", "pull/cw"}));
  EXPECT_EQ(p.phase(), Phase::kDone) << p.status().reason;
  EXPECT_EQ(p.status().outcome, task::Outcome::kSuccess);
  EXPECT_EQ(p.status().attempt, 1u);
}

// A push door with a pull handle: the pull meets the probe force at once and the push follows
// without letting go, in the same attempt, well below the force limit.
TEST(PlannerCore, APullTheDoorRefusesTurnsIntoAPushStillHoldingTheHandle) {
  Planner p(test::grasp_world_settings());
  GraspWorld w;
  w.opens_away = true;
  std::vector<std::string> tried;
  bool released = false;
  run(p, w, door_view(HandleType::kPull, w.handle0), goal(Direction::kAuto), 120.0,
      [&](double, Inputs&, const Planner& pl) {
        const std::string v = task::to_string(pl.status().variant);
        if (pl.phase() == Phase::kOpen && (tried.empty() || tried.back() != v)) tried.push_back(v);
        if (pl.phase() == Phase::kRetreat && tried.size() < 2) released = true;
      });
  EXPECT_EQ(tried, (std::vector<std::string>{"pull/none", "push/none"}));
  EXPECT_EQ(p.phase(), Phase::kDone) << p.status().reason;
  EXPECT_EQ(p.status().outcome, task::Outcome::kSuccess);
  EXPECT_FALSE(released);  // no retreat between the two
  EXPECT_LT(w.max_force, p.settings().probe_force + 10.0);
}

// The scan sees "motion" all along (the gripper and the arm stand in its plane): a held handle
// that did not travel says the door did not move, and a locked door is LOCKED, not PARTIAL.
TEST(PlannerCore, AHeldHandleThatDidNotTravelOutweighsTheScan) {
  Planner p(test::grasp_world_settings());
  GraspWorld w;
  w.locked = true;
  run(p, w, door_view(HandleType::kPull, w.handle0), goal(Direction::kPull), 120.0,
      [&](double, Inputs& in, const Planner&) {
        MotionView m;
        m.reference_valid = true;
        m.moved_points = 500;
        in.motion = m;
      });
  EXPECT_EQ(p.phase(), Phase::kFailed);
  EXPECT_EQ(p.status().outcome, task::Outcome::kLocked) << p.status().reason;
}

// Refused both ways: the handle is locked (a locked knob turns neither way).
TEST(PlannerCore, AKnobRefusingBothTurnsIsLocked) {
  Planner p(test::grasp_world_settings());
  GraspWorld w;
  double turn_began = -1.0;
  run(p, w, door_view(HandleType::kKnob, w.handle0), goal(Direction::kAuto), 120.0,
      [&](double t, Inputs& in, const Planner& pl) {
        if (pl.phase() != Phase::kOperateHandle) {
          turn_began = -1.0;
          return;
        }
        if (turn_began < 0.0) turn_began = t;
        if (t - turn_began > 0.6) in.tactile->force_a = in.tactile->force_b = 6.0;
      });
  EXPECT_EQ(p.phase(), Phase::kFailed);
  EXPECT_EQ(p.status().outcome, task::Outcome::kLocked) << p.status().reason;
  EXPECT_NE(p.status().reason.find("turned no way"), std::string::npos) << p.status().reason;
  EXPECT_EQ(w.q, 0.0);
}

// A "lever" that turns neither way (a drawer's bar seen with a mount at one end): GraspWorld's
// handle never turns, the gripper twists round it in place. Each refused sense is turned back
// and the other tried still holding the handle; both refused, the pattern goes on as a fixed
// handle's, pulled from the same grasp, and the door opens. One grasp in all, no retreat.
TEST(PlannerCore, ALeverTurningNeitherWayIsPulledAsAFixedHandleFromTheSameGrasp) {
  Planner p(test::grasp_world_settings());
  GraspWorld w;
  std::vector<std::string> tried;
  int grasps = 0;
  bool retreated = false;
  Phase last = Phase::kIdle;
  run(p, w, door_view(HandleType::kLever, w.handle0), goal(Direction::kAuto), 120.0,
      [&](double, Inputs&, const Planner& pl) {
        const std::string v = task::to_string(pl.status().variant);
        if (pl.phase() != Phase::kIdle && (tried.empty() || tried.back() != v)) tried.push_back(v);
        if (pl.phase() == Phase::kGrasp && last != Phase::kGrasp) ++grasps;
        if (pl.phase() == Phase::kRetreat && pl.status().reason.rfind("opened", 0) != 0) retreated = true;
        last = pl.phase();
      });
  EXPECT_EQ(tried, (std::vector<std::string>{"pull/down", "pull/up", "pull/none"}));
  EXPECT_EQ(grasps, 1);
  EXPECT_FALSE(retreated);
  EXPECT_EQ(p.phase(), Phase::kDone) << p.status().reason;
  EXPECT_EQ(p.status().outcome, task::Outcome::kSuccess);
  EXPECT_EQ(p.status().attempt, 1u);
}

// A locked door whose lever turns down only: turned down (the gripper follows the turn), the door
// neither comes nor goes; turned up, the gripper twists round it in place. Locked, from the lever's
// evidence, before the hook and twist are tried.
TEST(PlannerCore, ALeverTurningOneWayWhoseDoorNeitherComesNorGoesIsLocked) {
  Planner p(test::grasp_world_settings());
  GraspWorld w;
  w.locked = true;
  std::vector<std::string> tried;
  run(p, w, door_view(HandleType::kLever, w.handle0), goal(Direction::kAuto), 200.0,
      [&](double, Inputs& in, const Planner& pl) {
        const std::string v = task::to_string(pl.status().variant);
        if (pl.phase() != Phase::kIdle && (tried.empty() || tried.back() != v)) tried.push_back(v);
        if (pl.phase() == Phase::kOperateHandle && pl.status().variant.side == task::Side::kDown) {
          in.gripper->X_WG.translation() = in.gripper->X_WG_eq.translation();  // the lever goes down
          in.wrench->force_W.setZero();
        }
      });
  EXPECT_EQ(p.phase(), Phase::kFailed);
  EXPECT_EQ(p.status().outcome, task::Outcome::kLocked) << p.status().reason;
  EXPECT_NE(p.status().reason.find("turns one way only"), std::string::npos) << p.status().reason;
  EXPECT_EQ(tried, (std::vector<std::string>{"pull/down", "push/down", "pull/up"}));
  EXPECT_EQ(w.q, 0.0);
}

}  // namespace
}  // namespace ajar::planner
