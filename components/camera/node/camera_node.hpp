#pragma once
// The camera component (binary ajar_camera): Kinect v1 frames in, camera frame, cloud and planar
// scan out. Parameters: ajar.config.CameraParameters (idl/config/camera.proto).
//
// Inputs
//   hw/kinect/frame  device::msg::KinectFrame, QoS "camera_frame" (source: bus or replay), or the
//                    Kinect through libfreenect (source: hardware)
//   hw/arm/state     device::msg::ArmState, QoS "control": base odometry base_pose (x, y, yaw) when
//                    has_base; absent -> X_WB = identity. Not read when X_WC is fixed.
// Outputs (every topic remappable, every QoS rebindable in the deployment)
//   camera/frame     ajar::msg::CameraFrame at the device rate (30 Hz), QoS "camera_frame": data
//                    sharing, written into a loaned sample (no copy on the way to readers).
//                    Depth [mm] (0 = invalid), rgb8, intrinsics [px], X_WC, X_WS.
//   camera/points    sensor_msgs::msg::PointCloud2 at points_rate_hz (default 5), QoS "state"
//                    (reliable, keep last 1: a 4.9 MB sample, late viewers get the latest one).
//                    Organised 640 x 480 XYZRGB, NaN = invalid, frame "camera_optical" (= C).
//   camera/scan      sensor_msgs::msg::LaserScan at the device rate, QoS "sensor". Frame
//                    "camera_scan" (= S, horizontal at scan_height under the camera; X_WS in the
//                    camera/frame of the same stamp); +Inf = no return, never 0 m.
// Frames: W world (robot base at start, floor, z up), X_WC = X_WB(odometry) * X_BC(robot model
// camera_xyz / camera_rpy), or CameraParameters.X_WC when given.
// camera/frame is filled and published on the source's thread (DDS listener or USB loop), which
// must return quickly; the scan and the cloud run on two workers of their own that take the latest
// frame and skip what they had no time for (latest_worker.hpp).
// Nonsense and floods from the device (README "Faults"): a frame of an unknown depth encoding is
// dropped (BadFrame); raw depth past the 11-bit table is invalid (0 mm) and depth outside the
// cloud's range limits is left out; the IDL's fixed arrays (640 x 480) leave no size to get wrong.
// Source bus or replay, frames with a stamp (ajar/runtime/stream_guard.hpp): a frame stamped
// before the previous one by up to 1 s (out of order, a clock stepping back) or coming faster than
// the Kinect's 30 Hz (of a 10x flood at most 40 Hz is taken) is dropped, nothing published for it (the
// last camera/frame and camera/scan stand), counted and logged (the first, then every 1000th); a
// stamp further back is a source that started again (a looped trace): taken, logged.
#include <atomic>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "ajar/CameraFramePubSubTypes.h"
#include "ajar/runtime/stream_guard.hpp"
#include "ajar/camera/depth_conversion.hpp"
#include "ajar/camera/planar_scan.hpp"
#include "ajar/camera/rate_divider.hpp"
#include "ajar/runtime/node.hpp"
#include "ajar/runtime/sample_hold.hpp"
#include "camera_settings.hpp"
#include "device/ArmStatePubSubTypes.h"
#include "kinect_source.hpp"
#include "latest_worker.hpp"
#include "sensor_msgs/LaserScanPubSubTypes.h"
#include "sensor_msgs/PointCloud2PubSubTypes.h"

namespace ajar::camera {

class CameraNode final : public runtime::Node {
 public:
  explicit CameraNode(runtime::NodeContext& ctx);
  ~CameraNode() override;
  void on_activate() override;
  void on_deactivate() override;

 private:
  void on_frame(const device::msg::KinectFrame& frame);
  void on_arm_state(const device::msg::ArmState& state);
  Eigen::Isometry3d X_WC_at(const builtin_interfaces::msg::Time& stamp) const;
  // Each job holds the lockstep world (NodeContext::LockstepHold) until its output is out, so the
  // scan and the cloud reach their readers at the same sim time on every run.
  struct ScanJob {
    runtime::NodeContext::LockstepHold hold;
    std::vector<std::uint16_t> depth_mm;
    builtin_interfaces::msg::Time stamp;
    Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  };
  struct CloudJob {
    runtime::NodeContext::LockstepHold hold;
    std::vector<std::uint16_t> depth_mm;
    std::vector<std::uint8_t> rgb;
    builtin_interfaces::msg::Time stamp;
  };
  // Fills and publishes camera/frame and hands the frame to the workers; false when rejected.
  bool publish_frame(const device::msg::KinectFrame& frame, const Eigen::Isometry3d& X_WC);
  void process_scan(ScanJob& job);
  void process_cloud(CloudJob& job);

  CameraSettings settings_;
  Eigen::Isometry3d X_BC_ = Eigen::Isometry3d::Identity();
  mutable std::mutex base_mutex_;
  // hw/arm/state base poses by stamp (1 kHz; 64 of them reach back past one 30 Hz frame period):
  // a frame exposed at t is placed with the base pose of t, which every lockstep run has taken
  // by the time the world publishes that frame, a period later (ajar/runtime/sample_hold.hpp).
  runtime::SampleHold<Eigen::Isometry3d, 64> X_WB_;  // guarded by base_mutex_

  Raw11ToMillimetres raw_to_mm_;
  PlanarScanExtractor scan_extractor_;
  RateDivider points_divider_;
  // Source thread only.
  std::unique_ptr<ajar::msg::CameraFrame> unloaned_frame_;  // used only if loans are unavailable
  std::uint64_t bad_frames_ = 0;
  bool guard_frames_ = false;       // bus and replay sources (device stamps)
  runtime::StreamGuard stream_guard_;
  bool accept(const device::msg::KinectFrame& frame);
  // Worker threads only (each its own message, reused).
  sensor_msgs::msg::PointCloud2 cloud_;
  sensor_msgs::msg::LaserScan scan_;

  std::shared_ptr<runtime::Writer<ajar::msg::CameraFramePubSubType>> frame_writer_;
  std::shared_ptr<runtime::Writer<sensor_msgs::msg::PointCloud2PubSubType>> points_writer_;
  std::shared_ptr<runtime::Writer<sensor_msgs::msg::LaserScanPubSubType>> scan_writer_;
  std::shared_ptr<runtime::Reader<device::msg::ArmStatePubSubType>> arm_state_reader_;
  LatestWorker<ScanJob> scan_worker_;
  LatestWorker<CloudJob> cloud_worker_;
  std::unique_ptr<KinectSource> source_;  // last: destroyed first, so no frame reaches a dead node
};

}  // namespace ajar::camera
