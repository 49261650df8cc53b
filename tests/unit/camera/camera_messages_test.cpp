// The camera node's wire samples and parameters, without a participant: KinectFrame -> CameraFrame
// (raw11 converted, invalid kept 0), PointCloud2 layout, LaserScan, CameraParameters defaults and
// errors, the robot model's camera mount.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <memory>

#include "ajar/runtime/config.hpp"
#include "camera_messages.hpp"
#include "camera_settings.hpp"

namespace ajar::camera {
namespace {

std::string source_dir() {
  const char* d = std::getenv("AJAR_SOURCE_DIR");
  return d ? d : ".";
}

std::unique_ptr<device::msg::KinectFrame> raw_frame() {
  auto f = std::make_unique<device::msg::KinectFrame>();
  f->depth_encoding(device::msg::KinectFrame_Constants::DEPTH_RAW11);
  f->sequence_number(42);
  f->stamp().sec(7);
  f->stamp().nanosec(500);
  std::fill(f->depth().begin(), f->depth().end(), 600);  // 672 mm
  f->depth()[5] = 2047;                                  // no return
  for (std::size_t i = 0; i < f->rgb().size(); ++i) f->rgb()[i] = static_cast<std::uint8_t>(i % 251);
  return f;
}

TEST(CameraMessages, KinectRawFrameBecomesCameraFrameInMillimetres) {
  const auto in = raw_frame();
  auto out = std::make_unique<ajar::msg::CameraFrame>();
  const Eigen::Isometry3d X_WC = pose_from_xyz_rpy({0.05, 0, 1.45}, {-2.0944, 0, -1.5708});
  fill_camera_frame(*in, Raw11ToMillimetres{}, Intrinsics{}, X_WC, 0.9, *out);
  EXPECT_EQ(out->depth_mm()[0], 672);
  EXPECT_EQ(out->depth_mm()[5], kDepthInvalidMm);
  EXPECT_EQ(std::memcmp(out->rgb().data(), in->rgb().data(), out->rgb().size()), 0);
  EXPECT_EQ(out->sequence_number(), 42u);
  EXPECT_EQ(out->stamp().sec(), 7);
  EXPECT_EQ(out->stamp().nanosec(), 500u);
  EXPECT_EQ(out->width(), 640u);
  EXPECT_EQ(out->height(), 480u);
  EXPECT_DOUBLE_EQ(out->fx(), 594.2);
  EXPECT_DOUBLE_EQ(out->cy(), 239.5);
  EXPECT_TRUE(from_pose_msg(out->X_WC()).isApprox(X_WC, 1e-9));
  const Eigen::Isometry3d X_WS = from_pose_msg(out->X_WS());
  EXPECT_TRUE(X_WS.translation().isApprox(Eigen::Vector3d(0.05, 0, 0.9), 1e-9));
  EXPECT_TRUE(X_WS.linear().isApprox(Eigen::Matrix3d::Identity(), 1e-4));
}

TEST(CameraMessages, MillimetreFramesPassThroughAndUnknownEncodingsAreRejected) {
  auto in = raw_frame();
  in->depth_encoding(device::msg::KinectFrame_Constants::DEPTH_MILLIMETRES);
  auto out = std::make_unique<ajar::msg::CameraFrame>();
  fill_camera_frame(*in, Raw11ToMillimetres{}, Intrinsics{}, Eigen::Isometry3d::Identity(), 0.9, *out);
  EXPECT_EQ(out->depth_mm()[0], 600);
  in->depth_encoding(7);
  try {
    fill_camera_frame(*in, Raw11ToMillimetres{}, Intrinsics{}, Eigen::Isometry3d::Identity(), 0.9, *out);
    FAIL() << "encoding 7 accepted";
  } catch (const BadFrame& e) {
    EXPECT_NE(std::string(e.what()).find("depth_encoding 7"), std::string::npos) << e.what();
  }
}

TEST(CameraMessages, PointCloudLayoutIsOrganisedXyzRgbFloat32) {
  std::vector<std::uint16_t> depth(640 * 480, 1000);
  depth[0] = kDepthInvalidMm;
  builtin_interfaces::msg::Time stamp;
  stamp.sec(3);
  sensor_msgs::msg::PointCloud2 cloud;
  fill_point_cloud({depth.data(), nullptr, 640, 480}, stamp, Intrinsics{}, RangeLimits{}, cloud);
  EXPECT_EQ(cloud.header().frame_id(), "camera_optical");
  EXPECT_EQ(cloud.header().stamp().sec(), 3);
  EXPECT_EQ(cloud.height(), 480u);
  EXPECT_EQ(cloud.width(), 640u);
  EXPECT_EQ(cloud.point_step(), 16u);
  EXPECT_EQ(cloud.row_step(), 640u * 16u);
  EXPECT_EQ(cloud.data().size(), 640u * 480u * 16u);
  EXPECT_FALSE(cloud.is_dense());
  EXPECT_FALSE(cloud.is_bigendian());
  ASSERT_EQ(cloud.fields().size(), 4u);
  const char* names[] = {"x", "y", "z", "rgb"};
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(cloud.fields()[i].name(), names[i]);
    EXPECT_EQ(cloud.fields()[i].offset(), 4u * i);
    EXPECT_EQ(cloud.fields()[i].datatype(), sensor_msgs::msg::PointField_Constants::FLOAT32);
    EXPECT_EQ(cloud.fields()[i].count(), 1u);
  }
  float z0, z1;
  std::memcpy(&z0, cloud.data().data() + 8, 4);
  std::memcpy(&z1, cloud.data().data() + 16 + 8, 4);
  EXPECT_TRUE(std::isnan(z0));
  EXPECT_FLOAT_EQ(z1, 1.0f);
  // Filling again (the node reuses the message) keeps the layout.
  fill_point_cloud({depth.data(), nullptr, 640, 480}, stamp, Intrinsics{}, RangeLimits{}, cloud);
  EXPECT_EQ(cloud.fields().size(), 4u);
}

TEST(CameraMessages, LaserScanCarriesTheScanAndItsFrame) {
  PlanarScan scan;
  scan.angle_min = -0.5f;
  scan.angle_max = 0.5f;
  scan.angle_increment = 0.5f;
  scan.range_min = 0.4f;
  scan.range_max = 4.0f;
  scan.ranges = {1.0f, std::numeric_limits<float>::infinity(), 2.0f};
  builtin_interfaces::msg::Time stamp;
  stamp.nanosec(9);
  sensor_msgs::msg::LaserScan msg;
  fill_laser_scan(scan, stamp, 1.0 / 30.0, msg);
  EXPECT_EQ(msg.header().frame_id(), "camera_scan");
  EXPECT_EQ(msg.header().stamp().nanosec(), 9u);
  EXPECT_FLOAT_EQ(msg.angle_increment(), 0.5f);
  EXPECT_FLOAT_EQ(msg.range_min(), 0.4f);
  EXPECT_FLOAT_EQ(msg.scan_time(), 1.0f / 30.0f);
  ASSERT_EQ(msg.ranges().size(), 3u);
  EXPECT_TRUE(std::isinf(msg.ranges()[1]));
}

TEST(CameraSettings, DefaultsAreTheKinectAndSeedNumbers) {
  const CameraSettings s = settings_from_parameters(config::CameraParameters{});
  EXPECT_DOUBLE_EQ(s.intrinsics.fx, 594.2);
  EXPECT_DOUBLE_EQ(s.intrinsics.cx, 319.5);
  EXPECT_DOUBLE_EQ(s.points_rate_hz, 5.0);
  EXPECT_DOUBLE_EQ(s.scan.height_W, 0.9);
  EXPECT_DOUBLE_EQ(s.scan.band, 0.01);
  EXPECT_EQ(s.scan.beams, 320);
  EXPECT_DOUBLE_EQ(s.scan.limits.min_m, 0.4);
  EXPECT_DOUBLE_EQ(s.scan.limits.max_m, 4.0);
  EXPECT_EQ(s.scan.reduction, PlanarScanConfig::Reduction::kMedian);
  EXPECT_FALSE(s.fixed_X_WC.has_value());
}

TEST(CameraSettings, GivenValuesAndFixedPose) {
  config::CameraParameters p;
  p.set_fx(525);
  p.set_scan_height(1.0);
  p.set_scan_reduction(config::CameraParameters::SCAN_NEAREST);
  for (double v : {1.0, 2.0, 3.0, 0.0, 0.0, 0.0, 1.0}) p.add_x_wc(v);
  const CameraSettings s = settings_from_parameters(p);
  EXPECT_DOUBLE_EQ(s.intrinsics.fx, 525);
  EXPECT_DOUBLE_EQ(s.intrinsics.fy, 594.2);
  EXPECT_DOUBLE_EQ(s.scan.height_W, 1.0);
  EXPECT_EQ(s.scan.reduction, PlanarScanConfig::Reduction::kNearest);
  ASSERT_TRUE(s.fixed_X_WC.has_value());
  EXPECT_TRUE(s.fixed_X_WC->translation().isApprox(Eigen::Vector3d(1, 2, 3)));
}

TEST(CameraSettings, BadValuesNameTheParameter) {
  auto error_of = [](const config::CameraParameters& p) -> std::string {
    try {
      settings_from_parameters(p);
    } catch (const runtime::ConfigError& e) {
      return e.what();
    }
    return "";
  };
  config::CameraParameters p;
  p.set_fx(-1);
  EXPECT_NE(error_of(p).find("fx"), std::string::npos) << error_of(p);
  p = {};
  p.set_points_rate_hz(-5);
  EXPECT_NE(error_of(p).find("points_rate_hz"), std::string::npos);
  p = {};
  p.set_min_range(5.0);  // above the 4 m default maximum
  EXPECT_NE(error_of(p).find("range"), std::string::npos) << error_of(p);
  p = {};
  p.add_x_wc(1.0);
  EXPECT_NE(error_of(p).find("X_WC"), std::string::npos) << error_of(p);
}

TEST(CameraSettings, RobotModelGivesTheCameraMount) {
  const Eigen::Isometry3d X_BC = load_camera_mount(source_dir() + "/deployments/robots/iiwa14.pbtxt");
  EXPECT_TRUE(X_BC.translation().isApprox(Eigen::Vector3d(0.05, 0, 1.45), 1e-12));
  EXPECT_TRUE(X_BC.linear().col(2).isApprox(Eigen::Vector3d(0.866025, 0, -0.5), 1e-4));
  try {
    load_camera_mount(source_dir() + "/no/such/robot.pbtxt");
    FAIL() << "missing robot file accepted";
  } catch (const runtime::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("no/such/robot.pbtxt"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ajar::camera
