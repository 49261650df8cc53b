#pragma once
// Filling the camera's wire samples from the core's results. No DDS here beyond the generated
// types, so unit tests check the layouts without a participant.
//
//   camera/frame   ajar::msg::CameraFrame: depth_mm [mm] (0 = invalid) + rgb8, intrinsics [px],
//                  X_WC (optical frame C in world W), X_WS (scan frame), stamp = the device
//                  frame's exposure time
//   camera/points  sensor_msgs::msg::PointCloud2: organised 640 x 480, fields x y z rgb
//                  (FLOAT32 at 0 4 8 12, point_step 16), NaN = invalid, frame "camera_optical"
//   camera/scan    sensor_msgs::msg::LaserScan in frame "camera_scan" (see planar_scan.hpp),
//                  +Inf = no return
#include <stdexcept>

#include <Eigen/Geometry>

#include "ajar/CameraFrame.h"
#include "ajar/camera/camera_model.hpp"
#include "ajar/camera/depth_conversion.hpp"
#include "ajar/camera/depth_image.hpp"
#include "ajar/camera/planar_scan.hpp"
#include "builtin_interfaces/Time.h"
#include "device/KinectFrame.h"
#include "geometry_msgs/Pose.h"
#include "sensor_msgs/LaserScan.h"
#include "sensor_msgs/PointCloud2.h"

namespace ajar::camera {

inline constexpr const char* kOpticalFrameId = "camera_optical";
inline constexpr const char* kScanFrameId = "camera_scan";

// A device frame whose depth_encoding is neither DEPTH_MILLIMETRES nor DEPTH_RAW11.
class BadFrame : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

geometry_msgs::msg::Pose to_pose_msg(const Eigen::Isometry3d& X);
Eigen::Isometry3d from_pose_msg(const geometry_msgs::msg::Pose& pose);

// Fills `out` (typically a loaned sample) from the device frame: depth converted to mm, rgb copied,
// intrinsics, X_WC and X_WS (the scan frame at scan_height_W) set. Throws BadFrame on an unknown
// depth encoding (out is then unspecified).
void fill_camera_frame(const device::msg::KinectFrame& in, const Raw11ToMillimetres& raw_to_mm,
                       const Intrinsics& k, const Eigen::Isometry3d& X_WC, double scan_height_W,
                       ajar::msg::CameraFrame& out);

// The depth + rgb of a CameraFrame as the core's view.
DepthImageView view_of(const ajar::msg::CameraFrame& frame);

// Organised XYZRGB cloud of `image` in "camera_optical"; reuses out.data()'s capacity.
void fill_point_cloud(const DepthImageView& image, const builtin_interfaces::msg::Time& stamp,
                      const Intrinsics& k, const RangeLimits& limits, sensor_msgs::msg::PointCloud2& out);

void fill_laser_scan(const PlanarScan& scan, const builtin_interfaces::msg::Time& stamp,
                     double frame_period_s, sensor_msgs::msg::LaserScan& out);

}  // namespace ajar::camera
