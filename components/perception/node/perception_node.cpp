#include "perception_node.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>

#include "ajar/perception/scan.hpp"
#include "ajar/perception/template_library.hpp"
#include "config/deployment.pb.h"
#include "messages.hpp"

namespace ajar::perception {
namespace {

// The scan frame S in the floor plane: its position and its yaw about the vertical.
ScanPose floor_pose(const Eigen::Isometry3d& X_WS) {
  return {X_WS.translation().x(), X_WS.translation().y(), std::atan2(X_WS.linear()(1, 0), X_WS.linear()(0, 0))};
}

}  // namespace

PerceptionNode::PerceptionNode(runtime::NodeContext& ctx)
    : runtime::Node(ctx),
      latest_frame_(std::make_unique<ajar::msg::CameraFrame>()),
      work_frame_(std::make_unique<ajar::msg::CameraFrame>()) {
  const auto& cfg = ctx.component().perception();
  const DetectorParams params = params_from_config(cfg);  // throws with the field's name
  std::shared_ptr<const TemplateLibrary> library;
  if (!cfg.knowledge_base().empty()) library = TemplateLibrary::load(ctx.resolve_path(cfg.knowledge_base()));
  detector_ = make_detector(params, library);
  motion_ = DoorMotionDetector(cfg.motion_threshold() > 0 ? cfg.motion_threshold() : 0.005);
  if (cfg.motion_body_radius() < 0 || cfg.motion_body_length() < 0) {
    throw runtime::ConfigError(ctx.name() + ": perception.motion_body_radius / motion_body_length: " +
                               std::to_string(cfg.motion_body_radius()) + " / " +
                               std::to_string(cfg.motion_body_length()) +
                               " m is negative (the robot's body left out of door/motion: 0.10 / 0.45 m, or radius 0 for off)");
  }
  // Off unless set: with it on, EvalDeterminism's two runs once differed by two steps in when
  // the lever push's twist ended (2026-12-17, cause not established; components/perception/README.md).
  body_radius_ = cfg.motion_body_radius();
  body_length_ = cfg.motion_body_length() > 0 ? cfg.motion_body_length() : 0.45;
  if (cfg.sim_latency() < 0) {
    throw runtime::ConfigError(ctx.name() + ": perception.sim_latency: " + std::to_string(cfg.sim_latency()) +
                               " s is negative (the sim time from a frame to its observation; default 0.03)");
  }
  sim_latency_ = runtime::from_seconds(cfg.sim_latency() > 0 ? cfg.sim_latency() : 0.03);
  ctx.log().info("strategy {}{}", detector_->name(),
                 library ? ", knowledge base " + cfg.knowledge_base() + " (" + std::to_string(library->views()) + " views)" : "");

  observation_writer_ = ctx.make_writer<ajar::msg::DoorObservationPubSubType>("door/observation", "state");
  motion_writer_ = ctx.make_writer<ajar::msg::DoorMotionPubSubType>("door/motion", "sensor");
  readers_.push_back(ctx.make_reader<ajar::msg::CameraFramePubSubType>(
      "camera/frame", "camera_frame", [this](const ajar::msg::CameraFrame& f) { on_frame(f); }));
  readers_.push_back(ctx.make_reader<sensor_msgs::msg::LaserScanPubSubType>(
      "camera/scan", "sensor", [this](const sensor_msgs::msg::LaserScan& s) { on_scan(s); }));
  if (body_radius_ > 0) {  // the arm's poses come at its rate: read only when they are used
    readers_.push_back(ctx.make_reader<ajar::msg::GripperPosePubSubType>(
        "arm/gripper_pose", "state", [this](const ajar::msg::GripperPose& g) { on_gripper(g); }));
  }
  readers_.push_back(ctx.make_reader<ajar::msg::TaskGoalPubSubType>(
      "task/goal", "state", [this](const ajar::msg::TaskGoal& g) { on_goal(g); }));
  readers_.push_back(ctx.make_reader<ajar::msg::TriggerPubSubType>(
      "door/motion_reference", "trigger", [this](const ajar::msg::Trigger& t) {
        std::lock_guard<std::mutex> lock(mutex_);
        reference_request_.request(runtime::from_msg(t.header().stamp()).time_since_epoch().count(),
                                   ctx_.clock().is_sim());
      }));
  ctx.add_periodic("detect", std::chrono::milliseconds(100),
                   [this](runtime::Time now, runtime::Duration) { detect_step(now); });
}

void PerceptionNode::on_frame(const ajar::msg::CameraFrame& f) {
  std::lock_guard<std::mutex> lock(mutex_);
  *latest_frame_ = f;  // one copy (~1.2 MB); detection must not hold the loan
  new_frame_ = true;
  have_frame_ = true;
  latest_X_WS_.reset();
  if (const auto X = from_msg(f.X_WS()); X && X->translation().norm() > 0) {
    latest_X_WS_ = *X;
  } else if (const auto C = from_msg(f.X_WC())) {  // a frame without X_WS: the scan pose from X_WC
    const ScanPose sp = camera_scan_pose(FrameView{nullptr, nullptr, 0, 0, {}, *C});
    latest_X_WS_ = Eigen::Isometry3d(Eigen::Translation3d(sp.x, sp.y, 0.0) *
                                     Eigen::AngleAxisd(sp.yaw, Eigen::Vector3d::UnitZ()));
  }
  if (latest_X_WS_) frame_X_WS_.put(runtime::from_msg(f.stamp()), *latest_X_WS_);
}

void PerceptionNode::on_gripper(const ajar::msg::GripperPose& g) {
  const auto X = from_msg(g.X_WG());
  if (!X) return;  // not a rigid pose: nothing to leave out (the arm driver never sends one)
  std::lock_guard<std::mutex> lock(mutex_);
  gripper_X_WG_.put(runtime::from_msg(g.header().stamp()), *X);
}

BodyInScan PerceptionNode::body_in_scan(runtime::Time stamp) const {
  // Both poses stamped strictly before the scan: the same ones in every lockstep run.
  const Eigen::Isometry3d* X_WS = frame_X_WS_.before(stamp);
  const Eigen::Isometry3d* X_WG = gripper_X_WG_.before(stamp);
  BodyInScan body;
  if (body_radius_ <= 0 || !X_WS || !X_WG) return body;
  const Eigen::Isometry3d X_SG = X_WS->inverse() * *X_WG;
  // The TCP and a point body_length_ back along the approach axis z_G (wrist and forearm).
  const Eigen::Vector3d tcp = X_SG.translation();
  const Eigen::Vector3d back = tcp - body_length_ * X_SG.linear().col(2);
  body.segments.push_back({tcp.x(), tcp.y(), back.x(), back.y()});
  body.radius = body_radius_;
  return body;
}

void PerceptionNode::on_scan(const sensor_msgs::msg::LaserScan& s) {
  std::lock_guard<std::mutex> lock(mutex_);
  const ScanLayout layout{s.angle_min(), s.angle_increment(), s.range_min(), s.range_max()};
  const BodyInScan body = body_in_scan(runtime::from_msg(s.header().stamp()));
  // The scan frame in W (the newest frame's X_WS stamped before the scan), for the leaf's angle.
  const Eigen::Isometry3d* X_WS = frame_X_WS_.before(runtime::from_msg(s.header().stamp()));
  std::optional<ScanPose> pose;
  if (X_WS) pose = floor_pose(*X_WS);
  if (reference_request_.take(runtime::from_msg(s.header().stamp()).time_since_epoch().count())) {
    motion_.set_reference(s.ranges(), layout, body);
    leaf_ = LeafAngleEstimator(LeafAngleParams{}, motion_.threshold());
    if (!have_goal_ || !pose) {
      ctx_.log().info("door/motion reference taken; no leaf angle ({})", !have_goal_ ? "no task/goal" : "no scan pose X_WS");
    } else if (leaf_.set_reference(s.ranges(), layout, *pose, body, p_W_designated_.head<2>())) {
      ctx_.log().info("door/motion reference taken; the closed door's line for the leaf angle found");
    } else {
      ctx_.log().info("door/motion reference taken; no leaf angle: {}", leaf_.closed_why());
    }
  }
  const MotionCount c = motion_.compare(s.ranges(), layout, body);
  LeafAngle leaf;
  if (c.reference_valid && pose && leaf_.has_closed_line()) {
    leaf = leaf_.measure(s.ranges(), layout, *pose, body);
    // What the leaf estimate sees, once a second of scans and whenever its validity changes: the
    // one place to look when a door's angle comes from the handle's path instead.
    if (leaf.valid != leaf_was_valid_ || ++leaf_scans_since_log_ >= kLeafLogEveryScans) {
      if (leaf.valid) {
        ctx_.log().info("door/motion leaf at {:.1f} deg ({} points on it, {} moved)", leaf.angle * 180.0 / M_PI,
                        leaf.inliers, leaf.candidates);
      } else {
        ctx_.log().info("door/motion leaf not seen: {}", leaf.why);
      }
      leaf_was_valid_ = leaf.valid;
      leaf_scans_since_log_ = 0;
    }
  }
  ajar::msg::DoorMotion m;
  m.header(s.header());
  m.reference_valid(c.reference_valid);
  m.moved_points(c.moved);
  m.compared_points(c.compared);
  m.receded_points(c.receded);
  m.threshold(static_cast<float>(motion_.threshold()));
  m.leaf_angle_valid(leaf.valid);
  m.leaf_angle(leaf.valid ? static_cast<float>(leaf.angle) : 0.0f);
  m.leaf_inlier_points(leaf.inliers);
  motion_writer_->publish(m);
  scans_.put(runtime::from_msg(s.header().stamp()),
             HeldScan{s.ranges(), s.angle_min(), s.angle_increment(), s.range_min(), s.range_max()});
}

void PerceptionNode::on_goal(const ajar::msg::TaskGoal& g) {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto& p = g.designated_point_W();
  p_W_designated_ = Eigen::Vector3d(p.x(), p.y(), p.z());
  task_id_ = g.task_id();
  have_goal_ = true;
  new_goal_ = true;
}

void PerceptionNode::detect_step(runtime::Time now) {
  DetectorInput in;
  std::vector<Eigen::Vector2d> scan;
  std::string task_id;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!have_goal_ || !have_frame_ || (!new_goal_ && !new_frame_)) return;
    if (new_frame_) {
      std::swap(latest_frame_, work_frame_);
      std::swap(latest_X_WS_, work_X_WS_);
    }
    new_frame_ = false;
    new_goal_ = false;
    // The scan made from this frame (or the newest before it): every scan stamped up to the
    // frame's exposure has been taken by now, in any run.
    const HeldScan* held = scans_.at_or_before(runtime::from_msg(work_frame_->stamp()));
    if (held && work_X_WS_) {
      scan = scan_points_W(held->ranges, held->angle_min, held->angle_increment, held->range_min, held->range_max,
                           floor_pose(*work_X_WS_));
    }
    task_id = task_id_;
    in.p_W_designated = p_W_designated_;
  }
  // work_frame_ is only touched here (and swapped under the lock above).
  in.frame = view_of(*work_frame_);
  in.scan_W = scan.empty() ? nullptr : &scan;
  const auto t0 = std::chrono::steady_clock::now();  // processing time is a measurement, not logic
  Observation obs = detector_->detect(in);
  obs.processing_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  auto message = to_message(obs, task_id, work_frame_->stamp(), work_frame_->sequence_number());
  if (ctx_.clock().is_sim()) {
    // On sim time the answer to a frame exposed at t goes out at t + sim_latency, however long
    // the CPU took (the world waits for the timer): the same run on any machine.
    const runtime::Time due = std::max(now, runtime::from_msg(work_frame_->stamp()) + sim_latency_);
    ctx_.run_at(due, [this, message = std::move(message)] { observation_writer_->publish(message); });
  } else {
    observation_writer_->publish(message);
  }
  // Every frame gives an observation (10 Hz): log the changes between found and not found (and
  // every 100th repeat), not each frame; the arm hides the handle for most of an opening.
  const bool changed = obs.found != last_found_ || task_id != last_logged_task_;
  const bool log_it = changed || ++repeats_ % 100 == 0;
  if (changed) repeats_ = 0;
  last_found_ = obs.found;
  last_logged_task_ = task_id;
  if (log_it && obs.found) {
    ctx_.log().info("{}: {} at ({:.3f}, {:.3f}, {:.3f}) in {:.1f} ms", task_id, obs.handle_type,
                    obs.X_WH.translation().x(), obs.X_WH.translation().y(), obs.X_WH.translation().z(),
                    obs.processing_time * 1e3);
  } else if (log_it) {
    ctx_.log().info("{}: not found{}: {}", task_id, changed ? "" : " (still)", obs.reason);
  }
}

}  // namespace ajar::perception
