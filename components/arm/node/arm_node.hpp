// The arm driver node: binds ArmController (the EPC core) to the bus.
//
// Device side:
//   in  hw/arm/state        device::msg::ArmState, 1 kHz ["control_fast"]; each sample is answered
//   out hw/arm/torque_cmd   at once with device::msg::ArmTorqueCommand carrying the same `step`
//                           ["control_fast"] (lockstep protocol: the world advances on the answer).
//                           tau [N m] to APPLY = G(q) + alpha (-Kp (q - q_eq) - Kd qdot).
//   out hw/gripper/cmd      device::msg::GripperCommand, limited ["command"]; sent on each planner
//                           command and repeated at 50 Hz (a device can tell a dead driver).
//   in  hw/gripper/state    device::msg::GripperState ["sensor"].
//   out hw/base/cmd_vel     device::msg::BaseVelocity at 50 Hz ["command"], with a base only.
// Planner side (QoS "command": reliable, deadline 500 ms, liveliness):
//   in  arm/equilibrium_point  ajar::msg::EquilibriumPoint, X_WG in W, TRACK / HOLD, 10-100 Hz.
//                              Lost liveliness holds; a missed DDS deadline holds on wall time
//                              (on sim time only command_timeout, in sim seconds, counts).
//   in  gripper/cmd            device::msg::GripperCommand.
//   in  base/cmd_vel           device::msg::BaseVelocity (base frame B).
// Outputs (QoS "state": reliable, transient local, keep last 1), at publish_rate_hz (100):
//   out arm/joint_states   sensor_msgs::msg::JointState (names from the robot model, effort =
//                          measured torque).
//   out arm/gripper_pose   ajar::msg::GripperPose: measured X_WG (FK), equilibrium X_WG_eq,
//                          gripper width [m] and force [N]; frame_id "world".
// Time: the state's stamp (the device's clock: sim time in emulation), or the node's Clock when
// a device sends no stamps. Everything runs in the state callback, so a step is deterministic.
// Nonsense from the device (README "Faults"): a state of the wrong size, non-finite or out of
// range is answered with the last torque (ArmController::step); stamps going back restart from
// the measured pose (a hold). A flood (stamped states faster than kControlRateHz, e.g. 10x): the
// controller steps on a state at least 0.75 ms after the one it last stepped on
// (ajar/runtime/stream_guard.hpp), the states in between are answered at once with the last torque
// and their own step (the lockstep world waits for every answer), so q_eq moves at most 4/3 of
// max_joint_step per 1 ms; counted and logged (the first, then every 1000th). A world stepping
// faster than 1.33 kHz is such a flood.
#pragma once

#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "ajar/arm/arm_config.hpp"
#include "ajar/runtime/node.hpp"
#include "ajar/runtime/sample_hold.hpp"
#include "ajar/runtime/stream_guard.hpp"
#include "ajar/EquilibriumPointPubSubTypes.h"
#include "ajar/GripperPosePubSubTypes.h"
#include "device/ArmStatePubSubTypes.h"
#include "device/ArmTorqueCommandPubSubTypes.h"
#include "device/BaseVelocityPubSubTypes.h"
#include "device/GripperCommandPubSubTypes.h"
#include "device/GripperStatePubSubTypes.h"
#include "sensor_msgs/JointStatePubSubTypes.h"

namespace ajar::arm {

class ArmNode : public ajar::runtime::Node {
 public:
  explicit ArmNode(ajar::runtime::NodeContext& ctx);
  void on_activate() override;

 private:
  void on_state(const device::msg::ArmState& s);
  void on_equilibrium_point(const ajar::msg::EquilibriumPoint& ep);
  void on_gripper_command(const device::msg::GripperCommand& c);
  void publish_outputs(const device::msg::ArmState& s, const ArmStepOutput& out, double now);
  void log_events();

  ArmConfig config_;
  std::unique_ptr<ArmController> controller_;
  bool has_base_ = false;

  std::shared_ptr<ajar::runtime::Writer<device::msg::ArmTorqueCommandPubSubType>> torque_writer_;
  device::msg::ArmTorqueCommand torque_msg_;  // the lockstep answer, reused (control_mutex_)
  bool answered_any_ = false;  // torque_msg_ holds the answer to the step it names
  static constexpr double kControlRateHz = 1000.0;  // the EPC loop's rate (iiwa FRI, the world's 1 ms step)
  runtime::StreamGuard state_guard_{kControlRateHz};  // stamped states only; under control_mutex_
  std::shared_ptr<ajar::runtime::Writer<sensor_msgs::msg::JointStatePubSubType>> joint_state_writer_;
  std::shared_ptr<ajar::runtime::Writer<ajar::msg::GripperPosePubSubType>> gripper_pose_writer_;
  std::shared_ptr<ajar::runtime::Writer<device::msg::GripperCommandPubSubType>> gripper_writer_;
  std::shared_ptr<ajar::runtime::Writer<device::msg::BaseVelocityPubSubType>> base_writer_;
  std::shared_ptr<ajar::runtime::ReaderBase> state_reader_, ep_reader_, gripper_cmd_reader_,
      gripper_state_reader_, base_reader_;

  // Inbox from the planner-side listener threads, drained at the next control step.
  std::mutex inbox_mutex_;
  std::optional<EquilibriumCommand> pending_ep_;
  std::string pending_lost_;
  std::optional<BaseVelocityValues> pending_base_;
  std::optional<device::msg::GripperCommand> last_gripper_cmd_;
  struct GripperReading {
    double width = 0, force = 0;
  };
  // hw/gripper/state by stamp: a state at t reports the gripper as of before t (sample_hold.hpp).
  runtime::SampleHold<GripperReading> gripper_states_;

  // Control-step state (state callback only, under control_mutex_).
  std::mutex control_mutex_;
  std::unique_ptr<BaseCommandLimiter> base_limiter_;
  std::vector<std::string> joint_names_;
  bool have_last_ = false;
  double last_now_ = 0, next_publish_ = 0, next_slow_ = 0;
  uint64_t steps_ = 0, rejected_eps_ = 0;
};

}  // namespace ajar::arm
