// Camera driver end to end, in a separate process: a KinectFrame (11-bit raw, robot camera looking
// at a wall 1.5 m ahead) published on hw/kinect/frame comes out as camera/frame (mm, intrinsics,
// X_WC from the robot model), camera/points (organised, NaN where invalid) and camera/scan (the
// wall at the scan height), with the QoS of tests/integration/data/camera_bus.pbtxt (domain overridden).
// Base odometry on hw/arm/state moves X_WC; a frame with a bad encoding is dropped, not fatal.
// One domain per case (tests/support/domains.hpp: kCameraPipeline*).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstring>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include "ajar/CameraFramePubSubTypes.h"
#include "ajar/camera/camera_model.hpp"
#include "ajar/camera/depth_conversion.hpp"
#include "ajar/runtime/config.hpp"
#include "ajar/runtime/participant.hpp"
#include "../support/domains.hpp"
#include "camera_process.hpp"
#include "device/ArmStatePubSubTypes.h"
#include "device/KinectFramePubSubTypes.h"
#include "sensor_msgs/LaserScanPubSubTypes.h"
#include "sensor_msgs/PointCloud2PubSubTypes.h"

namespace ajar::camera {
namespace {

using namespace std::chrono_literals;
using camera_test::BackgroundProcess;

constexpr int kWidth = 640, kHeight = 480;
constexpr double kWallX = 1.5;  // [m] wall plane x_W = 1.5

// The robot model's camera (deployments/robots/iiwa14.pbtxt), base at the origin.
Eigen::Isometry3d robot_camera() { return pose_from_xyz_rpy({0.05, 0.0, 1.45}, {-2.0944, 0.0, -1.5708}); }

std::uint16_t raw11_of_depth(double z) {  // inverse of the Kinect model, rounded to a count
  return static_cast<std::uint16_t>(std::lround((1.0 / z - 3.3309) / -0.00307));
}

// Wall x_W = 1.5 seen by the robot camera, as 11-bit counts; a 10 x 10 block at (100..109,
// 300..309) has no return (2047).
void render(device::msg::KinectFrame& f, std::uint32_t sequence) {
  const Intrinsics k;
  const Eigen::Isometry3d X_WC = robot_camera();
  f.depth_encoding(device::msg::KinectFrame_Constants::DEPTH_RAW11);
  f.sequence_number(sequence);
  const std::int64_t ns = 1'000'000'000LL + sequence * 33'333'333LL;
  f.stamp().sec(static_cast<std::int32_t>(ns / 1'000'000'000));
  f.stamp().nanosec(static_cast<std::uint32_t>(ns % 1'000'000'000));
  for (int v = 0; v < kHeight; ++v) {
    for (int u = 0; u < kWidth; ++u) {
      const Eigen::Vector3d r_W = X_WC.linear() * pixel_ray(k, u, v);
      const double z = (kWallX - X_WC.translation().x()) / r_W.x();
      const bool hole = u >= 100 && u < 110 && v >= 300 && v < 310;
      f.depth()[v * kWidth + u] = hole ? kRaw11Invalid : raw11_of_depth(z);
      std::uint8_t* c = f.rgb().data() + 3 * (v * kWidth + u);
      c[0] = 200;
      c[1] = static_cast<std::uint8_t>(u % 256);
      c[2] = static_cast<std::uint8_t>(v % 256);
    }
  }
}

// What the test saw, filled on DDS listener threads.
struct Received {
  std::mutex mutex;
  std::condition_variable cv;
  std::unique_ptr<ajar::msg::CameraFrame> frame;
  std::optional<sensor_msgs::msg::PointCloud2> cloud;
  std::optional<sensor_msgs::msg::LaserScan> scan;
  int frames = 0;
  std::vector<std::int64_t> stamps_ns;  // of every camera/frame, in arrival order
};

class CameraPipeline : public ::testing::Test {
 protected:
  // Each test its own domain (the deployment's overridden), so they run in parallel. Claims it
  // first (call as ASSERT_NO_FATAL_FAILURE(start(...))).
  void start(int domain) {
    claim_ = std::make_unique<ajar::test::domain::Claim>(domain);
    ASSERT_TRUE(claim_->ok()) << claim_->error();
    deployment_ = camera_test::source_dir() + "/tests/integration/data/camera_bus.pbtxt";
    const auto d = runtime::load_deployment(deployment_);
    runtime::ParticipantOptions options;
    options.domain_id = static_cast<std::uint32_t>(domain);
    options.qos_file = runtime::resolve_relative_to(deployment_, d.qos_file());
    options.name = "camera_pipeline_test";
    participant_ = std::make_unique<runtime::Participant>(options);
    kinect_writer_ = participant_->make_writer<device::msg::KinectFramePubSubType>("hw/kinect/frame", "camera_frame");
    arm_writer_ = participant_->make_writer<device::msg::ArmStatePubSubType>("hw/arm/state", "control");
    frame_reader_ = participant_->make_reader<ajar::msg::CameraFramePubSubType>(
        "camera/frame", "camera_frame", [this](const ajar::msg::CameraFrame& f) {
          std::lock_guard<std::mutex> lock(rx_.mutex);
          if (!rx_.frame) rx_.frame = std::make_unique<ajar::msg::CameraFrame>();
          *rx_.frame = f;
          ++rx_.frames;
          rx_.stamps_ns.push_back(std::int64_t{f.stamp().sec()} * 1'000'000'000 + f.stamp().nanosec());
          rx_.cv.notify_all();
        });
    points_reader_ = participant_->make_reader<sensor_msgs::msg::PointCloud2PubSubType>(
        "camera/points", "state", [this](const sensor_msgs::msg::PointCloud2& c) {
          std::lock_guard<std::mutex> lock(rx_.mutex);
          rx_.cloud = c;
          rx_.cv.notify_all();
        });
    scan_reader_ = participant_->make_reader<sensor_msgs::msg::LaserScanPubSubType>(
        "camera/scan", "sensor", [this](const sensor_msgs::msg::LaserScan& s) {
          std::lock_guard<std::mutex> lock(rx_.mutex);
          rx_.scan = s;
          rx_.cv.notify_all();
        });
    camera_ = std::make_unique<BackgroundProcess>(
        std::vector<std::string>{camera_test::build_dir() + "/bin/ajar_camera", "--deployment", deployment_,
                                 "--component", "camera", "--domain", std::to_string(domain)},
        camera_test::build_dir() + "/camera_pipeline_test_" + std::to_string(domain) + ".log");
  }

  // Publishes frames at about 30 Hz (and calls `each` before every frame) until `done` holds
  // (checked under the lock) or the timeout.
  template <class Done>
  bool stream_until(Done done, std::chrono::seconds timeout, const std::function<void()>& each = {}) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline && camera_->running()) {
      if (each) each();
      device::msg::KinectFrame* f = kinect_writer_->loan();
      if (f == nullptr) return false;
      render(*f, sequence_++);
      kinect_writer_->publish_loan(f);
      std::unique_lock<std::mutex> lock(rx_.mutex);
      if (rx_.cv.wait_for(lock, 33ms, [&] { return done(); })) return true;
    }
    return false;
  }

  // Declaration order is destruction order reversed: the camera process goes first, then readers
  // (no callback can run after), writers, the participant, and last what the callbacks fill and
  // the domain's claim.
  std::unique_ptr<ajar::test::domain::Claim> claim_;
  Received rx_;
  std::string deployment_;
  std::unique_ptr<runtime::Participant> participant_;
  std::shared_ptr<runtime::Writer<device::msg::KinectFramePubSubType>> kinect_writer_;
  std::shared_ptr<runtime::Writer<device::msg::ArmStatePubSubType>> arm_writer_;
  std::shared_ptr<runtime::Reader<ajar::msg::CameraFramePubSubType>> frame_reader_;
  std::shared_ptr<runtime::Reader<sensor_msgs::msg::PointCloud2PubSubType>> points_reader_;
  std::shared_ptr<runtime::Reader<sensor_msgs::msg::LaserScanPubSubType>> scan_reader_;
  std::uint32_t sequence_ = 0;
  std::unique_ptr<BackgroundProcess> camera_;
};

TEST_F(CameraPipeline, KinectFrameComesOutAsFramePointsAndScan) {
  ASSERT_NO_FATAL_FAILURE(start(ajar::test::domain::kCameraPipelineFrame));
  ASSERT_TRUE(camera_->started());
  ASSERT_TRUE(kinect_writer_->wait_for_matched(1, 30s)) << camera_->log();
  ASSERT_TRUE(frame_reader_->wait_for_matched(1, 30s)) << camera_->log();
  ASSERT_TRUE(points_reader_->wait_for_matched(1, 30s)) << camera_->log();
  ASSERT_TRUE(scan_reader_->wait_for_matched(1, 30s)) << camera_->log();
  EXPECT_EQ(kinect_writer_->incompatible_qos_count() + frame_reader_->incompatible_qos_count() +
                points_reader_->incompatible_qos_count() + scan_reader_->incompatible_qos_count(), 0u);

  ASSERT_TRUE(stream_until([&] { return rx_.frame && rx_.cloud && rx_.scan; }, 30s))
      << "frame " << bool(rx_.frame) << " cloud " << rx_.cloud.has_value() << " scan " << rx_.scan.has_value()
      << "\n" << camera_->log();

  std::lock_guard<std::mutex> lock(rx_.mutex);
  // camera/frame: raw counts converted by the Kinect model, invalid stays 0, intrinsics, X_WC.
  const ajar::msg::CameraFrame& f = *rx_.frame;
  const Raw11ToMillimetres to_mm;
  auto expected = std::make_unique<device::msg::KinectFrame>();
  render(*expected, f.sequence_number());
  for (int i : {0, 1000, 150000, 307199}) EXPECT_EQ(f.depth_mm()[i], to_mm(expected->depth()[i])) << i;
  EXPECT_EQ(f.depth_mm()[305 * kWidth + 105], kDepthInvalidMm);
  EXPECT_EQ(f.rgb()[3 * (10 * kWidth + 20) + 1], 20);
  EXPECT_DOUBLE_EQ(f.fx(), 594.2);
  EXPECT_EQ(f.width(), 640u);
  EXPECT_NEAR(f.X_WC().position().z(), 1.45, 1e-9);
  EXPECT_NEAR(f.X_WC().position().x(), 0.05, 1e-9);
  EXPECT_NEAR(f.X_WS().position().z(), 0.9, 1e-9);

  // camera/points: organised, NaN in the hole, z = depth elsewhere, in the optical frame.
  const sensor_msgs::msg::PointCloud2& c = *rx_.cloud;
  EXPECT_EQ(c.header().frame_id(), "camera_optical");
  ASSERT_EQ(c.width() * c.height(), 640u * 480u);
  ASSERT_EQ(c.data().size(), 640u * 480u * c.point_step());
  float z;
  std::memcpy(&z, c.data().data() + (305 * kWidth + 105) * c.point_step() + 8, 4);
  EXPECT_TRUE(std::isnan(z));
  std::memcpy(&z, c.data().data() + (240 * kWidth + 320) * c.point_step() + 8, 4);
  const Eigen::Vector3d r_W = robot_camera().linear() * pixel_ray(Intrinsics{}, 320, 240);
  EXPECT_NEAR(z, (kWallX - 0.05) / r_W.x(), 0.01);  // one raw step at 1.7 m is 9 mm

  // camera/scan: the wall 1.45 m ahead of the scan origin, +Inf where there is no return.
  const sensor_msgs::msg::LaserScan& s = *rx_.scan;
  EXPECT_EQ(s.header().frame_id(), "camera_scan");
  ASSERT_EQ(s.ranges().size(), 320u);
  int returns = 0;
  for (std::size_t i = 0; i < s.ranges().size(); ++i) {
    const float r = s.ranges()[i];
    EXPECT_TRUE(std::isinf(r) || (r >= s.range_min() && r <= s.range_max())) << r;  // never 0 m
    if (std::isinf(r)) continue;
    ++returns;
    EXPECT_NEAR(r, 1.45 / std::cos(s.angle_min() + i * s.angle_increment()), 0.015) << "beam " << i;
  }
  EXPECT_GT(returns, 200);
}

TEST_F(CameraPipeline, BadFrameIsDroppedWithAnErrorAndTheNodeKeepsGoing) {
  ASSERT_NO_FATAL_FAILURE(start(ajar::test::domain::kCameraPipelineBadFrame));
  ASSERT_TRUE(camera_->started());
  ASSERT_TRUE(kinect_writer_->wait_for_matched(1, 30s)) << camera_->log();
  ASSERT_TRUE(frame_reader_->wait_for_matched(1, 30s)) << camera_->log();
  ASSERT_TRUE(stream_until([&] { return rx_.frames > 0; }, 30s)) << camera_->log();  // node active
  // Three bad frames, each followed by good ones until one of those comes out (best effort over
  // data sharing may drop a sample; one of the three bad ones reaching the node is enough).
  std::vector<std::uint32_t> bad_sequences;
  for (int k = 0; k < 3; ++k) {
    device::msg::KinectFrame* bad = kinect_writer_->loan();
    ASSERT_NE(bad, nullptr) << "KinectFrame writer gives no loans: camera_frame profile without data sharing?";
    bad_sequences.push_back(sequence_);
    render(*bad, sequence_++);
    bad->depth_encoding(9);
    kinect_writer_->publish_loan(bad);
    ASSERT_TRUE(stream_until([&] { return rx_.frame->sequence_number() > bad_sequences.back(); }, 30s))
        << camera_->log();
  }
  // (A bad frame's sequence number may still come out: best effort over data sharing lets the
  // writer recycle a slot the node is still reading when the node is two frames behind, and the
  // node then reads the slot's next, good, content. The runtime's Reader does not yet check
  // DataReader::is_sample_valid() to drop such samples.)
  EXPECT_EQ(camera_->terminate(20s), 0) << camera_->log();  // the log is complete once it exited
  EXPECT_NE(camera_->log().find("depth_encoding 9 is neither"), std::string::npos) << camera_->log();
}

// Stamps going back and a flood (README "Faults"): after each of ten good frames (30 Hz of
// stamps), one stamped 50 ms before it and three more 3.3 ms apart (ten times the Kinect's rate).
// Held: camera/frame's stamps only go forward, never closer than 3/4 of a frame period (25 ms);
// reported: the log names both; no crash: good frames come out after it and SIGTERM stops it.
TEST_F(CameraPipeline, StampsGoingBackAndAFloodAreDroppedAndLogged) {
  ASSERT_NO_FATAL_FAILURE(start(ajar::test::domain::kCameraPipelineNonsense));
  ASSERT_TRUE(camera_->started());
  ASSERT_TRUE(kinect_writer_->wait_for_matched(1, 30s)) << camera_->log();
  ASSERT_TRUE(frame_reader_->wait_for_matched(1, 30s)) << camera_->log();
  ASSERT_TRUE(stream_until([&] { return rx_.frames > 0; }, 30s)) << camera_->log();  // node active
  auto publish = [&](std::uint32_t sequence, std::int64_t stamp_ns) {
    device::msg::KinectFrame* f = kinect_writer_->loan();
    ASSERT_NE(f, nullptr) << "KinectFrame writer gives no loans";
    render(*f, sequence);
    f->stamp().sec(static_cast<std::int32_t>(stamp_ns / 1'000'000'000));
    f->stamp().nanosec(static_cast<std::uint32_t>(stamp_ns % 1'000'000'000));
    kinect_writer_->publish_loan(f);
  };
  for (int k = 0; k < 10; ++k) {
    const std::uint32_t seq = sequence_++;
    const std::int64_t t = 1'000'000'000LL + seq * 33'333'333LL;  // render()'s stamp of seq
    ASSERT_NO_FATAL_FAILURE(publish(seq, t));
    ASSERT_NO_FATAL_FAILURE(publish(sequence_++, t - 50'000'000));
    for (int i = 1; i <= 3; ++i) ASSERT_NO_FATAL_FAILURE(publish(sequence_++, t + i * 3'333'333));
    std::unique_lock<std::mutex> lock(rx_.mutex);
    rx_.cv.wait_for(lock, 2s, [&] { return !rx_.stamps_ns.empty() && rx_.stamps_ns.back() >= t; });
  }
  const int before = [&] { std::lock_guard<std::mutex> l(rx_.mutex); return rx_.frames; }();
  ASSERT_TRUE(stream_until([&] { return rx_.frames >= before + 3; }, 30s)) << "no good frames after\n" << camera_->log();
  std::vector<std::int64_t> stamps;
  {
    std::lock_guard<std::mutex> l(rx_.mutex);
    stamps = rx_.stamps_ns;
  }
  std::int64_t closest = INT64_MAX;
  int backwards = 0;
  for (std::size_t i = 1; i < stamps.size(); ++i) {
    if (stamps[i] <= stamps[i - 1]) ++backwards;
    else closest = std::min(closest, stamps[i] - stamps[i - 1]);
  }
  std::printf("NONSENSE camera: %zu frames out, %d going back, closest %.1f ms apart\n", stamps.size(), backwards,
              closest / 1e6);
  EXPECT_EQ(backwards, 0) << "a frame stamped back came out";
  EXPECT_GE(closest, 25'000'000) << "flooded frames came out closer than 3/4 of the Kinect's period";
  EXPECT_EQ(camera_->terminate(20s), 0) << camera_->log();
  EXPECT_NE(camera_->log().find("before the previous frame"), std::string::npos) << camera_->log();
  EXPECT_NE(camera_->log().find("comes faster than the Kinect's 30 Hz"), std::string::npos) << camera_->log();
}

TEST_F(CameraPipeline, BaseOdometryMovesTheCameraAndSigtermStopsCleanly) {
  ASSERT_NO_FATAL_FAILURE(start(ajar::test::domain::kCameraPipelineOdometry));
  ASSERT_TRUE(camera_->started());
  ASSERT_TRUE(kinect_writer_->wait_for_matched(1, 30s)) << camera_->log();
  ASSERT_TRUE(arm_writer_->wait_for_matched(1, 30s)) << camera_->log();
  ASSERT_TRUE(frame_reader_->wait_for_matched(1, 30s)) << camera_->log();
  device::msg::ArmState state;
  state.has_base(true);
  state.base_pose({1.0, 2.0, M_PI / 2});
  // Base at (1, 2) heading +y: the camera 5 cm ahead of the base is at (1, 2.05, 1.45). The state
  // streams with the frames, as the arm's does: a sample sent before the node is active is not seen.
  ASSERT_TRUE(stream_until([&] { return rx_.frame && std::abs(rx_.frame->X_WC().position().y() - 2.05) < 1e-9; }, 30s,
                           [&] { arm_writer_->publish(state); }))
      << camera_->log();
  {
    std::lock_guard<std::mutex> lock(rx_.mutex);
    EXPECT_NEAR(rx_.frame->X_WC().position().x(), 1.0, 1e-9);
    EXPECT_NEAR(rx_.frame->X_WC().position().z(), 1.45, 1e-9);
  }
  EXPECT_EQ(camera_->terminate(20s), 0) << camera_->log();
}

}  // namespace
}  // namespace ajar::camera
