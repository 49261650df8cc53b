// EpcLaw: seed 001's eq. (1) with the torque and velocity limits; EquilibriumTracker: q_eq moves
// in bounded steps inside the joint limits.
#include "ajar/arm/epc_law.hpp"

#include <gtest/gtest.h>

#include "ajar/arm/equilibrium_tracker.hpp"

namespace ajar::arm {
namespace {

JointLimits two_joint_limits() {
  JointLimits l;
  l.lower = Eigen::Vector2d(-1.0, -2.0);
  l.upper = Eigen::Vector2d(1.0, 2.0);
  l.max_velocity = Eigen::Vector2d(1.0, 2.0);
  l.max_torque = Eigen::Vector2d(50.0, 10.0);
  return l;
}

TEST(EpcLaw, GravityPlusScaledSpringAndDamper) {
  EpcLaw law({Eigen::Vector2d(100, 20), Eigen::Vector2d(10, 2)}, two_joint_limits());
  Eigen::VectorXd tau;
  const auto flags = law.compute(Eigen::Vector2d(0.1, -0.1), Eigen::Vector2d(0.5, 0.5),
                                 Eigen::Vector2d(0.0, 0.0), 0.8, Eigen::Vector2d(3.0, -1.0), tau);
  EXPECT_NEAR(tau[0], 3.0 + 0.8 * (-100 * 0.1 - 10 * 0.5), 1e-12);
  EXPECT_NEAR(tau[1], -1.0 + 0.8 * (-20 * -0.1 - 2 * 0.5), 1e-12);
  EXPECT_EQ(flags.torque_clipped, 0);
  EXPECT_EQ(flags.velocity_guarded, 0);
}

TEST(EpcLaw, AtEquilibriumAndRestOnlyGravity) {
  EpcLaw law({Eigen::Vector2d(100, 20), Eigen::Vector2d(10, 2)}, two_joint_limits());
  Eigen::VectorXd tau;
  law.compute(Eigen::Vector2d(0.3, 0.2), Eigen::Vector2d::Zero(), Eigen::Vector2d(0.3, 0.2), 1.0,
              Eigen::Vector2d(7.0, 2.0), tau);
  EXPECT_DOUBLE_EQ(tau[0], 7.0);
  EXPECT_DOUBLE_EQ(tau[1], 2.0);
}

TEST(EpcLaw, TorqueIsClippedToMaxTorque) {
  EpcLaw law({Eigen::Vector2d(1000, 1000), Eigen::Vector2d(0, 0)}, two_joint_limits());
  Eigen::VectorXd tau;
  const auto flags = law.compute(Eigen::Vector2d(-0.9, 1.0), Eigen::Vector2d::Zero(), Eigen::Vector2d(0.9, -1.0),
                                 1.0, Eigen::Vector2d::Zero(), tau);
  EXPECT_DOUBLE_EQ(tau[0], 50.0);
  EXPECT_DOUBLE_EQ(tau[1], -10.0);
  EXPECT_EQ(flags.torque_clipped, 2);
}

TEST(EpcLaw, OverspeedDropsTheSpringThatWouldAccelerate) {
  EpcLaw law({Eigen::Vector2d(100, 100), Eigen::Vector2d(1, 1)}, two_joint_limits());
  Eigen::VectorXd tau;
  // Joint 1 at 1.5 rad/s (> 1.0) toward q_eq: spring dropped, damping stays.
  // Joint 2 at 2.5 rad/s (> 2.0) away from q_eq: the spring brakes it, kept.
  const auto flags = law.compute(Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(1.5, 2.5), Eigen::Vector2d(0.5, -0.5),
                                 1.0, Eigen::Vector2d::Zero(), tau);
  EXPECT_NEAR(tau[0], -1.5, 1e-12);
  EXPECT_DOUBLE_EQ(tau[1], -10.0);
  EXPECT_EQ(flags.velocity_guarded, 1);
}

TEST(EpcLaw, RejectsWrongGainSizes) {
  EXPECT_THROW(EpcLaw({Eigen::Vector3d(1, 1, 1), Eigen::Vector2d(1, 1)}, two_joint_limits()), std::invalid_argument);
  EXPECT_THROW(EpcLaw({Eigen::Vector2d(-1, 1), Eigen::Vector2d(1, 1)}, two_joint_limits()), std::invalid_argument);
}

TrackerSettings tracker_settings() {
  const JointLimits l = two_joint_limits();
  TrackerSettings s;
  s.lower = l.lower;
  s.upper = l.upper;
  s.max_velocity = l.max_velocity;
  s.limit_margin = 0.05;
  s.max_joint_step = 0.001;
  s.velocity_fraction = 0.5;
  return s;
}

TEST(EquilibriumTracker, StartsAtTheMeasuredPoseClampedInsideTheLimits) {
  EquilibriumTracker t(tracker_settings());
  t.start(Eigen::Vector2d(0.2, 2.5), 1.0);
  EXPECT_DOUBLE_EQ(t.q_eq()[0], 0.2);
  EXPECT_DOUBLE_EQ(t.q_eq()[1], 1.95);  // upper 2.0 - margin 0.05
}

TEST(EquilibriumTracker, MovesInBoundedStepsAndArrivesTogether) {
  EquilibriumTracker t(tracker_settings());
  t.start(Eigen::Vector2d(0.0, 0.0), 1.0);
  t.set_target(Eigen::Vector2d(0.05, -0.02), 0.1);  // over one IK period of 0.1 s
  Eigen::VectorXd prev = t.q_eq();
  int steps = 0;
  while (!t.at_target() && steps < 1000) {
    t.step(0.001);
    const Eigen::VectorXd d = t.q_eq() - prev;
    // Joint 1 may move 0.5 * 1.0 rad/s * 1 ms = 0.5 mrad a step; max_joint_step is 1 mrad.
    ASSERT_LE(std::abs(d[0]), 0.0005 + 1e-12);
    ASSERT_LE(std::abs(d[1]), 0.001 + 1e-12);
    // Straight line in joint space: the direction never changes.
    if (d.norm() > 0) {
      ASSERT_NEAR(d[1] / d[0], -0.4, 1e-9);
    }
    prev = t.q_eq();
    ++steps;
  }
  EXPECT_TRUE(t.at_target());
  EXPECT_EQ(steps, 100);  // 0.05 rad at 0.5 mrad a step; the 0.1 s period asked the same rate
}

TEST(EquilibriumTracker, TargetsOutsideTheLimitsAreClamped) {
  EquilibriumTracker t(tracker_settings());
  t.start(Eigen::Vector2d(0.9, 0.0), 1.0);
  t.set_target(Eigen::Vector2d(3.0, 0.0), 0.0);
  for (int i = 0; i < 1000; ++i) t.step(0.001);
  EXPECT_DOUBLE_EQ(t.q_eq()[0], 0.95);
}

TEST(EquilibriumTracker, AlphaRamps) {
  EquilibriumTracker t(tracker_settings());
  t.start(Eigen::Vector2d::Zero(), 1.0);
  t.set_alpha_target(0.6);
  t.step(0.01);
  EXPECT_NEAR(t.alpha(), 0.98, 1e-12);  // 2 /s * 10 ms
  for (int i = 0; i < 100; ++i) t.step(0.01);
  EXPECT_DOUBLE_EQ(t.alpha(), 0.6);
}

}  // namespace
}  // namespace ajar::arm
