// The monitor node: binds the semantic monitor core (ajar/monitor/monitor.hpp) to the bus. Its
// step runs in a periodic loop at 100 Hz on the deployment's Clock (wall or sim).
//
// Subscribes (default QoS profile in brackets; the deployment may rebind):
//   task/status            ajar::msg::TaskStatus        [state]       the planner's phase, variant, travel
//   tactile/features       ajar::msg::TactileFeatures   [sensor]      finger totals [N] (SLIP)
//   ft/wrench_world        geometry_msgs::WrenchStamped [sensor_1khz_owned] |F| [N], the peak between steps
//   door/motion            ajar::msg::DoorMotion        [sensor]      moved scan points
//   arm/gripper_pose       ajar::msg::GripperPose       [state]       arrival only (the arm is alive)
//   arm/equilibrium_point  ajar::msg::EquilibriumPoint  [command]     liveliness of the planner only
// Publishes:
//   task/event             ajar::msg::SemanticEvent     [event]       exceptions and the verdict, each
//                          with its evidence (thresholds and the values that crossed them)
// SENSOR_LOST: a sensor stream silent for sensor_deadline on the node's clock while a task runs;
// the readers' DDS deadline misses are logged with the stream so the cause is visible.
//   camera/scan            sensor_msgs::LaserScan       [sensor]      liveliness of the camera only
// COMPONENT_LOST: the planner's arm/equilibrium_point writer lost its liveliness, or a writer the
// task depends on (task/status, arm/gripper_pose, sensors, door/motion, camera/scan) disappeared
// or was replaced during a task. Replaced: a writer of a new GUID while the known one is still
// matched, i.e. its component died without leaving and was restarted (a SIGKILLed participant
// stays matched until its lease, 20 s by default, ends; the restart is seen as soon as the new one
// is matched; in lockstep the world pauses while it is gone, so the monitor's next step is at the
// same sim time). A writer that left cleanly before a new one came (a swap) is not a loss; nor is
// a restart that took longer than the lease (not seen: the old writer is gone by then).
// A monitor restarted by the launch (NodeContext::restarts() > 0) has not watched the task
// meanwhile: it reports COMPONENT_LOST naming itself on the first active task it sees.
// Announced changes are not losses (README "Swapping components and standby drivers"):
//   launch/events          ajar::msg::LaunchEvent       [event]       SWAP (`ajar swap X --with Y`)
//                          or TAKEOVER (a standby Y of X took over): for kHandoverWindow of the
//                          node's clock the streams of X's kind (the label's "(kind)") may change
//                          writers, be left or replaced, without a COMPONENT_LOST; logged instead.
//                          In lockstep the world waits while Y starts, so the change comes within
//                          the window in sim time whatever the wall time.
#pragma once

#include <atomic>
#include <memory>
#include <mutex>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "ajar/DoorMotionPubSubTypes.h"
#include "ajar/EquilibriumPointPubSubTypes.h"
#include "ajar/GripperPosePubSubTypes.h"
#include "ajar/LaunchEventPubSubTypes.h"
#include "ajar/SemanticEventPubSubTypes.h"
#include "ajar/TactileFeaturesPubSubTypes.h"
#include "ajar/TaskStatusPubSubTypes.h"
#include "ajar/monitor/monitor.hpp"
#include "ajar/runtime/node.hpp"
#include "geometry_msgs/WrenchStampedPubSubTypes.h"
#include "sensor_msgs/LaserScanPubSubTypes.h"

namespace ajar::monitor {

class MonitorNode final : public runtime::Node {
 public:
  explicit MonitorNode(runtime::NodeContext& ctx);

 private:
  struct Watched {
    std::string label;  // "task/status (planner)"
    std::shared_ptr<runtime::ReaderBase> reader;
    size_t peak_matched = 0;
    std::set<runtime::Guid> writers;  // writers seen during the current task
  };
  void step(runtime::Time now);
  void on_launch_event(const ajar::msg::LaunchEvent& e);
  static constexpr double kHandoverWindow = 2.0;  // [s] of the node's clock
  void publish(const Event& e, runtime::Time now);
  double now_s() { return runtime::to_seconds(ctx_.clock().now()); }

  std::unique_ptr<Monitor> monitor_;
  std::shared_ptr<runtime::Writer<ajar::msg::SemanticEventPubSubType>> event_writer_;
  std::shared_ptr<runtime::ReaderBase> status_reader_, tactile_reader_, wrench_reader_, motion_reader_,
      gripper_reader_, ep_reader_, scan_reader_;
  std::vector<Watched> watched_;
  std::shared_ptr<runtime::ReaderBase> launch_reader_;
  std::map<std::string, std::pair<double, std::string>> handover_;  // kind -> (until [s], what was announced)

  std::mutex mutex_;
  std::optional<TaskView> status_;
  std::optional<double> force_a_, force_b_, force_;
  double force_peak_ = 0.0;
  bool motion_valid_ = false;
  uint32_t moved_points_ = 0;
  uint32_t receded_points_ = 0;
  double last_tactile_ = -1.0, last_wrench_ = -1.0, last_gripper_ = -1.0;
  std::vector<std::string> liveliness_lost_;
  bool task_active_ = false;
  bool restart_reported_ = false;  // a restarted monitor's own COMPONENT_LOST went out
  bool tactile_missed_ = false, wrench_missed_ = false;
};

}  // namespace ajar::monitor
