// The planner node: binds the door-opening state machine (ajar/planner/planner.hpp) to the bus.
// Its step runs in a periodic loop at PlannerParameters.loop_rate_hz (default 50 Hz) on the
// deployment's Clock (wall or sim); reader callbacks only store the latest sample.
//
// Subscribes (default QoS profile in brackets; the deployment may rebind):
//   task/goal              ajar::msg::TaskGoal         [event]  a new task (replaces the running one)
//   door/observation       ajar::msg::DoorObservation  [state]  perception's door and handle, in W
//   door/motion            ajar::msg::DoorMotion       [sensor] moved scan points vs the reference
//   tactile/features       ajar::msg::TactileFeatures  [sensor] finger totals [N], theta/phi/rho [rad]
//   ft/wrench_world        geometry_msgs::WrenchStamped [sensor_1khz_owned] on the gripper, in W, torque
//                                                      about the sensor origin
//   arm/gripper_pose       ajar::msg::GripperPose      [state]  measured TCP pose X_WG in W (arm driver)
//   task/event             ajar::msg::SemanticEvent    [event]  the monitor's exceptions for this task
// Publishes:
//   arm/equilibrium_point  ajar::msg::EquilibriumPoint [command] every loop step while a task runs
//                          (and after it, holding the last point); mode HOLD while arm/gripper_pose
//                          or (in contact phases) ft/wrench_world is older than input_timeout
//   gripper/cmd            device::msg::GripperCommand [command] when the core changes it
//   base/cmd_vel           device::msg::BaseVelocity   [command] while the base moves
//   task/status            ajar::msg::TaskStatus       [state]   every loop step while a task exists
//   door/motion_reference  ajar::msg::Trigger          [trigger] before twisting a lever (seed 001)
//   task/goal              ajar::msg::TaskGoal         [event]   the task from designated_point_W,
//                          so perception sees the designated point (the planner ignores its echo)
// Files: PlannerParameters.knowledge_base (protobuf binary KnowledgeBase, relative to the
// deployment): its prior knowledge orders the variants; each attempt's result is written back.
// Restarted by the launch (NodeContext::restarts() > 0) with a task in its parameters: that task
// is reported FAILED with outcome COMPONENT_LOST and not run again (its progress died with the
// previous process); no equilibrium point is sent, the arm keeps holding. A task/goal starts anew.
// Exit (exit_when_done): 0 when the task is DONE with outcome "success", 3 otherwise, after the
// monitor's verdict on task/event or exit_grace seconds of the node's clock.
#pragma once

#include <atomic>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "ajar/DoorMotionPubSubTypes.h"
#include "ajar/DoorObservationPubSubTypes.h"
#include "ajar/EquilibriumPointPubSubTypes.h"
#include "ajar/GripperPosePubSubTypes.h"
#include "ajar/SemanticEventPubSubTypes.h"
#include "ajar/TactileFeaturesPubSubTypes.h"
#include "ajar/TaskGoalPubSubTypes.h"
#include "ajar/TaskStatusPubSubTypes.h"
#include "ajar/TriggerPubSubTypes.h"
#include "ajar/planner/knowledge_patterns.hpp"
#include "ajar/planner/planner.hpp"
#include "ajar/runtime/node.hpp"
#include "device/BaseVelocityPubSubTypes.h"
#include "device/GripperCommandPubSubTypes.h"
#include "geometry_msgs/WrenchStampedPubSubTypes.h"

namespace ajar::planner {

class PlannerNode final : public runtime::Node {
 public:
  explicit PlannerNode(runtime::NodeContext& ctx);

 private:
  void step(runtime::Time now, runtime::Duration period);
  void publish_outputs(const Outputs& out, runtime::Time now, bool hold);
  void publish_goal(const Goal& g, runtime::Time now);
  void on_goal(const ajar::msg::TaskGoal& g);
  // True (and a throttled warning naming topic and field) when `field` names a non-finite value.
  bool refused(const char* topic, const std::string& field);
  std::atomic<uint64_t> refused_samples_{0};
  void on_event(const ajar::msg::SemanticEvent& e);
  double now_s() { return runtime::to_seconds(ctx_.clock().now()); }

  PlannerSettings settings_;
  std::unique_ptr<Planner> planner_;
  KnowledgeBasePatterns* knowledge_ = nullptr;  // owned by planner_ when a knowledge base is set
  double input_timeout_ = 0.25;
  double exit_grace_ = 2.0;
  std::string start_task_id_;
  Direction start_direction_ = Direction::kAuto;
  bool start_sent_ = false;

  std::shared_ptr<runtime::Writer<ajar::msg::EquilibriumPointPubSubType>> ep_writer_;
  std::shared_ptr<runtime::Writer<device::msg::GripperCommandPubSubType>> gripper_writer_;
  std::shared_ptr<runtime::Writer<device::msg::BaseVelocityPubSubType>> base_writer_;
  std::shared_ptr<runtime::Writer<ajar::msg::TaskStatusPubSubType>> status_writer_;
  std::shared_ptr<runtime::Writer<ajar::msg::TriggerPubSubType>> reference_writer_;
  std::shared_ptr<runtime::Writer<ajar::msg::TaskGoalPubSubType>> goal_writer_;
  std::shared_ptr<runtime::ReaderBase> goal_reader_, observation_reader_, motion_reader_,
      tactile_reader_, wrench_reader_, gripper_reader_, event_reader_;

  // Latest inputs from the listener threads, with their arrival time on the node's clock [s].
  std::mutex mutex_;
  std::optional<Goal> pending_goal_;
  std::string pending_goal_error_;
  std::optional<DoorView> observation_;
  std::optional<MotionView> motion_;
  std::optional<TactileView> tactile_;
  std::optional<WrenchView> wrench_;
  std::optional<GripperView> gripper_;
  double tactile_at_ = -1.0, wrench_at_ = -1.0, gripper_at_ = -1.0;
  std::deque<ajar::msg::SemanticEvent> events_;
  std::string task_id_;  // of the task the core runs (events and goal echoes are matched on it)

  // Loop thread only.
  bool holding_ = false;
  double task_start_ = 0.0;
  double op_peak_force_ = 0.0;  // largest |F| since the last sub-operation change [N]
  std::optional<Status> lost_task_;  // the task a restarted planner reported lost (see the header)
  bool finished_ = false;
  double finished_at_ = 0.0;
  bool verdict_seen_ = false;
  std::string verdict_;
  bool exit_sent_ = false;
};

}  // namespace ajar::planner
