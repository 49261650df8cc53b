// Gravity load of the gripper (0.9 kg, com (0, 0, 0.055) m in S) and the S -> W rotation,
// hand-computed, then through FtProcessor: a known mass at known poses gives zero wrench.
#include <gtest/gtest.h>

#include <cmath>

#include "ajar/ft_sensor/gravity.hpp"
#include "ajar/ft_sensor/processor.hpp"

namespace ajar::ft_sensor {
namespace {

constexpr double kPi = 3.14159265358979323846;

Eigen::Matrix3d rot(const Eigen::Vector3d& axis, double angle) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

void expect_near(const Vector6& got, const Vector6& want, double tol, const char* what) {
  for (std::size_t a = 0; a < 6; ++a) EXPECT_NEAR(got[a], want[a], tol) << what << " axis " << a;
}

TEST(FtGravity, SensorZUpReadsTheWeightAlongMinusZWithoutTorque) {
  const GripperLoad load;  // 0.9 kg, com on the z axis
  expect_near(gravity_wrench_S(load, Eigen::Matrix3d::Identity()), {0, 0, -0.9 * 9.81, 0, 0, 0},
              1e-12, "identity");
}

// R_WS = Rx(90 deg): S's y axis points up in W, so gravity in S is (0, -g, 0);
// f = (0, -8.829, 0) N, tau = c x f = (0, 0, 0.055) x (0, -8.829, 0) = (0.055 * 8.829, 0, 0).
TEST(FtGravity, SensorTiltedAboutXGivesTheHandComputedTorque) {
  const GripperLoad load;
  const double w = 0.9 * 9.81;
  expect_near(gravity_wrench_S(load, rot({1, 0, 0}, kPi / 2)), {0, -w, 0, 0.055 * w, 0, 0}, 1e-12,
              "Rx(90)");
  // Gripper pointing down (the usual grasp pose, Rx(180)): weight along +z of S, no torque.
  expect_near(gravity_wrench_S(load, rot({1, 0, 0}, kPi)), {0, 0, w, 0, 0, 0}, 1e-12, "Rx(180)");
}

TEST(FtGravity, RotateToWorldRotatesForceAndTorque) {
  // Rz(90): x_S -> y_W.
  expect_near(rotate_to_world({1, 0, 0, 0, 0.5, 0}, rot({0, 0, 1}, kPi / 2)), {0, 1, 0, -0.5, 0, 0},
              1e-12, "Rz(90)");
}

FtConfig test_config() {
  FtConfig c;
  c.load.mass_kg = 0.9;
  c.load.com_S = Eigen::Vector3d(0.0, 0.0, 0.055);
  return c;
}

// Feeds the gripper's weight at a pose for 100 samples and returns the last output.
FtOutput settle_at(FtProcessor& proc, double& t, const Eigen::Matrix3d& R_WS, const Vector6& extra) {
  proc.set_sensor_orientation(t, R_WS);
  const Vector6 weight = gravity_wrench_S(test_config().load, R_WS);
  FtOutput out;
  for (int i = 0; i < 100; ++i) {
    Vector6 raw;
    for (std::size_t a = 0; a < 6; ++a) raw[a] = weight[a] + extra[a];
    t += 1e-3;
    EXPECT_TRUE(proc.process(t, raw, out));
  }
  return out;
}

TEST(FtGravity, KnownMassAtKnownPosesGivesZeroWrenchInSensorAndWorld) {
  FtProcessor proc(test_config());
  double t = 0.0;
  const Eigen::Matrix3d poses[] = {
      Eigen::Matrix3d::Identity(), rot({1, 0, 0}, kPi / 2), rot({1, 0, 0}, kPi),
      rot({0, 1, 0}, -kPi / 3), rot({1, 2, 3}, 2.1)};
  for (const auto& R : poses) {
    const FtOutput out = settle_at(proc, t, R, Vector6{});
    EXPECT_TRUE(out.gravity_compensated);
    EXPECT_TRUE(out.world_valid);
    expect_near(out.wrench_S, Vector6{}, 1e-9, "S");
    expect_near(out.wrench_W, Vector6{}, 1e-9, "W");
  }
}

// A sensor offset tared at one pose stays removed at another: the bias is taken on the
// gravity-compensated value, so it is the sensor's own offset, independent of the pose.
TEST(FtGravity, BiasTakenAtOnePoseStaysRightAtAnother) {
  FtProcessor proc(test_config());
  double t = 0.0;
  const Vector6 offset = {1.5, -0.7, 3.0, 0.02, -0.05, 0.01};
  FtOutput out = settle_at(proc, t, rot({1, 0, 0}, kPi), offset);
  expect_near(out.wrench_S, offset, 1e-9, "before tare");
  proc.request_tare();
  out = settle_at(proc, t, rot({1, 0, 0}, kPi), offset);
  EXPECT_TRUE(out.tared);
  expect_near(out.bias_S, offset, 1e-9, "bias");
  out = settle_at(proc, t, rot({0, 1, 1}, 0.8), offset);
  expect_near(out.wrench_S, Vector6{}, 1e-9, "other pose");
}

// With the gripper pointing down (R_WS = Rx(180)), a door pulling the gripper towards +x of W with
// 10 N reads, after compensation, f_W = (10, 0, 0).
TEST(FtGravity, ExternalForceComesOutInWorldCoordinates) {
  FtProcessor proc(test_config());
  double t = 0.0;
  const Eigen::Matrix3d R_WS = rot({1, 0, 0}, kPi);
  const Eigen::Vector3d f_S = R_WS.transpose() * Eigen::Vector3d(10, 0, 0);
  const FtOutput out = settle_at(proc, t, R_WS, {f_S.x(), f_S.y(), f_S.z(), 0, 0, 0});
  expect_near(out.wrench_W, {10, 0, 0, 0, 0, 0}, 1e-9, "W");
  expect_near(out.wrench_S, {10, 0, 0, 0, 0, 0}, 1e-9, "S");  // Rx(180) keeps x
}

TEST(FtGravity, GripperPoseAndSensorMountingComposeToR_WS) {
  FtConfig c = test_config();
  c.q_GS = Eigen::Quaterniond(rot({0, 0, 1}, kPi / 2));  // S turned 90 deg about z in G
  FtProcessor proc(c);
  const Eigen::Matrix3d R_WG = rot({1, 0, 0}, kPi / 2);
  proc.set_gripper_orientation(0.0, Eigen::Quaterniond(R_WG));
  const Eigen::Matrix3d R_WS = R_WG * rot({0, 0, 1}, kPi / 2);
  const Vector6 weight = gravity_wrench_S(c.load, R_WS);
  FtOutput out;
  for (int i = 0; i < 40; ++i) proc.process(1e-3 * i, weight, out);
  expect_near(out.wrench_S, Vector6{}, 1e-9, "S");
}

}  // namespace
}  // namespace ajar::ft_sensor
