#pragma once
// Pinhole model and poses of the Kinect v1 camera.
//
// Frames (Drake notation):
//   W  world: the robot base frame at start, on the floor, x forward, y left, z up.
//   B  robot base (floor level); X_WB from base odometry (x, y, yaw), identity without a base.
//   C  camera optical frame: x right, y down, z forward (along the optical axis).
//   X_WC = X_WB * X_BC, X_BC from the robot model's camera_xyz / camera_rpy.
// Rotations from roll-pitch-yaw follow KDL/URDF: R = Rz(yaw) * Ry(pitch) * Rx(roll).
// Pixel (u, v) = (column, row); a pixel centre at depth z [m] is at
//   p_C = ((u - cx) z / fx, (v - cy) z / fy, z).
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace ajar::camera {

struct Intrinsics {
  double fx = 594.2;  // [px] Kinect v1 depth camera (FACTS.md, approximate)
  double fy = 594.2;  // [px]
  double cx = 319.5;  // [px] image centre of 640 x 480
  double cy = 239.5;  // [px]
  int width = 640;    // [px]
  int height = 480;   // [px]
};

// Empty when usable, else what is wrong (for an error message naming the parameter).
std::string validate(const Intrinsics& intrinsics);

// Ray through pixel (u, v) scaled so that its optical-axis component is 1: p_C = z * ray.
inline Eigen::Vector3d pixel_ray(const Intrinsics& k, double u, double v) {
  return {(u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0};
}

// R = Rz(yaw) Ry(pitch) Rx(roll), KDL/URDF fixed-axis convention.
Eigen::Matrix3d rotation_from_rpy(double roll, double pitch, double yaw);
Eigen::Isometry3d pose_from_xyz_rpy(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy);

// X_WB of a planar base at (x, y) [m] with heading yaw [rad], on the floor (z = 0).
Eigen::Isometry3d planar_base_pose(double x, double y, double yaw);

// Pose from x y z qx qy qz qw (the layout of CameraParameters.X_WC). The quaternion is
// normalised. Throws std::invalid_argument naming `what` when there are not 7 finite values or the
// quaternion has zero norm.
Eigen::Isometry3d pose_from_xyz_quaternion(const std::vector<double>& values, const std::string& what);

}  // namespace ajar::camera
