#include "camera_messages.hpp"

#include <cstring>
#include <string>

#include "ajar/camera/point_cloud.hpp"
#include "sensor_msgs/PointField.h"

namespace ajar::camera {

namespace {
constexpr std::size_t kPixels = 640 * 480;
static_assert(sizeof(device::msg::KinectFrame{}.depth()) == kPixels * sizeof(std::uint16_t));
static_assert(sizeof(ajar::msg::CameraFrame{}.depth_mm()) == kPixels * sizeof(std::uint16_t));
static_assert(sizeof(ajar::msg::CameraFrame{}.rgb()) == kPixels * 3);
}  // namespace

geometry_msgs::msg::Pose to_pose_msg(const Eigen::Isometry3d& X) {
  geometry_msgs::msg::Pose pose;
  pose.position().x(X.translation().x());
  pose.position().y(X.translation().y());
  pose.position().z(X.translation().z());
  const Eigen::Quaterniond q(X.linear());
  pose.orientation().x(q.x());
  pose.orientation().y(q.y());
  pose.orientation().z(q.z());
  pose.orientation().w(q.w());
  return pose;
}

Eigen::Isometry3d from_pose_msg(const geometry_msgs::msg::Pose& pose) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  const auto& o = pose.orientation();
  X.linear() = Eigen::Quaterniond(o.w(), o.x(), o.y(), o.z()).normalized().toRotationMatrix();
  X.translation() = Eigen::Vector3d(pose.position().x(), pose.position().y(), pose.position().z());
  return X;
}

void fill_camera_frame(const device::msg::KinectFrame& in, const Raw11ToMillimetres& raw_to_mm,
                       const Intrinsics& k, const Eigen::Isometry3d& X_WC, double scan_height_W,
                       ajar::msg::CameraFrame& out) {
  namespace constants = device::msg::KinectFrame_Constants;
  if (in.depth_encoding() == constants::DEPTH_RAW11) {
    raw_to_mm.convert(in.depth().data(), out.depth_mm().data(), kPixels);
  } else if (in.depth_encoding() == constants::DEPTH_MILLIMETRES) {
    std::memcpy(out.depth_mm().data(), in.depth().data(), sizeof(out.depth_mm()));
  } else {
    throw BadFrame("hw/kinect/frame #" + std::to_string(in.sequence_number()) + ": depth_encoding " +
                   std::to_string(in.depth_encoding()) + " is neither DEPTH_MILLIMETRES (0) nor DEPTH_RAW11 (1)");
  }
  std::memcpy(out.rgb().data(), in.rgb().data(), sizeof(out.rgb()));
  out.stamp(in.stamp());
  out.sequence_number(in.sequence_number());
  out.width(static_cast<std::uint32_t>(k.width));
  out.height(static_cast<std::uint32_t>(k.height));
  out.fx(k.fx);
  out.fy(k.fy);
  out.cx(k.cx);
  out.cy(k.cy);
  out.X_WC(to_pose_msg(X_WC));
  out.X_WS(to_pose_msg(scan_frame_pose(X_WC, scan_height_W)));
}

DepthImageView view_of(const ajar::msg::CameraFrame& frame) {
  return {frame.depth_mm().data(), frame.rgb().data(), static_cast<int>(frame.width()),
          static_cast<int>(frame.height())};
}

void fill_point_cloud(const DepthImageView& image, const builtin_interfaces::msg::Time& stamp,
                      const Intrinsics& k, const RangeLimits& limits, sensor_msgs::msg::PointCloud2& out) {
  out.header().stamp(stamp);
  out.header().frame_id(kOpticalFrameId);
  out.height(static_cast<std::uint32_t>(k.height));
  out.width(static_cast<std::uint32_t>(k.width));
  if (out.fields().size() != 4) {
    out.fields().clear();
    for (auto [name, offset] : {std::pair{"x", kOffsetX}, {"y", kOffsetY}, {"z", kOffsetZ}, {"rgb", kOffsetRgb}}) {
      sensor_msgs::msg::PointField field;
      field.name(name);
      field.offset(offset);
      field.datatype(sensor_msgs::msg::PointField_Constants::FLOAT32);
      field.count(1);
      out.fields().push_back(field);
    }
  }
  out.is_bigendian(false);
  out.point_step(kPointStep);
  out.row_step(kPointStep * static_cast<std::uint32_t>(k.width));
  out.data().resize(organised_cloud_bytes(k));
  fill_organised_xyzrgb(image, k, limits, out.data().data());
  out.is_dense(false);  // organised: invalid pixels are NaN points
}

void fill_laser_scan(const PlanarScan& scan, const builtin_interfaces::msg::Time& stamp,
                     double frame_period_s, sensor_msgs::msg::LaserScan& out) {
  out.header().stamp(stamp);
  out.header().frame_id(kScanFrameId);
  out.angle_min(scan.angle_min);
  out.angle_max(scan.angle_max);
  out.angle_increment(scan.angle_increment);
  out.time_increment(0.0f);  // every beam comes from the same exposure
  out.scan_time(static_cast<float>(frame_period_s));
  out.range_min(scan.range_min);
  out.range_max(scan.range_max);
  out.ranges(scan.ranges);
  out.intensities().clear();
}

}  // namespace ajar::camera
