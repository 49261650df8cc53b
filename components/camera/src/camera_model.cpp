#include "ajar/camera/camera_model.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace ajar::camera {

std::string validate(const Intrinsics& k) {
  std::ostringstream error;
  if (!(k.fx > 0.0) || !(k.fy > 0.0) || !std::isfinite(k.fx) || !std::isfinite(k.fy)) {
    error << "focal lengths fx = " << k.fx << ", fy = " << k.fy << " px must be positive and finite";
  } else if (!std::isfinite(k.cx) || !std::isfinite(k.cy)) {
    error << "principal point cx = " << k.cx << ", cy = " << k.cy << " px must be finite";
  } else if (k.width <= 0 || k.height <= 0) {
    error << "image size " << k.width << " x " << k.height << " px must be positive";
  }
  return error.str();
}

Eigen::Matrix3d rotation_from_rpy(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Isometry3d pose_from_xyz_rpy(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = rotation_from_rpy(rpy.x(), rpy.y(), rpy.z());
  X.translation() = xyz;
  return X;
}

Eigen::Isometry3d planar_base_pose(double x, double y, double yaw) {
  return pose_from_xyz_rpy({x, y, 0.0}, {0.0, 0.0, yaw});
}

Eigen::Isometry3d pose_from_xyz_quaternion(const std::vector<double>& v, const std::string& what) {
  if (v.size() != 7) {
    throw std::invalid_argument(what + ": expected 7 values (x y z qx qy qz qw), got " +
                                std::to_string(v.size()));
  }
  for (double value : v) {
    if (!std::isfinite(value)) throw std::invalid_argument(what + ": values must be finite");
  }
  Eigen::Quaterniond q(v[6], v[3], v[4], v[5]);  // Eigen takes w first
  if (q.norm() < 1e-9) {
    throw std::invalid_argument(what + ": quaternion (qx qy qz qw) has zero norm; use 0 0 0 1 for none");
  }
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = q.normalized().toRotationMatrix();
  X.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
  return X;
}

}  // namespace ajar::camera
