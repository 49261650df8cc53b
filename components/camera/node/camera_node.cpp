#include "camera_node.hpp"

#include <cstring>

#include <spdlog/spdlog.h>

#include "ajar/camera/camera_model.hpp"
#include "ajar/runtime/config.hpp"
#include "camera_messages.hpp"

namespace ajar::camera {

namespace {
constexpr double kFramePeriodS = 1.0 / 30.0;  // Kinect v1
constexpr std::size_t kPixels = 640 * 480;
}  // namespace

CameraNode::CameraNode(runtime::NodeContext& ctx)
    : runtime::Node(ctx),
      settings_(settings_from_parameters(ctx.component().camera())),
      scan_extractor_(settings_.intrinsics, settings_.scan),
      points_divider_(settings_.points_rate_hz),
      scan_worker_([this](ScanJob& job) { process_scan(job); }),
      cloud_worker_([this](CloudJob& job) { process_cloud(job); }) {
  const config::CameraParameters& p = ctx.component().camera();
  if (settings_.fixed_X_WC) {
    if (!p.robot().empty()) ctx.log().warn("X_WC is given: the robot model '{}' is not used", p.robot());
  } else if (!p.robot().empty()) {
    X_BC_ = load_camera_mount(ctx.resolve_path(p.robot()));
  } else {
    ctx.log().warn("neither robot nor X_WC given: the camera is taken to be at the world origin");
  }

  frame_writer_ = ctx.make_writer<ajar::msg::CameraFramePubSubType>("camera/frame", "camera_frame");
  points_writer_ = ctx.make_writer<sensor_msgs::msg::PointCloud2PubSubType>("camera/points", "state");
  scan_writer_ = ctx.make_writer<sensor_msgs::msg::LaserScanPubSubType>("camera/scan", "sensor");
  if (!settings_.fixed_X_WC) {
    arm_state_reader_ = ctx.make_reader<device::msg::ArmStatePubSubType>(
        "hw/arm/state", "control", [this](const device::msg::ArmState& s) { on_arm_state(s); });
  }

  auto on_frame_fn = [this](const device::msg::KinectFrame& f) { on_frame(f); };
  switch (ctx.component().source()) {
    case config::SOURCE_BUS:
    case config::SOURCE_REPLAY:  // a replay emulator publishes hw/kinect/frame
      source_ = make_bus_source(ctx, on_frame_fn);
      stream_guard_ = runtime::StreamGuard(1.0 / kFramePeriodS);
      guard_frames_ = true;
      break;
    case config::SOURCE_HARDWARE:
      source_ = make_freenect_source(ctx, on_frame_fn);
      break;
    default:
      throw runtime::ConfigError("camera: unknown source " + std::to_string(ctx.component().source()) +
                                 "; use source: SOURCE_BUS or SOURCE_HARDWARE");
  }
  const auto& k = settings_.intrinsics;
  ctx.log().info("camera: fx {} fy {} cx {} cy {} px; scan at {} m +- {} m, {} beams; points at {} Hz",
                 k.fx, k.fy, k.cx, k.cy, settings_.scan.height_W, settings_.scan.band, settings_.scan.beams,
                 settings_.points_rate_hz);
}

CameraNode::~CameraNode() {
  source_.reset();
  scan_worker_.stop();
  cloud_worker_.stop();
}

void CameraNode::on_activate() {
  scan_worker_.start();
  cloud_worker_.start();
  source_->start();
}

void CameraNode::on_deactivate() {
  source_->stop();
  scan_worker_.stop();
  cloud_worker_.stop();
}

void CameraNode::on_arm_state(const device::msg::ArmState& s) {
  const auto& b = s.base_pose();
  const Eigen::Isometry3d X_WB = s.has_base() ? planar_base_pose(b[0], b[1], b[2]) : Eigen::Isometry3d::Identity();
  std::lock_guard<std::mutex> lock(base_mutex_);
  X_WB_.put(runtime::from_msg(s.stamp()), X_WB);
}

Eigen::Isometry3d CameraNode::X_WC_at(const builtin_interfaces::msg::Time& stamp) const {
  if (settings_.fixed_X_WC) return *settings_.fixed_X_WC;
  std::lock_guard<std::mutex> lock(base_mutex_);
  const Eigen::Isometry3d* X_WB = X_WB_.at_or_before(runtime::from_msg(stamp));
  if (!X_WB) X_WB = X_WB_.latest();  // a frame older than the poses held (or none yet)
  return X_WB ? *X_WB * X_BC_ : X_BC_;
}

bool CameraNode::publish_frame(const device::msg::KinectFrame& frame, const Eigen::Isometry3d& X_WC) {
  ajar::msg::CameraFrame* out = frame_writer_->loan();
  const bool loaned = out != nullptr;
  if (!loaned) {
    // The deployment bound camera/frame to a profile without data sharing: still correct, with a copy.
    if (!unloaned_frame_) {
      ctx_.log().warn("camera/frame: no loan from the writer (QoS without data sharing?); publishing by copy");
      unloaned_frame_ = std::make_unique<ajar::msg::CameraFrame>();
    }
    out = unloaned_frame_.get();
  }
  try {
    fill_camera_frame(frame, raw_to_mm_, settings_.intrinsics, X_WC, settings_.scan.height_W, *out);
  } catch (const BadFrame& e) {
    if (loaned) frame_writer_->discard_loan(out);
    if (bad_frames_++ % 100 == 0) ctx_.log().error("{} (dropped; {} bad frames so far)", e.what(), bad_frames_);
    return false;
  }
  // The loan belongs to the writer once published: the workers get copies of what they need
  // (0.6 MB of depth per frame, the 0.9 MB of colour only for a frame that becomes a cloud), and
  // only while someone listens.
  const std::uint16_t* depth = out->depth_mm().data();
  if (scan_writer_->matched() > 0) {
    scan_worker_.post([&](ScanJob& job) {
      job.hold = ctx_.lockstep_hold();  // a job replaced before it ran releases its hold
      job.depth_mm.assign(depth, depth + kPixels);
      job.stamp = frame.stamp();
      job.X_WC = X_WC;
    });
  }
  const std::int64_t stamp_ns =
      static_cast<std::int64_t>(frame.stamp().sec()) * 1'000'000'000 + frame.stamp().nanosec();
  if (points_writer_->matched() > 0 && points_divider_.take(stamp_ns)) {
    cloud_worker_.post([&](CloudJob& job) {
      job.hold = ctx_.lockstep_hold();
      job.depth_mm.assign(depth, depth + kPixels);
      job.rgb.assign(frame.rgb().begin(), frame.rgb().end());
      job.stamp = frame.stamp();
    });
  }
  if (loaned) {
    frame_writer_->publish_loan(out);
  } else {
    frame_writer_->publish(*out);
  }
  return true;
}

void CameraNode::on_frame(const device::msg::KinectFrame& frame) {
  if (accept(frame)) publish_frame(frame, X_WC_at(frame.stamp()));
}

// On the source's thread. False: the frame is dropped (logged here).
bool CameraNode::accept(const device::msg::KinectFrame& frame) {
  const auto& stamp = frame.stamp();
  if (!guard_frames_ || (stamp.sec() == 0 && stamp.nanosec() == 0)) return true;
  const double t = stamp.sec() + stamp.nanosec() * 1e-9;
  const double last = stream_guard_.last_taken();
  switch (stream_guard_.check(t)) {
    case runtime::StreamGuard::Verdict::kTake:
      return true;
    case runtime::StreamGuard::Verdict::kRestart:
      ctx_.log().warn("hw/kinect/frame stamps went back {:.3f} s (more than {} s): the source started again (a "
                      "looped trace, a device reset); taken",
                      last - t, runtime::StreamGuard::kRestartS);
      return true;
    case runtime::StreamGuard::Verdict::kStampBack:
      if (runtime::StreamGuard::should_log(stream_guard_.stamp_back_dropped())) {
        ctx_.log().warn("dropped hw/kinect/frame #{} stamped {:.6f} s, before the previous frame ({:.6f} s): out of "
                        "order or the device's clock stepped back ({} dropped so far)",
                        frame.sequence_number(), t, last, stream_guard_.stamp_back_dropped());
      }
      return false;
    case runtime::StreamGuard::Verdict::kFlood:
      if (runtime::StreamGuard::should_log(stream_guard_.flood_dropped())) {
        ctx_.log().warn("hw/kinect/frame comes faster than the Kinect's 30 Hz (frame #{} {:.6f} s after the last "
                        "taken): frames past the rate dropped ({} so far)",
                        frame.sequence_number(), t - last, stream_guard_.flood_dropped());
      }
      return false;
  }
  return true;
}

void CameraNode::process_scan(ScanJob& job) {
  const DepthImageView image{job.depth_mm.data(), nullptr, settings_.intrinsics.width, settings_.intrinsics.height};
  const PlanarScan scan = scan_extractor_.extract(image, job.X_WC);
  fill_laser_scan(scan, job.stamp, kFramePeriodS, scan_);
  scan_writer_->publish(scan_);
  job.hold.release();
}

void CameraNode::process_cloud(CloudJob& job) {
  const DepthImageView image{job.depth_mm.data(), job.rgb.data(), settings_.intrinsics.width,
                             settings_.intrinsics.height};
  fill_point_cloud(image, job.stamp, settings_.intrinsics, settings_.scan.limits, cloud_);
  points_writer_->publish(cloud_);
  job.hold.release();
}

}  // namespace ajar::camera
