// IkSolver: FK(IK(X)) == X within 1 mm / 0.01 rad on poses in front of the robot at door-handle
// height with the gripper pointing +x (the reachable part of x 0.5-0.8 m, see below), joint limits
// respected, unreachable poses reported instead of answered.
#include "ajar/arm/ik_solver.hpp"

#include <gtest/gtest.h>

#include "arm_test_model.hpp"

namespace ajar::arm {
namespace {

// Gripper approach axis z_G along +x of B; fingers close along y_G, either horizontal (y_G = +y)
// or vertical (y_G = -z, for a horizontal lever bar).
KDL::Rotation forward_fingers_horizontal() { return KDL::Rotation::RotY(M_PI / 2); }
KDL::Rotation forward_fingers_vertical() { return KDL::Rotation::RotY(M_PI / 2) * KDL::Rotation::RotZ(M_PI / 2); }

class IkSolverTest : public ::testing::Test {
 protected:
  ajar::config::RobotModel model_ = test::iiwa14();
  RobotChain robot_{model_};
  IkSettings settings() {
    IkSettings s;
    s.fallback_seeds = {ready_pose(model_)};
    return s;
  }
};

TEST_F(IkSolverTest, RoundTripAtDoorHandleHeight) {
  IkSolver ik(robot_, settings());
  Eigen::VectorXd seed = ready_pose(model_);
  int solved = 0;
  for (const KDL::Rotation& R : {forward_fingers_horizontal(), forward_fingers_vertical()}) {
    for (double x : {0.72, 0.76, 0.80}) {
      for (double y : {-0.15, 0.0, 0.15}) {
        for (double z : {0.95, 1.0, 1.05, 1.1}) {
          const KDL::Frame target(R, KDL::Vector(x, y, z));
          const IkResult r = ik.solve(target, seed);
          ASSERT_TRUE(r.ok) << "x " << x << " y " << y << " z " << z << ": " << r.position_error << " m, "
                            << r.orientation_error << " rad";
          const KDL::Frame X = robot_.tcp_pose(r.q);
          EXPECT_LE((X.p - target.p).Norm(), 1e-3);
          EXPECT_LE(rotation_distance(X.M, target.M), 0.01);
          for (int i = 0; i < 7; ++i) {
            EXPECT_GE(r.q[i], robot_.limits().lower[i] + 0.02 - 1e-9);
            EXPECT_LE(r.q[i], robot_.limits().upper[i] - 0.02 + 1e-9);
          }
          seed = r.q;  // as the driver does: seeded from the previous solution
          ++solved;
        }
      }
    }
  }
  EXPECT_EQ(solved, 72);
}

// With the shoulder at 0.91 m, a TCP pointing +x at handle height needs the wrist (0.286 m
// behind the TCP) at least 0.41 m from the shoulder (elbow limit 120 deg): x >= ~0.70 m at y = 0.
// Closer poses must be reported unreachable (the IK's best answer breaks the elbow limit).
TEST_F(IkSolverTest, TooCloseIsReportedUnreachable) {
  IkSolver ik(robot_, settings());
  const IkResult r = ik.solve(KDL::Frame(forward_fingers_horizontal(), KDL::Vector(0.5, 0.0, 1.0)), ready_pose(model_));
  EXPECT_FALSE(r.ok);
  EXPECT_GT(r.attempts, 1);
  const IkResult far = ik.solve(KDL::Frame(forward_fingers_horizontal(), KDL::Vector(1.5, 0.0, 1.0)), ready_pose(model_));
  EXPECT_FALSE(far.ok);
  EXPECT_GT(far.position_error, 0.1);
}

TEST_F(IkSolverTest, SmallStepsStayCloseToTheSeed) {
  IkSolver ik(robot_, settings());
  const Eigen::VectorXd seed = ik.solve(KDL::Frame(forward_fingers_horizontal(), KDL::Vector(0.75, 0, 1.0)),
                                        ready_pose(model_)).q;
  // Seed 001's step: 0.5 cm along a line; the redundant DOF must not flip.
  const IkResult r = ik.solve(KDL::Frame(forward_fingers_horizontal(), KDL::Vector(0.75, 0.005, 1.0)), seed);
  ASSERT_TRUE(r.ok);
  EXPECT_LT((r.q - seed).cwiseAbs().maxCoeff(), 0.05);
}

}  // namespace
}  // namespace ajar::arm

namespace ajar::arm {
namespace {

// An equilibrium point a few millimetres past the elbow limit (x = 0.70 m is about the closest
// forward pose): the arm takes the nearest pose inside the limits rather than none, flagged
// at_limit; far past it (x = 0.5 m, above) stays unreachable.
TEST_F(IkSolverTest, JustPastAJointLimitGivesTheNearestPoseInsideFlaggedAtLimit) {
  IkSolver ik(robot_, settings());
  Eigen::VectorXd seed = ready_pose(model_);
  bool saw_at_limit = false;
  for (double x = 0.76; x >= 0.66; x -= 0.005) {
    const KDL::Frame target(forward_fingers_horizontal(), KDL::Vector(x, 0.0, 1.0));
    const IkResult r = ik.solve(target, seed);
    if (!r.ok) {
      EXPECT_GT(r.position_error + 0.1 * r.orientation_error, 1e-3) << "an exact answer was refused at x " << x;
      break;
    }
    for (int i = 0; i < 7; ++i) {
      EXPECT_GE(r.q[i], robot_.limits().lower[i] + 0.02 - 1e-9);
      EXPECT_LE(r.q[i], robot_.limits().upper[i] - 0.02 + 1e-9);
    }
    if (r.at_limit) {
      saw_at_limit = true;
      EXPECT_LE(r.position_error, ik.settings().at_limit_position_tolerance);
      EXPECT_GT(r.position_error + 0.1 * r.orientation_error, 1e-4) << "at_limit means not exact";
    } else {
      EXPECT_LE(r.position_error, 1e-3);
    }
    seed = r.q;
  }
  EXPECT_TRUE(saw_at_limit) << "walking towards the robot passes through the at-limit band";
}

}  // namespace
}  // namespace ajar::arm
