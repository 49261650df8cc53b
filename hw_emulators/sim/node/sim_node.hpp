// The `sim` component: the emulated world on the bus, playing the device end of every hw/* link.
//
// Publishes (default QoS profile in brackets; deployments may rebind):
//   hw/arm/state      device::msg::ArmState     1 kHz, step counter   [control_fast]
//   hw/ft/raw         device::msg::RawWrench    1 kHz, in S, weight + bias + noise  [sensor_1khz]
//   hw/tactile/raw    device::msg::TactileRaw   world's tactile_rate_hz (100)  [sensor]
//   hw/gripper/state  device::msg::GripperState world's gripper_rate_hz (100)  [sensor]
//   hw/kinect/frame   device::msg::KinectFrame  world's kinect.rate_hz (30), depth mm  [camera_frame]
//   sim/truth         ajar::msg::SimTruth       world's truth_rate_hz (100), tests only  [sensor]
//   clock             rosgraph_msgs::msg::Clock every clock_every_steps (1) steps, lockstep only
//                     [clock_fast]
// Subscribes:
//   hw/arm/torque_cmd device::msg::ArmTorqueCommand  [control_fast]
//   hw/gripper/cmd    device::msg::GripperCommand    [command]
//   hw/base/cmd_vel   device::msg::BaseVelocity      [command] (robots with a base)
//
// Lockstep (SimParameters.lockstep): publish clock and the step-k state, wait for the torque
// command with step == k, apply it, mj_step, k + 1. Stamps are sim time k * timestep. A Kinect
// frame exposed at step k is published one frame period later in sim time (the render runs on
// its own thread meanwhile), so the same world and seed give the same samples.
// Speed: the step runs on the DDS thread that delivers the answer (no hand-off to another thread:
// on this VM a thread wake-up costs as much as the physics step), and the per-step samples are
// member objects filled in place (a generated message's constructor registers its type object,
// a map lookup under a lock each time). The default profiles "control_fast" / "clock_fast"
// (deployments/qos/ajar_qos.xml) write reliably and read best effort with data sharing, so the
// state/answer pair travels without acknowledgements. A watchdog thread publishes the state and
// the clock of a step again when it is not answered within resend_after_ms (a best-effort reader
// may have missed it, or the driver is not matched yet).
// lockstep_max_real_time_factor caps the pace (only the arm driver gates the world: a component
// that reacts on wall time falls behind in sim time when the world runs fast).
// Real time: steps paced by the wall clock (times real_time_factor) with the latest command.
#pragma once

#include <array>
#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "ajar/runtime/node.hpp"
#include "ajar/sim/world.hpp"
#include "device/ArmStatePubSubTypes.h"
#include "device/ArmTorqueCommandPubSubTypes.h"
#include "device/BaseVelocityPubSubTypes.h"
#include "device/GripperCommandPubSubTypes.h"
#include "device/GripperStatePubSubTypes.h"
#include "device/RawWrenchPubSubTypes.h"
#include "device/TactileRawPubSubTypes.h"
#include "ajar/SimTruthPubSubTypes.h"
#include "rosgraph_msgs/ClockPubSubTypes.h"

namespace ajar::sim {

class KinectPublisher;

class SimNode : public ajar::runtime::Node {
 public:
  explicit SimNode(ajar::runtime::NodeContext& ctx);
  ~SimNode() override;
  void on_activate() override;
  void on_deactivate() override;

 private:
  void run_real_time();
  void run_lockstep_watchdog();
  void on_torque_command(const device::msg::ArmTorqueCommand& m);
  // Lockstep, under mutex_: publish the clock and every sample of the current step.
  void publish_step_locked();
  void publish_state(const builtin_interfaces::msg::Time& t, uint64_t k);
  void publish_samples(ajar::runtime::Time stamp);
  void apply_pending_commands_locked();
  ajar::runtime::Time sim_stamp() const;

  ajar::config::SimParameters params_;
  std::unique_ptr<World> world_;
  std::unique_ptr<KinectPublisher> kinect_;
  uint64_t tactile_every_ = 10, gripper_every_ = 10, truth_every_ = 10, kinect_every_ = 33, clock_every_ = 1;

  std::shared_ptr<ajar::runtime::Writer<device::msg::ArmStatePubSubType>> arm_state_;
  std::shared_ptr<ajar::runtime::Writer<device::msg::RawWrenchPubSubType>> ft_;
  std::shared_ptr<ajar::runtime::Writer<device::msg::TactileRawPubSubType>> tactile_;
  std::shared_ptr<ajar::runtime::Writer<device::msg::GripperStatePubSubType>> gripper_state_;
  std::shared_ptr<ajar::runtime::Writer<ajar::msg::SimTruthPubSubType>> truth_;
  std::shared_ptr<ajar::runtime::Writer<rosgraph_msgs::msg::ClockPubSubType>> clock_;
  std::shared_ptr<ajar::runtime::Reader<device::msg::ArmTorqueCommandPubSubType>> torque_cmd_;
  std::shared_ptr<ajar::runtime::Reader<device::msg::GripperCommandPubSubType>> gripper_cmd_;
  std::shared_ptr<ajar::runtime::Reader<device::msg::BaseVelocityPubSubType>> base_cmd_;

  // Commands from DDS listener threads. Lockstep: the world itself is stepped under this mutex
  // (by the torque command's listener, or the watchdog's resend); real time: taken by the
  // physics thread.
  std::mutex mutex_;
  std::condition_variable cv_;
  std::optional<device::msg::ArmTorqueCommand> torque_;  // latest
  std::chrono::steady_clock::time_point torque_received_;
  std::optional<GripperCommandSpec> gripper_pending_;
  std::optional<std::array<double, 3>> base_pending_;
  bool lockstep_started_ = false;  // the state of step_count() is out, an answer may step
  uint64_t answered_ = 0;          // lockstep steps taken (the watchdog sees progress)
  double max_rtf_ = 0;             // SimParameters.lockstep_max_real_time_factor
  std::chrono::steady_clock::time_point lockstep_start_;

  // Per-step samples, filled in place (see the header comment).
  device::msg::ArmState state_msg_;
  device::msg::RawWrench ft_msg_;
  rosgraph_msgs::msg::Clock clock_msg_;

  std::atomic<bool> stop_{false};
  std::thread physics_;
  uint32_t ft_seq_ = 0, tactile_seq_ = 0;
  bool warned_stale_ = false;
};

}  // namespace ajar::sim
