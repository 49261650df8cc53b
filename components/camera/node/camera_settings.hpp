#pragma once
// The camera component's parameters (ajar.config.CameraParameters, idl/config/camera.proto) with
// their defaults applied and checked. Errors throw ajar::runtime::ConfigError naming the field and
// what to write instead, so a bad deployment stops at start with exit code 2.
#include <optional>
#include <string>

#include <Eigen/Geometry>

#include "ajar/camera/camera_model.hpp"
#include "ajar/camera/planar_scan.hpp"
#include "config/camera.pb.h"

namespace ajar::camera {

struct CameraSettings {
  Intrinsics intrinsics;
  PlanarScanConfig scan;             // scan.limits are also the depth limits of the cloud
  double points_rate_hz = 5.0;       // camera/points rate [Hz]
  std::optional<Eigen::Isometry3d> fixed_X_WC;  // CameraParameters.X_WC: no robot, no odometry
};

// Defaults applied, values checked; the robot path (CameraParameters.robot) is left for the node to
// resolve against the deployment file.
CameraSettings settings_from_parameters(const config::CameraParameters& p);

// X_BC from the robot model file (ajar.config.RobotModel, protobuf text): camera_xyz, camera_rpy.
Eigen::Isometry3d load_camera_mount(const std::string& robot_path);

}  // namespace ajar::camera
