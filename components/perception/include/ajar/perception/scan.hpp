#pragma once
// The planar scan of seed 001 (its horizontal laser) as 2-D points (x, y) in the world W, either
// from `camera/scan` (sensor_msgs/LaserScan: beam i at angle_min + i * angle_increment,
// counter-clockwise about z from the sensor's forward axis) or made here from the depth image.
#include <vector>

#include <Eigen/Core>

#include "ajar/perception/frame.hpp"

namespace ajar::perception {

/// Pose of a planar scanner in W: position (x, y) and yaw about z [rad].
struct ScanPose {
  double x = 0, y = 0, yaw = 0;
};

/// Beams of a LaserScan to points in W; beams outside [range_min, range_max] or not finite are
/// dropped (as LaserScan defines invalid readings).
std::vector<Eigen::Vector2d> scan_points_W(const std::vector<float>& ranges, double angle_min,
                                           double angle_increment, double range_min, double range_max,
                                           const ScanPose& pose);

/// Which point of a beam the scan keeps: the nearest (what a laser returns), or the farthest,
/// which sees the surface behind a small thing in front of it (a scan at a handle's height
/// keeps the door behind the handle, where the nearest point breaks the door's line).
enum class ScanReturn { kNearest, kFarthest };

/// A scan made from the depth image: points within `band` of height `height` [m], one per beam
/// of `beams` over the camera's horizontal field of view, about the camera's yaw.
/// `ranges_out` (optional) gets the per-beam range [m] (NaN where no point), for door motion.
std::vector<Eigen::Vector2d> scan_from_depth(const FrameView& frame, double height, double band, int beams,
                                             std::vector<float>* ranges_out = nullptr,
                                             ScanReturn keep = ScanReturn::kNearest);

/// The planar pose of the camera (position, yaw of its optical axis) for scans made from it.
ScanPose camera_scan_pose(const FrameView& frame);

}  // namespace ajar::perception
