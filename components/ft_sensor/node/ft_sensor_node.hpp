// The F/T driver node: binds FtProcessor (processor.hpp) to the bus.
//
// Device side (deployment `source`):
//   SOURCE_BUS / SOURCE_REPLAY
//     in  hw/ft/raw       device::msg::RawWrench in S, uncompensated, 1 kHz, QoS "sensor_1khz"
//   SOURCE_HARDWARE
//     WrenchDevice (device.hpp) from hardware_device, e.g. "netft://192.168.1.1" (ATI Net F/T,
//     RDT over UDP): read on a thread of its own, one output per device sample, stamped with the
//     node's Clock on arrival. Lost packets, faulty records and a silent device (no sample for
//     device_timeout; of sim time on a sim clock, where an emulated box stands still with the
//     world) are reported in the log (device_report.hpp); while the device is silent
//     nothing is published, so consumers' sensor_1khz deadlines fire (the planner holds the arm
//     in contact phases, the monitor raises SENSOR_LOST), and streaming is requested again. A
//     device that cannot be opened stops the node at start with its message (exit 1).
//   in  arm/gripper_pose  ajar::msg::GripperPose, X_WG of the TCP; R_WS = R_WG R_GS for the
//                         gravity compensation and the world frame; QoS "state"
//   in  ft/tare           ajar::msg::Trigger: request "" or "tare" takes the bias (once the
//                         filters settle), "clear" drops it; QoS "trigger"
// Outputs, one per raw sample (1 kHz), stamped with the raw sample's stamp (the device clock:
// sim time in emulation; the node's Clock when a sample carries no stamp), QoS "sensor_1khz_owned"
// (EXCLUSIVE ownership at the deployment's ownership_strength: a standby of this driver takes over,
// README "Swapping components and standby drivers"):
//   out ft/wrench         geometry_msgs::msg::WrenchStamped, frame_id "ft_sensor": filtered,
//                         bias and gripper weight removed, in S, torque about the origin of S
//   out ft/wrench_world   the same wrench in W (frame_id "world"), torque still about the sensor
//                         origin; published only once a gripper pose is known
//   out ft/status         ajar::msg::WrenchStatus: saturation per axis, settled, compensated, tare
// Nonsense from the device (README "Faults"): a sample with a non-finite value, or stamped before
// the previous one (by up to 1 s: out of order), is dropped; nothing is published for it (the
// last output stands), it is counted in ft/status rejected_samples and logged (the first, then
// every 1000th, with the stamps). Stamps going back further are a source that started again (a
// looped trace): taken, logged. Out-of-range values raise the saturation flags. The IDL's fixed
// arrays (force_S[3], torque_S[3]) leave no size to get wrong: a short payload does not decode.
// A flood (source bus or replay: hw/ft/raw faster than rate_hz, default 1000 Hz, e.g. 10x): a
// sample stamped less than 3/4 of a period after the last one taken is dropped, counted in
// rejected_samples and logged the same way (ajar/runtime/stream_guard.hpp), so the outputs and the
// filters, whose windows count samples of rate_hz, stay within 4/3 of their rate. Not on
// the hardware source, whose stamps are the host's arrival times (a burst after a delay is no flood).
// Until the first pose arrives ft/wrench still carries the gripper weight (status says
// gravity_compensated = false). Topic names and QoS profiles are defaults the deployment may remap.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <thread>

#include "ajar/GripperPosePubSubTypes.h"
#include "ajar/TriggerPubSubTypes.h"
#include "ajar/WrenchStatusPubSubTypes.h"
#include "ajar/ft_sensor/device.hpp"
#include "ajar/ft_sensor/processor.hpp"
#include "ajar/runtime/node.hpp"
#include "ajar/runtime/sample_hold.hpp"
#include "ajar/runtime/stream_guard.hpp"
#include "device/RawWrenchPubSubTypes.h"
#include "geometry_msgs/WrenchStampedPubSubTypes.h"

namespace ajar::ft_sensor {

class FtSensorNode final : public runtime::Node {
 public:
  explicit FtSensorNode(runtime::NodeContext& ctx);
  ~FtSensorNode() override;
  void on_activate() override;
  void on_deactivate() override;

 private:
  void run_device();  // the device thread (SOURCE_HARDWARE)
  void stop_device_thread();
  void on_raw(const builtin_interfaces::msg::Time& stamp, const Vector6& raw_S);
  void on_pose(const ajar::msg::GripperPose& pose);
  void on_tare(const ajar::msg::Trigger& trigger);

  FtProcessor processor_;
  std::mutex mutex_;  // the processor is fed by three listener threads
  // arm/gripper_pose orientations by stamp: a raw wrench at t is turned into W with the pose
  // stamped before t, the same in every lockstep run (ajar/runtime/sample_hold.hpp).
  struct Orientation {
    double stamp = 0;  // [s] of the pose
    Eigen::Quaterniond q_WG = Eigen::Quaterniond::Identity();
  };
  runtime::SampleHold<Orientation> orientations_;
  FtOutput out_;
  runtime::StreamGuard flood_guard_;  // bus and replay only (device stamps); under mutex_
  bool flood_check_ = false;
  geometry_msgs::msg::WrenchStamped wrench_msg_;
  geometry_msgs::msg::WrenchStamped world_msg_;
  ajar::msg::WrenchStatus status_msg_;
  bool warned_no_pose_ = false;
  bool was_saturated_ = false;
  bool was_settled_ = false;
  std::atomic<bool> deadline_reported_{false};

  std::shared_ptr<runtime::Writer<geometry_msgs::msg::WrenchStampedPubSubType>> wrench_writer_;
  std::shared_ptr<runtime::Writer<geometry_msgs::msg::WrenchStampedPubSubType>> world_writer_;
  std::shared_ptr<runtime::Writer<ajar::msg::WrenchStatusPubSubType>> status_writer_;
  std::shared_ptr<runtime::Reader<device::msg::RawWrenchPubSubType>> raw_reader_;
  std::shared_ptr<runtime::Reader<ajar::msg::GripperPosePubSubType>> pose_reader_;
  std::shared_ptr<runtime::Reader<ajar::msg::TriggerPubSubType>> tare_reader_;
  std::unique_ptr<WrenchDevice> device_;
  double device_rate_hz_ = 1000.0;
  std::chrono::milliseconds device_timeout_{100};
  std::thread device_thread_;
  std::mutex device_mutex_;
  std::condition_variable device_cv_;
  std::atomic<bool> device_stop_{false};
  runtime::Time last_sample_{};  // the Clock at the latest device sample (device thread only)
  bool have_sample_ = false;
};

}  // namespace ajar::ft_sensor
