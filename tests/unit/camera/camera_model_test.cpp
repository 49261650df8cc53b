// Camera pose composition X_WC = X_WB * X_BC with KDL/URDF rpy, and the X_WC parameter layout.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "ajar/camera/camera_model.hpp"

namespace ajar::camera {
namespace {

constexpr double kPi = 3.14159265358979323846;

void expect_vector(const Eigen::Vector3d& actual, const Eigen::Vector3d& expected, double tol) {
  EXPECT_NEAR(actual.x(), expected.x(), tol);
  EXPECT_NEAR(actual.y(), expected.y(), tol);
  EXPECT_NEAR(actual.z(), expected.z(), tol);
}

// deployments/robots/iiwa14.pbtxt: camera_xyz [0.05, 0, 1.45], camera_rpy [-2.0944, 0, -1.5708].
Eigen::Isometry3d robot_X_BC() { return pose_from_xyz_rpy({0.05, 0.0, 1.45}, {-2.0944, 0.0, -1.5708}); }

TEST(CameraModel, RpyIsRzRyRx) {
  // A pure pitch of +90 deg takes x to -z; a following yaw of +90 deg takes y to -x.
  const Eigen::Matrix3d R = rotation_from_rpy(0.0, kPi / 2, kPi / 2);
  expect_vector(R * Eigen::Vector3d::UnitX(), {0, 0, -1}, 1e-12);
  expect_vector(R * Eigen::Vector3d::UnitY(), {-1, 0, 0}, 1e-12);
  // Roll first (about the fixed x), then yaw: Rx(90) takes y to z, which Rz leaves alone.
  const Eigen::Matrix3d R2 = rotation_from_rpy(kPi / 2, 0.0, kPi / 2);
  expect_vector(R2 * Eigen::Vector3d::UnitY(), {0, 0, 1}, 1e-12);
}

TEST(CameraModel, RobotModelCameraLooksForwardThirtyDegreesDown) {
  // Hand-computed: Rx(-120 deg) then Rz(-90 deg). Optical x (right) = -y_B, optical z (forward)
  // = (cos 30, 0, -sin 30), optical y (down) = (-sin 30, 0, -cos 30).
  const Eigen::Isometry3d X_WC = robot_X_BC();
  expect_vector(X_WC.linear().col(0), {0, -1, 0}, 1e-4);
  expect_vector(X_WC.linear().col(1), {-0.5, 0, -0.866025}, 1e-4);
  expect_vector(X_WC.linear().col(2), {0.866025, 0, -0.5}, 1e-4);
  expect_vector(X_WC.translation(), {0.05, 0, 1.45}, 1e-12);
}

TEST(CameraModel, BaseOdometryMovesTheCamera) {
  // Base at (1, 2) heading +90 deg: the camera 5 cm ahead of the base is at (1, 2.05), looking +y.
  const Eigen::Isometry3d X_WC = planar_base_pose(1.0, 2.0, kPi / 2) * robot_X_BC();
  expect_vector(X_WC.translation(), {1.0, 2.05, 1.45}, 1e-9);
  expect_vector(X_WC.linear().col(2), {0, 0.866025, -0.5}, 1e-4);
  expect_vector(X_WC.linear().col(0), {1, 0, 0}, 1e-4);
}

TEST(CameraModel, PoseFromXyzQuaternion) {
  const double s = std::sqrt(0.5);
  const Eigen::Isometry3d X = pose_from_xyz_quaternion({1, 2, 3, 0, 0, s, s}, "X_WC");
  expect_vector(X.translation(), {1, 2, 3}, 1e-12);
  expect_vector(X.linear() * Eigen::Vector3d::UnitX(), {0, 1, 0}, 1e-12);
  // Not normalised on input: normalised, the same rotation.
  const Eigen::Isometry3d Y = pose_from_xyz_quaternion({1, 2, 3, 0, 0, 2, 2}, "X_WC");
  EXPECT_TRUE(Y.isApprox(X, 1e-12));
}

TEST(CameraModel, BadPoseParametersAreReported) {
  try {
    pose_from_xyz_quaternion({1, 2, 3, 0, 0, 0}, "camera.X_WC");
    FAIL() << "6 values accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("camera.X_WC: expected 7 values"), std::string::npos) << e.what();
  }
  EXPECT_THROW(pose_from_xyz_quaternion({0, 0, 0, 0, 0, 0, 0}, "X_WC"), std::invalid_argument);
  EXPECT_THROW(pose_from_xyz_quaternion({0, 0, NAN, 0, 0, 0, 1}, "X_WC"), std::invalid_argument);
}

TEST(CameraModel, IntrinsicsValidation) {
  EXPECT_EQ(validate(Intrinsics{}), "");
  Intrinsics k;
  k.fx = 0.0;
  EXPECT_NE(validate(k).find("focal"), std::string::npos);
  k = Intrinsics{};
  k.cy = NAN;
  EXPECT_NE(validate(k).find("principal"), std::string::npos);
}

}  // namespace
}  // namespace ajar::camera
