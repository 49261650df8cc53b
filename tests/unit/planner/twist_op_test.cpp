// TwistOp alone (ops/twist.hpp) on LeverWorld's lever, hooked first by HookOp: its three ends
// (door motion, force stop, slip-off) and its timing.
#include <gtest/gtest.h>

#include "ajar/planner/ops/hook.hpp"
#include "ajar/planner/ops/twist.hpp"
#include "op_harness.hpp"

namespace ajar::planner {
namespace {

using test::LeverWorld;
using test::OpHarness;

// A harness whose gripper sits hooked on the left tip of `w`'s lever.
OpHarness hooked(LeverWorld& w) {
  OpHarness h;
  h.door = test::door_view(HandleType::kLever, w.pivot + Eigen::Vector3d(0, 0.08, 0));
  h.door.tip_left_W = w.pivot + Eigen::Vector3d(0, w.length, 0);
  h.door.tip_right_W = w.pivot;
  h.variant = make_variant(HandleType::kLever, Direction::kPush, 1);
  HookOp hook(h.t);
  EXPECT_EQ(h.run(w, hook, 30.0), OpResult::kDone) << h.status.reason;
  h.status.travel = 0.0;
  return h;
}

TEST(TwistOp, AsksForAReferenceScanThenStopsOnDoorMotion) {
  LeverWorld w;
  OpHarness h = hooked(w);
  const double start = h.t;
  TwistOp op(start);
  const std::size_t first = h.history.size();
  const OpResult r = h.run(w, op, 30.0);
  ASSERT_EQ(r, OpResult::kDone) << h.status.reason;
  EXPECT_TRUE(h.history[first].request_motion_reference);
  EXPECT_EQ(h.status.reason, "door motion while twisting");
  EXPECT_TRUE(h.evidence.door_motion_seen);
  EXPECT_TRUE(w.unlatched);
  EXPECT_GT(h.t - start, h.settings.twist_motion_delay);
  EXPECT_LT(w.max_force, h.settings.force_limit);
}

TEST(TwistOp, MovesOneTwistStepPerTwistPeriodDownTheLine) {
  LeverWorld w;
  OpHarness h = hooked(w);
  TwistOp op(h.t);
  std::vector<double> travels;
  for (int i = 0; i < 26; ++i) {  // 0.5 s: five twist periods, no door motion yet
    ASSERT_EQ(h.step(w, op), OpResult::kRunning) << h.status.reason;
    travels.push_back(h.status.travel);
  }
  int advances = 0;
  for (std::size_t i = 1; i < travels.size(); ++i) {
    const double d = travels[i] - travels[i - 1];
    if (d > 1e-9) {
      ++advances;
      // twist_step along the line from the previous equilibrium point (the push's correction
      // is normal to the door, so it projects onto the line by sin(twist_angle) at most)
      EXPECT_NEAR(d, h.settings.twist_step, h.settings.twist_step * std::sin(h.settings.twist_angle) + 1e-9);
    }
  }
  EXPECT_GE(advances, 4);
  EXPECT_LE(advances, 5);
}

TEST(TwistOp, ALockedLeverStopsAtTheForceStopLevelAndUnloads) {
  LeverWorld w;
  w.locked = true;
  w.K_z = 1500.0;  // stiff enough to reach the stop level within the line
  OpHarness h = hooked(w);
  TwistOp op(h.t);
  const OpResult r = h.run(w, op, 30.0);
  ASSERT_EQ(r, OpResult::kDone) << h.status.reason;
  EXPECT_EQ(h.status.reason, "twist force above force_limit (end stop or locked)");
  EXPECT_FALSE(h.evidence.door_motion_seen);
  // The equilibrium point went to the measured gripper, twist_unload off the door (normal -x).
  EXPECT_NEAR(h.ep.translation().x(), w.X_WG.translation().x() - h.settings.twist_unload, 1e-9);
  EXPECT_LT(w.max_force, h.settings.force_limit + 10.0);
}

TEST(TwistOp, ALeverGoneAfterTheGraceIsASlipOffMistake) {
  LeverWorld w;
  OpHarness h = hooked(w);
  TwistOp op(h.t);
  const double start = h.t;
  OpResult r = OpResult::kRunning;
  while (r == OpResult::kRunning && h.t < start + 10.0) {
    if (h.status.travel > 0.01) w.no_lever = true;
    r = h.step(w, op);
  }
  ASSERT_EQ(r, OpResult::kMistake);
  EXPECT_EQ(h.status.reason, "twist force below slip_force: slipped off the handle");
  EXPECT_GT(h.t - start, h.settings.twist_grace);
}

// Lost off the lever's end after pushing it well down (the lever turned, the door stayed): the
// twist is over, not a mistake; the check after the push decides.
TEST(TwistOp, ALeverLostAfterTurningItWellDownEndsTheTwist) {
  LeverWorld w;
  OpHarness h = hooked(w);
  TwistOp op(h.t);
  const double start = h.t;
  double peak = 0.0;
  OpResult r = OpResult::kRunning;
  while (r == OpResult::kRunning && h.t < start + 20.0) {
    if (h.status.travel > 0.5 * h.settings.twist_max_travel) w.no_lever = true;
    r = h.step(w, op);
    if (h.last_in.wrench) peak = std::max(peak, h.last_in.wrench->force_W.norm());
  }
  ASSERT_GE(peak, h.settings.push_force) << "the lever was never loaded: the case is not tested";
  ASSERT_EQ(r, OpResult::kDone) << h.status.reason;
  EXPECT_EQ(h.status.reason, "slipped off the lever's end after turning it, without door motion");
}

}  // namespace
}  // namespace ajar::planner
