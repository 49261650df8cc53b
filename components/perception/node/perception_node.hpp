#pragma once
// The perception component (binary ajar_perception). Parameters: ajar.config.PerceptionParameters
// (idl/config/perception.proto); the strategy (geometric / recognition / colour) is chosen there.
//
// Topics (default QoS profile of deployments/qos/ajar_qos.xml in brackets):
//   in  camera/frame            ajar::msg::CameraFrame ["camera_frame"]: depth [mm], RGB, intrinsics,
//                               X_WC (optical frame in W), X_WS (scan frame). The latest is kept.
//   in  camera/scan             sensor_msgs::msg::LaserScan ["sensor"], frame S = X_WS of the frame
//                               (horizontal, at the scan height under the camera), paired by stamp
//                               with the frame it was made from. Feeds the geometric
//                               strategy's door line and the door motion detector; without it the
//                               geometric strategy makes its own scan from the depth image.
//   in  task/goal               ajar::msg::TaskGoal ["state"]: designated_point_W [m] near the handle.
//   in  door/motion_reference   ajar::msg::Trigger ["trigger"]: the next scan becomes the reference.
//   in  arm/gripper_pose        ajar::msg::GripperPose ["state"], read only when
//                               motion_body_radius is set (say 0.10 m; off by default): X_WG, the TCP
//                               in W; the gripper
//                               and forearm (motion_body_length, 0.45 m back along z_G) are left out
//                               of door/motion.
//   out door/observation        ajar::msg::DoorObservation ["state": reliable, transient local], in W;
//                               one per goal and then per new frame (at most `detect_rate` 10 Hz)
//                               while the goal stands; NOT_FOUND with the reason on bad input.
//                               On sim time it goes out `sim_latency` (0.03 s) after the frame's
//                               stamp, never when the CPU happened to finish (lockstep).
//   out door/motion             ajar::msg::DoorMotion ["sensor"], per scan: beams that moved more than
//                               motion_threshold [m] (0.005, seed 001) against the reference,
//                               beams on the robot's own body left out (ajar/perception/door_motion.hpp);
//                               and the door leaf's angle [rad] against the reference, the closed
//                               door's line fitted near task/goal's designated point, both lines in W
//                               (the scan placed by its frame's X_WS), with its inlier count
//                               (LeafAngleEstimator; not valid before a goal and a reference).
// Detection runs on a periodic loop of the deployment's clock, never on a DDS thread; the frame
// callback only copies the frame.
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "ajar/CameraFramePubSubTypes.h"
#include "ajar/DoorMotionPubSubTypes.h"
#include "ajar/DoorObservationPubSubTypes.h"
#include "ajar/GripperPosePubSubTypes.h"
#include "ajar/TaskGoalPubSubTypes.h"
#include "ajar/TriggerPubSubTypes.h"
#include "ajar/perception/detector.hpp"
#include "ajar/perception/door_motion.hpp"
#include "ajar/runtime/node.hpp"
#include "ajar/runtime/sample_hold.hpp"
#include "sensor_msgs/LaserScanPubSubTypes.h"

namespace ajar::perception {

class PerceptionNode : public runtime::Node {
 public:
  explicit PerceptionNode(runtime::NodeContext& ctx);

 private:
  void on_frame(const ajar::msg::CameraFrame& f);
  void on_scan(const sensor_msgs::msg::LaserScan& s);
  void on_goal(const ajar::msg::TaskGoal& g);
  void on_gripper(const ajar::msg::GripperPose& g);
  BodyInScan body_in_scan(runtime::Time stamp) const;  // caller holds mutex_
  void detect_step(runtime::Time now);

  std::unique_ptr<DoorDetector> detector_;
  DoorMotionDetector motion_;
  LeafAngleEstimator leaf_;  // the leaf's angle against the reference (guarded by mutex_)
  bool leaf_was_valid_ = false;       // the last leaf estimate's validity (its log, guarded by mutex_)
  int leaf_scans_since_log_ = 0;
  static constexpr int kLeafLogEveryScans = 8;  // about a second at the scan's 7.5 Hz
  runtime::Duration sim_latency_{};
  std::shared_ptr<runtime::Writer<ajar::msg::DoorObservationPubSubType>> observation_writer_;
  std::shared_ptr<runtime::Writer<ajar::msg::DoorMotionPubSubType>> motion_writer_;
  std::vector<std::shared_ptr<runtime::ReaderBase>> readers_;

  std::mutex mutex_;  // guards everything below (DDS threads vs the detection loop)
  std::unique_ptr<ajar::msg::CameraFrame> latest_frame_, work_frame_;
  bool new_frame_ = false;
  bool have_frame_ = false;
  // The scan frame S of latest_frame_ / work_frame_ (swapped with them), when the frame says.
  std::optional<Eigen::Isometry3d> latest_X_WS_, work_X_WS_;
  // Scans by stamp, placed in W at detection with the X_WS of the frame they were made from: a
  // frame and its scan arrive in no defined order (data sharing and UDP), so pairing them in a
  // callback would change the run with the machine's load (ajar/runtime/sample_hold.hpp).
  struct HeldScan {
    std::vector<float> ranges;
    double angle_min = 0, angle_increment = 0, range_min = 0, range_max = 0;
  };
  runtime::SampleHold<HeldScan> scans_;
  // The scan frame's pose by frame stamp and the gripper's by its stamp, for the robot's body
  // in a scan (the gripper pose comes at the arm's rate: 16 cover 16 of its periods).
  runtime::SampleHold<Eigen::Isometry3d> frame_X_WS_;
  runtime::SampleHold<Eigen::Isometry3d, 16> gripper_X_WG_;
  double body_radius_ = 0.0, body_length_ = 0.45;  // radius 0: nothing left out
  ReferenceRequest reference_request_;  // which scan becomes door/motion's reference (door_motion.hpp)
  bool have_goal_ = false;
  bool new_goal_ = false;
  std::string task_id_;
  // Log throttling (detect thread only).
  bool last_found_ = false;
  std::string last_logged_task_;
  unsigned repeats_ = 0;
  Eigen::Vector3d p_W_designated_ = Eigen::Vector3d::Zero();
};

}  // namespace ajar::perception
