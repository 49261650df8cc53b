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
// Subscribes, lockstep only:
//   sim/lockstep      ajar::msg::LockstepReport  every sim-time component's progress  [lockstep]
//
// Lockstep (SimParameters.lockstep): every sim-time component of the deployment is in the world's
// lockstep (ajar/sim/lockstep_barrier.hpp): step k publishes the clock t = k * dt when a
// component's periodic step or timer is due (or every clock_every_steps), waits until those have
// run and everything they published has been taken, then publishes the samples of step k, waits
// for the arm driver's torque command with step == k and until everything has been taken again,
// applies the commands and steps. So the same world and seed give the same run however loaded the
// machine is. One thread does the stepping; DDS callbacks only note what arrived and wake it.
// A Kinect frame exposed at step k is published one frame period later in sim time (the render
// runs on its own thread meanwhile). The state (and the clock) of a step that stays unanswered for
// resend_after_ms (wall) is published again (a best-effort reader may have missed it). When no
// progress comes for lockstep_timeout seconds (wall), the world logs whom it waits for, by name,
// and exits with a failure, which fails the launch.
// A member that dies (kill -9, a crash) pauses the world: its last report stays in the barrier,
// so the world does not step, and nothing moves in the emulated world, the arm included (as on
// its brakes), until the launch has restarted it (RestartPolicy) and the new process reports: its
// report replaces the old one (the barrier keeps one per name) and the world goes on at the same
// sim time, logging "rejoined". A member that does not come back within lockstep_timeout ends the
// run as above; the launch ends it sooner when the policy allows no restart (README "Faults").
// lockstep_max_real_time_factor caps the pace (for a component outside the lockstep that reacts
// on wall time, such as a test that plays the planner).
// Real time: steps paced by the wall clock (times real_time_factor) with the latest command.
#pragma once

#include <array>
#include <atomic>
#include <condition_variable>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <thread>

#include "ajar/LaunchEventPubSubTypes.h"
#include "ajar/LockstepReportPubSubTypes.h"
#include "ajar/runtime/node.hpp"
#include "ajar/sim/lockstep_barrier.hpp"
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
  void run_lockstep();
  void on_torque_command(const device::msg::ArmTorqueCommand& m);
  void on_lockstep_report(const ajar::msg::LockstepReport& m);
  void on_launch_event(const ajar::msg::LaunchEvent& e);
  void wake_stepper();
  // Lockstep, under mutex_: one half step if the barrier lets it (returns whether it moved).
  bool advance_locked();
  void publish_clock_locked(bool always);
  void resend_clock_locked();
  std::vector<std::string> lockstep_components() const;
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
  std::shared_ptr<ajar::runtime::Reader<ajar::msg::LockstepReportPubSubType>> reports_;
  std::shared_ptr<ajar::runtime::Reader<ajar::msg::LaunchEventPubSubType>> launch_events_;

  // Commands from DDS listener threads, and the world itself: stepped under this mutex by the
  // lockstep stepper thread, or by the real-time physics thread.
  std::mutex mutex_;
  std::optional<device::msg::ArmTorqueCommand> torque_;  // latest
  std::chrono::steady_clock::time_point torque_received_;
  std::optional<GripperCommandSpec> gripper_pending_;
  std::optional<std::array<double, 3>> base_pending_;
  // Lockstep, under mutex_.
  enum class Half { kClock, kSamples };  // what of the current step is out
  Half half_ = Half::kClock;
  std::unique_ptr<LockstepBarrier> barrier_;
  std::set<std::string> reported_;  // components heard from (logged once each)
  struct Process {
    std::array<uint8_t, 12> prefix;                   // GUID prefix of its endpoints
    std::chrono::steady_clock::time_point last_report;
  };
  std::map<std::string, Process> processes_;  // member -> the process that reports for it
  bool answered_step_ = false;     // the torque command of the current step arrived
  std::mutex events_mutex_;        // guards events_ only (see wake_stepper)
  std::condition_variable events_cv_;
  uint64_t events_ = 0;            // reports, answers and local progress seen (wakes the stepper)
  uint64_t answered_ = 0;          // lockstep steps taken
  uint64_t clock_sent_step_ = UINT64_MAX;  // the last step whose clock went out
  // The last clock sent: what a resend repeats. Resending the current step's time instead would
  // move the components' clocks to a time they see only when the machine is slow (issue 10).
  ajar::runtime::Time clock_sent_{};
  double lockstep_timeout_ = 60;   // [s] wall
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
