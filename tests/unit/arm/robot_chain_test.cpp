// RobotChain: the KDL chain built from the robot model, against hand-computed kinematics and
// gravity torques of deployments/robots/iiwa14.pbtxt.
#include "ajar/arm/robot_chain.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "arm_test_model.hpp"

namespace ajar::arm {
namespace {

TEST(RobotChain, StraightUpAtZero) {
  RobotChain robot(test::iiwa14());
  ASSERT_EQ(robot.joint_count(), 7u);
  EXPECT_EQ(robot.joint_names().front(), "joint_1");
  const KDL::Frame X_BG = robot.tcp_pose(Eigen::VectorXd::Zero(7));
  // torso 0.55, base-J2 0.36, J2-J4 0.42, J4-J6 0.40, J6-flange 0.126, flange-TCP 0.045 + 0.16
  // (the sensor frame sits 0.045 past J7's 0.081, so flange + sensor = 0.126; TCP 0.16 in S).
  const double z = 0.55 + 0.36 + 0.42 + 0.40 + 0.126 + 0.16;
  EXPECT_NEAR(X_BG.p.x(), 0.0, 1e-12);
  EXPECT_NEAR(X_BG.p.y(), 0.0, 1e-12);
  EXPECT_NEAR(X_BG.p.z(), z, 1e-12);
  EXPECT_NEAR(rotation_distance(X_BG.M, KDL::Rotation::Identity()), 0.0, 1e-12);
  EXPECT_NEAR(robot.sensor_pose(Eigen::VectorXd::Zero(7)).p.z(), z - 0.16, 1e-12);
}

TEST(RobotChain, ShoulderAtNinetyDegreesPointsForward) {
  RobotChain robot(test::iiwa14());
  Eigen::VectorXd q = Eigen::VectorXd::Zero(7);
  q[1] = M_PI / 2;  // joint 2 about +y tips the arm from +z to +x
  const KDL::Frame X = robot.tcp_pose(q);
  EXPECT_NEAR(X.p.x(), 0.42 + 0.40 + 0.126 + 0.16, 1e-9);
  EXPECT_NEAR(X.p.z(), 0.55 + 0.36, 1e-9);
  // The tool z axis (approach) now points along +x of B.
  EXPECT_NEAR(X.M.UnitZ().x(), 1.0, 1e-9);
}

TEST(RobotChain, NoGravityTorqueStraightUpOnTheAxes) {
  RobotChain robot(test::iiwa14());
  Eigen::VectorXd tau;
  robot.gravity_torque(Eigen::VectorXd::Zero(7), tau);
  EXPECT_NEAR(tau[0], 0.0, 1e-9);  // vertical axis: gravity has no moment about it
  EXPECT_NEAR(tau[6], 0.0, 1e-9);
}

// Horizontal arm (q2 = 90 deg, rest 0): joint 2 (axis +y) holds sum m_i g x_i, with x_i the
// horizontal distance of each COM beyond joint 2 (link z offsets become x); joint 4 (axis -y)
// and joint 6 (axis +y) the same for the links beyond them, signs from their axes; joint 3
// (axis now +x) holds the COMs' y offsets. Hand-computed from the numbers in iiwa14.pbtxt.
TEST(RobotChain, GravityOfHorizontalArmMatchesHandComputation) {
  RobotChain robot(test::iiwa14());
  Eigen::VectorXd q = Eigen::VectorXd::Zero(7);
  q[1] = M_PI / 2;
  Eigen::VectorXd tau;
  robot.gravity_torque(q, tau);
  const double g = 9.81;
  // (mass, x of COM from joint 2, y of COM): links 2..7 and the gripper body.
  struct Body { double m, x, y; };
  const Body bodies[] = {
      {4.0, 0.042, 0.059},                      // link 2, in joint 2's frame
      {3.0, 0.2045 + 0.13, 0.03},               // link 3
      {2.7, 0.42 + 0.034, 0.067},               // link 4
      {1.7, 0.42 + 0.1845 + 0.076, 0.021},      // link 5
      {1.8, 0.82 + 0.0004, 0.0006},             // link 6
      {0.3, 0.82 + 0.081 + 0.02, 0.0},          // link 7
      {0.9, 0.82 + 0.126 + 0.055, 0.0},         // gripper body in S
  };
  double t2 = 0, t3 = 0, t4 = 0, t6 = 0;
  for (int i = 0; i < 7; ++i) {
    const Body& b = bodies[i];
    t2 += -b.m * g * b.x;              // holding torque about +y is -r x (m g down)
    if (i >= 1) t3 += b.m * g * b.y;   // about +x: r=(x,y,0), F=(0,0,-mg): moment_x = -y m g
    if (i >= 2) t4 += b.m * g * (b.x - 0.42);   // axis -y flips the sign
    if (i >= 4) t6 += -b.m * g * (b.x - 0.82);
  }
  EXPECT_NEAR(tau[0], 0.0, 1e-9);
  EXPECT_NEAR(tau[1], t2, 1e-6);
  EXPECT_NEAR(tau[2], t3, 1e-6);
  EXPECT_NEAR(tau[3], t4, 1e-6);
  EXPECT_NEAR(tau[5], t6, 1e-6);
  EXPECT_LT(tau[1], -50.0);  // sanity: 14.4 kg beyond joint 2 at ~0.43 m
}

TEST(RobotChain, BadModelsGiveClearErrors) {
  auto model = test::iiwa14();
  model.mutable_joints(2)->clear_axis();
  try {
    RobotChain robot(model);
    FAIL() << "expected ModelError";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("joint 3 'joint_3'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("axis"), std::string::npos) << e.what();
  }
  model = test::iiwa14();
  model.mutable_joints(0)->set_lower(1.0);
  model.mutable_joints(0)->set_upper(-1.0);
  EXPECT_THROW(RobotChain{model}, ModelError);
  model = test::iiwa14();
  model.mutable_gripper()->mutable_body()->add_inertia(1.0);  // 7 values
  EXPECT_THROW(RobotChain{model}, ModelError);
  EXPECT_THROW(load_robot_model("no/such/robot.pbtxt"), ModelError);
}

TEST(RobotChain, WrongJointVectorSizeThrows) {
  RobotChain robot(test::iiwa14());
  EXPECT_THROW(robot.tcp_pose(Eigen::VectorXd::Zero(6)), std::invalid_argument);
}

}  // namespace
}  // namespace ajar::arm
