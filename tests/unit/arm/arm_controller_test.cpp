// ArmController: start without a jump, EP -> IK -> q_eq in bounded steps, HOLD on a planner HOLD,
// on a deadline, on a lost planner; resume without a jump; IK failure keeps q_eq; bad states.
#include "ajar/arm/arm_controller.hpp"

#include <gtest/gtest.h>

#include "arm_test_model.hpp"

namespace ajar::arm {
namespace {

constexpr double kDt = 0.001;

class ArmControllerTest : public ::testing::Test {
 protected:
  ajar::config::RobotModel model_ = test::iiwa14();
  ArmConfig config_ = resolve_arm_config(ajar::config::ArmParameters(), model_);
  Eigen::VectorXd q0_ = ready_pose(model_);
  double now_ = 10.0;

  // One step with the arm standing at q (the plant is not simulated here).
  const ArmStepOutput& step(ArmController& c, const Eigen::VectorXd& q) {
    ArmStepInput in;
    in.now = now_;
    in.period = kDt;
    in.q = q;
    in.qdot = Eigen::VectorXd::Zero(7);
    now_ += kDt;
    return c.step(in);
  }
  EquilibriumCommand ep_at(const KDL::Vector& p) {
    EquilibriumCommand ep;
    ep.X_WG = KDL::Frame(KDL::Rotation::RotY(M_PI / 2), p);
    return ep;
  }
  static bool has_event(const std::vector<ArmEvent>& events, const std::string& text) {
    for (const auto& e : events) {
      if (e.text.find(text) != std::string::npos) return true;
    }
    return false;
  }
};

TEST_F(ArmControllerTest, StartsHoldingTheMeasuredPoseWithGravityOnly) {
  ArmController c(model_, config_.settings);
  const ArmStepOutput& out = step(c, q0_);
  EXPECT_EQ(out.mode, ArmMode::kHolding);
  EXPECT_LT((out.q_eq - q0_).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((out.tau - out.gravity).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_GT(out.gravity.cwiseAbs().maxCoeff(), 10.0);  // the arm is out front: real gravity load
}

TEST_F(ArmControllerTest, EquilibriumPointMovesQeqInBoundedStepsToTheIkSolution) {
  ArmController c(model_, config_.settings);
  step(c, q0_);
  const KDL::Vector X0 = c.robot().tcp_pose(q0_).p;
  const KDL::Vector goal = X0 + KDL::Vector(0.0, 0.02, -0.02);
  Eigen::VectorXd prev = step(c, q0_).q_eq;
  double max_step = 0;
  for (int i = 0; i < 300; ++i) {
    if (i % 100 == 0) c.on_equilibrium_point(ep_at(goal), now_);  // 10 Hz
    const ArmStepOutput& out = step(c, q0_);
    max_step = std::max(max_step, (out.q_eq - prev).cwiseAbs().maxCoeff());
    prev = out.q_eq;
  }
  EXPECT_EQ(c.mode(), ArmMode::kTracking);
  EXPECT_LE(max_step, config_.settings.max_joint_step + 1e-12);
  const KDL::Frame X_eq = c.robot().tcp_pose(prev);
  EXPECT_LT((X_eq.p - goal).Norm(), 1e-3);
  EXPECT_TRUE(has_event(c.take_events(), "TRACK"));
}

TEST_F(ArmControllerTest, StoppedEquilibriumPointsHoldAfterTheTimeoutWithoutAJump) {
  ArmController c(model_, config_.settings);
  step(c, q0_);
  const KDL::Vector goal = c.robot().tcp_pose(q0_).p + KDL::Vector(0, 0, 0.03);
  c.on_equilibrium_point(ep_at(goal), now_);
  for (int i = 0; i < 200; ++i) step(c, q0_);
  ASSERT_EQ(c.mode(), ArmMode::kTracking);
  const Eigen::VectorXd q_eq_tracking = c.step({now_, kDt, q0_, Eigen::VectorXd::Zero(7)}).q_eq;
  ASSERT_GT((q_eq_tracking - q0_).norm(), 0.01);  // q_eq is away from where the arm stands
  // No EP for 0.5 s: still tracking just before the timeout, holding just after it.
  Eigen::VectorXd prev = q_eq_tracking;
  int hold_step = -1;
  for (int i = 0; i < 800; ++i) {
    const ArmStepOutput& out = step(c, q0_);
    ASSERT_LE((out.q_eq - prev).cwiseAbs().maxCoeff(), config_.settings.max_joint_step + 1e-12) << i;
    prev = out.q_eq;
    if (out.mode == ArmMode::kHolding && hold_step < 0) hold_step = i;
  }
  EXPECT_GT(hold_step, 280);  // 0.5 s after the EP at step 0 (200 steps already passed)
  EXPECT_LT(hold_step, 320);
  // Held compliantly where the arm is: q_eq ramped to the measured q, the spring is relaxed.
  EXPECT_LT((prev - q0_).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_TRUE(has_event(c.take_events(), "no equilibrium point for"));
}

TEST_F(ArmControllerTest, PlannerHoldAndLostPlannerHoldThenResume) {
  ArmController c(model_, config_.settings);
  step(c, q0_);
  const KDL::Vector p0 = c.robot().tcp_pose(q0_).p;
  c.on_equilibrium_point(ep_at(p0 + KDL::Vector(0, 0.02, 0)), now_);
  step(c, q0_);
  ASSERT_EQ(c.mode(), ArmMode::kTracking);
  EquilibriumCommand hold = ep_at(p0);
  hold.hold = true;
  c.on_equilibrium_point(hold, now_);
  step(c, q0_);
  EXPECT_EQ(c.mode(), ArmMode::kHolding);
  EXPECT_TRUE(has_event(c.take_events(), "the planner asked to hold"));

  c.on_equilibrium_point(ep_at(p0 + KDL::Vector(0, -0.02, 0)), now_);
  step(c, q0_);  // converted at once after a hold
  ASSERT_EQ(c.mode(), ArmMode::kTracking);
  c.on_planner_lost(now_, "planner lost liveliness");
  const ArmStepOutput& out = step(c, q0_);
  EXPECT_EQ(out.mode, ArmMode::kHolding);
  EXPECT_TRUE(has_event(c.take_events(), "planner lost liveliness"));
}

TEST_F(ArmControllerTest, UnreachableEquilibriumKeepsTheLastQeq) {
  ArmController c(model_, config_.settings);
  step(c, q0_);
  c.on_equilibrium_point(ep_at(KDL::Vector(0.45, 0, 1.0)), now_);  // too close for the elbow
  const ArmStepOutput& out = step(c, q0_);
  EXPECT_TRUE(out.ik_ran);
  EXPECT_FALSE(out.ik_ok);
  EXPECT_EQ(out.mode, ArmMode::kHolding);
  EXPECT_LT((out.q_eq - q0_).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_TRUE(has_event(c.take_events(), "IK failed"));
  EXPECT_EQ(c.ik_failures(), 1u);
}

TEST_F(ArmControllerTest, NonFiniteStateRepeatsTheLastTorque) {
  ArmController c(model_, config_.settings);
  const Eigen::VectorXd tau = step(c, q0_).tau;
  Eigen::VectorXd bad = q0_;
  bad[3] = std::nan("");
  const ArmStepOutput& out = step(c, bad);
  EXPECT_TRUE(out.input_rejected);
  EXPECT_EQ(out.tau, tau);
  EXPECT_TRUE(has_event(c.take_events(), "rejected"));
}

// Out of range (README "Faults"): a joint 100 rad off (a broken encoder word) or turning at 50
// times its speed limit is no reading of this arm: the last torque again, never a kick computed
// from it; the arm goes on with the next sound state. Rejections are counted and logged once per
// 1000, so a broken bus at 1 kHz does not flood the log.
TEST_F(ArmControllerTest, OutOfRangeStateRepeatsTheLastTorqueCountedAndLoggedSparingly) {
  ArmController c(model_, config_.settings);
  const Eigen::VectorXd tau = step(c, q0_).tau;
  c.take_events();
  Eigen::VectorXd far = q0_;
  far[1] += 100.0;
  const ArmStepOutput& out = step(c, far);
  EXPECT_TRUE(out.input_rejected);
  EXPECT_EQ(out.tau, tau);
  EXPECT_TRUE(has_event(c.take_events(), "outside its limits"));
  ArmStepInput fast;
  fast.now = now_;
  fast.period = kDt;
  fast.q = q0_;
  fast.qdot = Eigen::VectorXd::Zero(7);
  fast.qdot[4] = 50.0 * c.robot().limits().max_velocity[4];
  now_ += kDt;
  EXPECT_TRUE(c.step(fast).input_rejected);
  EXPECT_EQ(c.step(fast).tau, tau);
  for (int i = 0; i < 997; ++i) step(c, far);
  EXPECT_EQ(c.rejected_states(), 1000u);
  EXPECT_TRUE(c.take_events().empty()) << "every rejection logged";
  step(c, far);  // the 1001st: logged again
  EXPECT_TRUE(has_event(c.take_events(), "1001 rejected so far"));
  // A sound state is taken again, a small way outside the limits too (the world's soft limits).
  Eigen::VectorXd edge = q0_;
  edge[0] = c.robot().limits().upper[0] + 0.5 * ArmController::kStateLimitSlack;
  EXPECT_FALSE(step(c, edge).input_rejected);
}

TEST_F(ArmControllerTest, QStartIsRampedToNotJumpedTo) {
  ArmSettings s = config_.settings;
  s.q_start = q0_;
  ArmController c(model_, s);
  const Eigen::VectorXd q_up = Eigen::VectorXd::Zero(7);
  Eigen::VectorXd prev = step(c, q_up).q_eq;
  EXPECT_LT((prev - q_up).cwiseAbs().maxCoeff(), s.max_joint_step + 1e-12);
  for (int i = 0; i < 3000; ++i) {
    const Eigen::VectorXd q_eq = step(c, q_up).q_eq;
    ASSERT_LE((q_eq - prev).cwiseAbs().maxCoeff(), s.max_joint_step + 1e-12);
    prev = q_eq;
  }
  EXPECT_LT((prev - q0_).cwiseAbs().maxCoeff(), 1e-9);
}

TEST_F(ArmControllerTest, ResetRestartsFromTheMeasuredPose) {
  ArmController c(model_, config_.settings);
  step(c, q0_);
  c.on_equilibrium_point(ep_at(c.robot().tcp_pose(q0_).p + KDL::Vector(0, 0, 0.05)), now_);
  for (int i = 0; i < 100; ++i) step(c, q0_);
  c.reset();
  Eigen::VectorXd q_elsewhere = q0_;
  q_elsewhere[0] += 0.2;
  const ArmStepOutput& out = step(c, q_elsewhere);
  EXPECT_EQ(out.mode, ArmMode::kHolding);
  EXPECT_LT((out.q_eq - q_elsewhere).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(ArmConfig, DefaultsAndBadParameters) {
  const auto model = test::iiwa14();
  ajar::config::ArmParameters p;
  const ArmConfig c = resolve_arm_config(p, model);
  EXPECT_DOUBLE_EQ(c.settings.command_timeout, 0.5);
  EXPECT_DOUBLE_EQ(c.settings.ik_rate_hz, 100.0);
  EXPECT_EQ(c.settings.gains.kp.size(), 7);
  EXPECT_DOUBLE_EQ(c.gripper.max_width, 0.10);
  EXPECT_DOUBLE_EQ(c.gripper.max_force, 80);
  p.add_kp(1.0);
  EXPECT_THROW(resolve_arm_config(p, model), std::invalid_argument);
  p.clear_kp();
  p.set_command_timeout(-1);
  EXPECT_THROW(resolve_arm_config(p, model), std::invalid_argument);
}

}  // namespace
}  // namespace ajar::arm
