// The controller in closed loop with a KDL rigid-body model of the same arm at 1 kHz (the
// MuJoCo world's stand-in): it holds still under gravity, and tracks seed 001's equilibrium
// point line (0.5 cm every 100 ms). Prints the tracking figures. Also the TCP stiffness of the
// default gains against seed 001's 1800 N/m normal to the door.
#include <cstdio>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "ajar/arm/arm_controller.hpp"
#include "arm_test_model.hpp"
#include "kdl_sim_arm.hpp"

namespace ajar::arm {
namespace {

constexpr double kDt = 0.001;

TEST(ArmClosedLoop, HoldsStillUnderGravity) {
  const auto model = test::iiwa14();
  const ArmConfig config = resolve_arm_config(ajar::config::ArmParameters(), model);
  ArmController c(model, config.settings);
  const Eigen::VectorXd q0 = ready_pose(model);
  test::KdlSimArm sim(model, q0);
  const KDL::Vector p0 = sim.robot().tcp_pose(q0).p;
  double max_drift = 0;
  for (int k = 0; k < 3000; ++k) {
    const ArmStepOutput& out = c.step({k * kDt, kDt, sim.q(), sim.qdot()});
    sim.step(out.tau, kDt);
    max_drift = std::max(max_drift, (sim.robot().tcp_pose(sim.q()).p - p0).Norm());
  }
  std::printf("[arm] hold under gravity, 3 s: max TCP drift %.6f m\n", max_drift);
  EXPECT_LT(max_drift, 1e-4);
  EXPECT_LT(sim.qdot().cwiseAbs().maxCoeff(), 1e-4);
}

TEST(ArmClosedLoop, TracksAnEquilibriumPointLine) {
  const auto model = test::iiwa14();
  const ArmConfig config = resolve_arm_config(ajar::config::ArmParameters(), model);
  ArmController c(model, config.settings);
  const Eigen::VectorXd q0 = ready_pose(model);
  test::KdlSimArm sim(model, q0);
  const KDL::Frame X0 = sim.robot().tcp_pose(q0);
  // Seed 001's twisting line: in the door plane (y-z), 20 deg from vertical, downward,
  // 0.5 cm a step at 10 Hz, for 2 s (10 cm).
  const double a = 20.0 * M_PI / 180.0;
  const KDL::Vector dir(0, std::sin(a), -std::cos(a));
  double sum_sq = 0, max_err = 0, sum_sq_eq = 0;
  int samples = 0;
  KDL::Vector ep_p = X0.p;
  for (int k = 0; k < 3000; ++k) {
    const double t = k * kDt;
    if (k % 100 == 0 && k <= 2000) {
      ep_p = X0.p + dir * (0.005 * (k / 100));
      c.on_equilibrium_point({false, KDL::Frame(X0.M, ep_p), 1.0}, t);
    }
    const ArmStepOutput& out = c.step({t, kDt, sim.q(), sim.qdot()});
    sim.step(out.tau, kDt);
    const KDL::Vector p = sim.robot().tcp_pose(sim.q()).p;
    const double err = (p - ep_p).Norm();
    if (k >= 100 && k < 2000) {  // while the line is moving
      sum_sq += err * err;
      sum_sq_eq += (p - out.X_WG_eq.p).Norm() * (p - out.X_WG_eq.p).Norm();
      max_err = std::max(max_err, err);
      ++samples;
    }
  }
  const KDL::Frame X_end = sim.robot().tcp_pose(sim.q());
  const double final_err = (X_end.p - ep_p).Norm();
  const double final_rot = rotation_distance(X_end.M, X0.M);
  std::printf("[arm] EP line 0.5 cm / 100 ms, 10 cm: TCP to latest EP RMS %.4f m, max %.4f m; TCP to "
              "the interpolated equilibrium RMS %.5f m; 1 s after the last EP %.5f m, %.5f rad\n",
              std::sqrt(sum_sq / samples), max_err, std::sqrt(sum_sq_eq / samples), final_err, final_rot);
  // The EPs stopped 1 s ago: the driver holds (command_timeout 0.5 s), without a jump.
  EXPECT_EQ(c.mode(), ArmMode::kHolding);
  EXPECT_LT(std::sqrt(sum_sq / samples), 0.01);
  EXPECT_LT(max_err, 0.015);
  EXPECT_LT(final_err, 0.001);
  EXPECT_LT(final_rot, 0.01);
}

// Force-to-displacement stiffness of the TCP, 1 / (J Kp^-1 J^T)_ii, with the default gains.
TEST(ArmStiffness, AboutSeed001sAtTheDoor) {
  const auto model = test::iiwa14();
  const ArmConfig config = resolve_arm_config(ajar::config::ArmParameters(), model);
  RobotChain robot(model);
  IkSettings s;
  s.fallback_seeds = {ready_pose(model)};
  IkSolver ik(robot, s);
  for (double x : {0.75, 0.80}) {
    const IkResult r = ik.solve(KDL::Frame(KDL::Rotation::RotY(M_PI / 2), KDL::Vector(x, 0, 1.0)), ready_pose(model));
    ASSERT_TRUE(r.ok);
    Eigen::MatrixXd J;
    robot.jacobian(r.q, J);
    const Eigen::Matrix3d C =
        J.topRows(3) * config.settings.gains.kp.cwiseInverse().asDiagonal() * J.topRows(3).transpose();
    std::printf("[arm] TCP stiffness at x %.2f z 1.00: %.0f N/m along x (normal to the door), %.0f y, %.0f z\n",
                x, 1 / C(0, 0), 1 / C(1, 1), 1 / C(2, 2));
    EXPECT_GT(1 / C(0, 0), 1400.0);
    EXPECT_LT(1 / C(0, 0), 2400.0);
    EXPECT_LT(1 / C(1, 1), 500.0);  // softer in the door plane, as in seed 001
    EXPECT_LT(1 / C(2, 2), 500.0);
  }
}

}  // namespace
}  // namespace ajar::arm
