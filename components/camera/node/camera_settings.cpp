#include "camera_settings.hpp"

#include <cmath>

#include "ajar/runtime/config.hpp"
#include "config/robot.pb.h"

namespace ajar::camera {

namespace {
using runtime::ConfigError;

// Proto3 leaves unset numbers at 0: 0 means "the default".
double or_default(double value, double fallback) { return value != 0.0 ? value : fallback; }
}  // namespace

CameraSettings settings_from_parameters(const config::CameraParameters& p) {
  CameraSettings s;
  s.intrinsics.fx = or_default(p.fx(), s.intrinsics.fx);
  s.intrinsics.fy = or_default(p.fy(), s.intrinsics.fy);
  s.intrinsics.cx = or_default(p.cx(), s.intrinsics.cx);
  s.intrinsics.cy = or_default(p.cy(), s.intrinsics.cy);
  if (std::string e = validate(s.intrinsics); !e.empty()) {
    throw ConfigError("camera parameters fx, fy, cx, cy: " + e + " (leave them out for the Kinect v1 defaults)");
  }
  s.points_rate_hz = or_default(p.points_rate_hz(), 5.0);
  if (!(s.points_rate_hz > 0.0) || !std::isfinite(s.points_rate_hz)) {
    throw ConfigError("camera parameter points_rate_hz = " + std::to_string(p.points_rate_hz()) +
                      " Hz must be positive (default 5)");
  }
  s.scan.height_W = or_default(p.scan_height(), 0.9);
  s.scan.band = or_default(p.scan_band(), 0.01);
  s.scan.beams = p.scan_beams() != 0 ? static_cast<int>(p.scan_beams()) : 320;
  s.scan.angle_min = p.scan_angle_min();
  s.scan.angle_max = p.scan_angle_max();
  s.scan.limits.min_m = or_default(p.min_range(), 0.4);
  s.scan.limits.max_m = or_default(p.max_range(), 4.0);
  s.scan.reduction = p.scan_reduction() == config::CameraParameters::SCAN_NEAREST
                         ? PlanarScanConfig::Reduction::kNearest
                         : PlanarScanConfig::Reduction::kMedian;
  if (std::string e = validate(s.scan); !e.empty()) {
    throw ConfigError("camera parameters (scan_height, scan_band, scan_beams, scan_angle_min/max, "
                      "min_range, max_range): " + e);
  }
  if (p.x_wc_size() != 0) {
    try {
      s.fixed_X_WC = pose_from_xyz_quaternion({p.x_wc().begin(), p.x_wc().end()}, "camera parameter X_WC");
    } catch (const std::invalid_argument& e) {
      throw ConfigError(e.what());
    }
  }
  return s;
}

Eigen::Isometry3d load_camera_mount(const std::string& robot_path) {
  config::RobotModel model;
  runtime::load_text_proto(robot_path, model);
  if (model.camera_xyz_size() != 3 || model.camera_rpy_size() != 3) {
    throw ConfigError(robot_path + ": camera_xyz and camera_rpy need 3 values each (got " +
                      std::to_string(model.camera_xyz_size()) + " and " +
                      std::to_string(model.camera_rpy_size()) + "); they place the Kinect optical frame in the base frame");
  }
  return pose_from_xyz_rpy({model.camera_xyz(0), model.camera_xyz(1), model.camera_xyz(2)},
                           {model.camera_rpy(0), model.camera_rpy(1), model.camera_rpy(2)});
}

}  // namespace ajar::camera
