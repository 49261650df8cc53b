#pragma once
// A planar scan taken from the depth image, standing in for seed 001's laser range finder that
// scans parallel to the floor at a chosen height. Published on `camera/scan` as
// sensor_msgs/LaserScan in frame "camera_scan".
//
// Scan frame S ("camera_scan"): horizontal, directly under (or over) the camera at the scan
// height: origin (x_WC, y_WC, height_W) in W, z up (= W's z), x along the camera's viewing
// direction projected onto the floor (the image's "up" direction projected when the camera looks
// straight down), y left. X_WS = scan_frame_pose(X_WC, height_W); consumers rebuild it from the
// X_WC of camera/frame (same stamp) and the deployment's scan height, or call this function.
//
// Beams: i = 0 .. beams-1 at bearing angle_min + i * angle_increment (counter-clockwise about z,
// 0 = x_S). Every valid pixel whose world point lies within `band` of `height_W` is binned to its
// nearest beam by bearing; the beam's range [m] is the horizontal distance from S's origin, the
// median of its points (or the nearest one). A beam with no point, or whose range falls outside
// [range_min, range_max], is +Inf: out of range, never 0 m (REP 117's "no return").
#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "ajar/camera/camera_model.hpp"
#include "ajar/camera/depth_image.hpp"

namespace ajar::camera {

struct PlanarScanConfig {
  enum class Reduction { kMedian, kNearest };
  double height_W = 0.9;   // [m] height of the scan plane above the floor (z in W)
  double band = 0.01;      // [m] half thickness of the slab of points taken into the scan
  int beams = 320;         // number of beams (>= 2)
  // [rad] bearings of the first and last beam in S; both 0 = the view's horizontal extent,
  // computed from the image corners for the current X_WC.
  double angle_min = 0.0;
  double angle_max = 0.0;
  RangeLimits limits;      // depth limits of the pixels and range limits of the scan [m]
  Reduction reduction = Reduction::kMedian;  // median: robust to Kinect noise (door motion)
};

// Empty when usable, else what is wrong.
std::string validate(const PlanarScanConfig& config);

struct PlanarScan {
  Eigen::Isometry3d X_WS = Eigen::Isometry3d::Identity();
  float angle_min = 0.0f;        // [rad]
  float angle_max = 0.0f;        // [rad] bearing of the last beam
  float angle_increment = 0.0f;  // [rad]
  float range_min = 0.0f;        // [m]
  float range_max = 0.0f;        // [m]
  std::vector<float> ranges;     // [m], +Inf = no return
  std::size_t points_in_band = 0;  // pixels that fell into the slab (for diagnostics)
};

// The scan frame S for a camera at X_WC scanning at height_W (see the header comment).
Eigen::Isometry3d scan_frame_pose(const Eigen::Isometry3d& X_WC, double height_W);

class PlanarScanExtractor {
 public:
  // Throws std::invalid_argument with the reason when validate() fails for either argument.
  PlanarScanExtractor(const Intrinsics& intrinsics, const PlanarScanConfig& config);

  // Scan of `image` (depth in mm, size of the intrinsics) seen from X_WC.
  PlanarScan extract(const DepthImageView& image, const Eigen::Isometry3d& X_WC);

  const PlanarScanConfig& config() const { return config_; }

 private:
  void set_angles(const Eigen::Isometry3d& X_WS, const Eigen::Isometry3d& X_WC, PlanarScan& scan) const;

  Intrinsics k_;
  PlanarScanConfig config_;
  std::vector<std::vector<float>> beam_ranges_;  // reused between frames: no allocation per frame
};

}  // namespace ajar::camera
