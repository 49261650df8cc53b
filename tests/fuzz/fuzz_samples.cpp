// libFuzzer target for the components' handling of incoming samples: planner, monitor, arm,
// F/T sensor and tactile, fed from bytes as their DDS readers are (the generated Fast DDS type
// support decodes each sample, with random sizes of strings and sequences and random values,
// NaN and infinities included). What each node does on a sample is replayed without DDS, with
// the node's own conversion functions and cores (planner/node/convert.cpp, monitor/node/
// convert.cpp, arm/node/arm_messages.cpp and command_limits, ft_sensor processor, tactile
// processor), the node glue being the few lines of each *_node.cpp quoted below.
// Findings (abort with a message): a crash, a sanitizer report, or a non-finite value in what
// reaches the arm or the robot: the planner's equilibrium point, stiffness, gripper and base
// commands, the arm's joint torques, the F/T wrench and tactile features the planner reads.
//
// Input: a stream of records [topic: 1 byte][length: uint16 LE][CDR sample, header included];
// each record advances the harness clock by 10 ms and steps planner and monitor (their 100 Hz
// loops), the arm steps on each hw/arm/state. Seeds: a stream of a door opening's inputs and one
// record of each type (fuzz_samples_seeds.cpp).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fuzz_samples.hpp"

#include "ajar/DoorMotionPubSubTypes.h"
#include "ajar/DoorObservationPubSubTypes.h"
#include "ajar/EquilibriumPointPubSubTypes.h"
#include "ajar/GripperPosePubSubTypes.h"
#include "ajar/SemanticEventPubSubTypes.h"
#include "ajar/TactileFeaturesPubSubTypes.h"
#include "ajar/TaskGoalPubSubTypes.h"
#include "ajar/TaskStatusPubSubTypes.h"
#include "ajar/TriggerPubSubTypes.h"
#include "device/ArmStatePubSubTypes.h"
#include "device/BaseVelocityPubSubTypes.h"
#include "device/GripperCommandPubSubTypes.h"
#include "device/GripperStatePubSubTypes.h"
#include "device/RawWrenchPubSubTypes.h"
#include "device/TactileRawPubSubTypes.h"
#include "geometry_msgs/WrenchStampedPubSubTypes.h"
#include "ajar/arm/arm_config.hpp"
#include "ajar/arm/arm_controller.hpp"
#include "ajar/arm/command_limits.hpp"
#include "ajar/ft_sensor/config.hpp"
#include "ajar/ft_sensor/processor.hpp"
#include "ajar/monitor/monitor.hpp"
#include "ajar/planner/planner.hpp"
#include "ajar/runtime/time.hpp"
#include "ajar/sim/world_file.hpp"
#include "ajar/tactile/config.hpp"
#include "ajar/tactile/features.hpp"
#include "ajar/task/vocabulary_idl.hpp"
#include "arm_messages.hpp"
#include "monitor/node/convert.hpp"
#include "planner/node/convert.hpp"
#include "fuzz_types.hpp"

#ifndef AJAR_SOURCE_DIR
#error "AJAR_SOURCE_DIR (the source tree, for the robot model) must be defined"
#endif

namespace ajar::fuzz {
namespace {

[[noreturn]] void finding(const std::string& what) {
  std::fprintf(stderr, "fuzz_samples finding: %s\n", what.c_str());
  std::abort();
}

bool finite(double v) { return std::isfinite(v); }
template <class Range>
bool all_finite(const Range& r) {
  for (double v : r) if (!std::isfinite(v)) return false;
  return true;
}

const ajar::config::RobotModel& robot_model() {
  static const ajar::config::RobotModel model = ajar::sim::load_robot(AJAR_SOURCE_DIR "/deployments/robots/iiwa14.pbtxt");
  return model;
}

double seconds(const builtin_interfaces::msg::Time& t) { return runtime::to_seconds(runtime::from_msg(t)); }
bool unstamped(const builtin_interfaces::msg::Time& t) { return t.sec() == 0 && t.nanosec() == 0; }

// The five components with default parameters, as a deployment without parameters starts them.
class Components {
 public:
  Components()
      : planner_(planner_settings()),
        monitor_(monitor_settings()),
        arm_config_(arm::resolve_arm_config({}, robot_model())),
        arm_(robot_model(), arm_config_.settings),
        ft_(ft_sensor::ft_config_from_parameters({})),
        tactile_(tactile::tactile_config_from_parameters({})) {}

  void on_record(uint8_t topic, const uint8_t* data, size_t size) {
    t_ += 0.01;
    switch (topic % kTopicCount) {
      case kTaskGoal: {  // planner_node.cpp on_goal
        ajar::msg::TaskGoal g;
        if (!deserialize<ajar::msg::TaskGoalPubSubType>(data, size, g)) break;
        planner::Goal goal;
        std::string error;
        if (planner::from_msg(g, planner::Strategy::kFused, goal, error)) pending_goal_ = goal;
        break;
      }
      case kDoorObservation: {
        ajar::msg::DoorObservation o;
        if (deserialize<ajar::msg::DoorObservationPubSubType>(data, size, o) && planner::non_finite_field(o).empty())
          observation_ = planner::from_msg(o);
        break;
      }
      case kDoorMotion: {
        ajar::msg::DoorMotion m;
        if (!deserialize<ajar::msg::DoorMotionPubSubType>(data, size, m)) break;
        motion_ = planner::from_msg(m);
        monitor_in_.motion_valid = m.reference_valid();  // monitor_node.cpp
        monitor_in_.moved_points = m.moved_points();
        monitor_in_.receded_points = m.receded_points();
        break;
      }
      case kTactileFeatures: {
        ajar::msg::TactileFeatures f;
        if (!deserialize<ajar::msg::TactileFeaturesPubSubType>(data, size, f)) break;
        if (planner::non_finite_field(f).empty()) tactile_view_ = planner::from_msg(f);  // planner_node.cpp refused()
        monitor_in_.force_a = f.total_force_a();
        monitor_in_.force_b = f.total_force_b();
        monitor_in_.last_tactile = t_;
        break;
      }
      case kWrenchWorld: {
        geometry_msgs::msg::WrenchStamped w;
        if (!deserialize<geometry_msgs::msg::WrenchStampedPubSubType>(data, size, w)) break;
        if (planner::non_finite_field(w).empty()) wrench_ = planner::from_msg(w);
        const auto& f = w.wrench().force();
        const double n = std::sqrt(f.x() * f.x() + f.y() * f.y() + f.z() * f.z());
        monitor_in_.force = n;
        monitor_in_.force_peak = std::max(monitor_in_.force_peak, n);
        monitor_in_.last_wrench = t_;
        break;
      }
      case kGripperPose: {
        ajar::msg::GripperPose g;
        if (!deserialize<ajar::msg::GripperPosePubSubType>(data, size, g)) break;
        if (planner::non_finite_field(g).empty()) gripper_ = planner::from_msg(g);
        monitor_in_.last_gripper = t_;
        on_ft_pose(g);
        break;
      }
      case kSemanticEvent: {  // planner_node.cpp step: events of the running task
        ajar::msg::SemanticEvent e;
        if (!deserialize<ajar::msg::SemanticEventPubSubType>(data, size, e)) break;
        task::EventKind kind;
        if (task::event_kind_from_wire(e.kind(), kind) && !task::is_verdict(kind)) events_.push_back(kind);
        break;
      }
      case kTaskStatus: {
        ajar::msg::TaskStatus s;
        if (deserialize<ajar::msg::TaskStatusPubSubType>(data, size, s)) monitor_in_.status = monitor::from_msg(s);
        break;
      }
      case kEquilibriumPoint: {  // arm_node.cpp on_equilibrium_point
        ajar::msg::EquilibriumPoint ep;
        if (!deserialize<ajar::msg::EquilibriumPointPubSubType>(data, size, ep)) break;
        if (const auto cmd = arm::equilibrium_command_from_msg(ep, nullptr)) pending_ep_ = *cmd;
        break;
      }
      case kGripperCommand: {  // arm_node.cpp on_gripper_command
        device::msg::GripperCommand g;
        if (!deserialize<device::msg::GripperCommandPubSubType>(data, size, g)) break;
        check_gripper_command({g.mode(), g.width(), g.speed(), g.max_force()}, "gripper/cmd");
        break;
      }
      case kBaseVelocity: {
        device::msg::BaseVelocity v;
        if (!deserialize<device::msg::BaseVelocityPubSubType>(data, size, v)) break;
        arm::BaseCommandLimiter limiter(arm_config_.base);
        limiter.on_command({v.vx(), v.vy(), v.wz()}, t_);
        const arm::BaseVelocityValues out = limiter.update(t_ + 0.02, 0.02);
        if (!finite(out.vx) || !finite(out.vy) || !finite(out.wz)) finding("hw/base/cmd_vel not finite from base/cmd_vel");
        break;
      }
      case kArmState: {
        device::msg::ArmState s;
        if (deserialize<device::msg::ArmStatePubSubType>(data, size, s)) on_arm_state(s);
        break;
      }
      case kGripperState: {  // tactile_node.cpp: the finger distance h
        device::msg::GripperState s;
        if (!deserialize<device::msg::GripperStatePubSubType>(data, size, s)) break;
        finger_distance_ = std::isfinite(s.width()) && s.width() > 0.0 ? s.width() : 0.0;
        break;
      }
      case kRawWrench: {
        device::msg::RawWrench r;
        if (deserialize<device::msg::RawWrenchPubSubType>(data, size, r)) on_raw_wrench(r);
        break;
      }
      case kTactileRaw: {
        device::msg::TactileRaw r;
        if (!deserialize<device::msg::TactileRawPubSubType>(data, size, r)) break;
        tactile_.process(r.counts(), finger_distance_, frame_, features_);
        check_tactile();
        break;
      }
      default: {  // kTare: ft_sensor_node.cpp on_tare
        ajar::msg::Trigger trigger;
        if (!deserialize<ajar::msg::TriggerPubSubType>(data, size, trigger)) break;
        if (trigger.request().empty() || trigger.request() == "tare") ft_.request_tare();
        else if (trigger.request() == "clear") ft_.clear_tare();
        break;
      }
    }
    step();
  }

 private:
  static planner::PlannerSettings planner_settings() {
    planner::PlannerSettings s;
    std::string error;
    if (!planner::resolve_settings({}, s, error)) finding("default planner parameters rejected: " + error);
    return s;
  }
  static monitor::MonitorSettings monitor_settings() {
    monitor::MonitorSettings s;
    std::string error;
    if (!monitor::resolve_settings({}, s, error)) finding("default monitor parameters rejected: " + error);
    return s;
  }

  // planner_node.cpp step and publish_outputs, then the arm's reading of them.
  void step() {
    planner::Inputs in;
    in.goal = pending_goal_;
    pending_goal_.reset();
    in.observation = observation_;
    in.motion = motion_;
    in.tactile = tactile_view_;
    in.wrench = wrench_;
    in.gripper = gripper_;
    in.events.swap(events_);
    const planner::Outputs out = planner_.step(in, t_, 0.01);
    if (out.ep_active) {
      if (!out.X_WG_eq.matrix().allFinite()) finding("planner: arm/equilibrium_point X_WG not finite");
      if (!finite(out.stiffness_scale)) finding("planner: arm/equilibrium_point stiffness_scale not finite");
      ajar::msg::EquilibriumPoint ep;
      ep.mode(out.ep_hold ? ajar::msg::EquilibriumPoint_Constants::HOLD : ajar::msg::EquilibriumPoint_Constants::TRACK);
      ep.X_WG(planner::to_msg(out.X_WG_eq));
      ep.stiffness_scale(out.stiffness_scale);
      std::string why;
      const auto cmd = arm::equilibrium_command_from_msg(ep, &why);
      if (!cmd) finding("the planner's own equilibrium point is refused by the arm: " + why);
      pending_ep_ = *cmd;
    }
    if (out.gripper) {
      if (!finite(out.gripper->width) || !finite(out.gripper->speed) || !finite(out.gripper->max_force))
        finding("planner: gripper/cmd not finite");
      check_gripper_command({static_cast<uint8_t>(out.gripper->mode), out.gripper->width, out.gripper->speed,
                             out.gripper->max_force}, "the planner's gripper/cmd");
    }
    if (out.base && (!finite(out.base->vx) || !finite(out.base->vy) || !finite(out.base->wz)))
      finding("planner: base/cmd_vel not finite");
    if (!finite(out.status.progress) || !finite(out.status.max_force)) finding("planner: task/status figures not finite");

    monitor::Inputs m = monitor_in_;
    monitor_in_.force_peak = 0.0;
    (void)monitor_.step(m, t_);
  }

  void check_gripper_command(const arm::GripperCommandValues& c, const char* what) {
    std::string why;
    const auto limited = arm::limit_gripper_command(c, arm_config_.gripper, &why);
    if (limited && (!finite(limited->width) || !finite(limited->speed) || !finite(limited->max_force)))
      finding(std::string("arm: hw/gripper/cmd not finite from ") + what);
  }

  // arm_node.cpp on_state: the state's stamp is the time, the answer is hw/arm/torque_cmd.
  void on_arm_state(const device::msg::ArmState& s) {
    const double now = unstamped(s.stamp()) ? t_ : seconds(s.stamp());
    const double period = have_last_arm_ ? now - last_arm_ : 0.001;
    last_arm_ = now;
    have_last_arm_ = true;
    if (pending_ep_) arm_.on_equilibrium_point(*pending_ep_, now);
    pending_ep_.reset();
    arm::ArmStepInput in;
    in.now = now;
    in.period = period;
    in.q = Eigen::Map<const Eigen::Matrix<double, 7, 1>>(s.q().data());
    in.qdot = Eigen::Map<const Eigen::Matrix<double, 7, 1>>(s.qdot().data());
    const arm::ArmStepOutput& out = arm_.step(in);
    if (!out.tau.allFinite()) finding("arm: hw/arm/torque_cmd tau not finite");
  }

  // ft_sensor_node.cpp on_pose and on_raw.
  void on_ft_pose(const ajar::msg::GripperPose& pose) {
    const auto& q = pose.X_WG().orientation();
    const Eigen::Quaterniond q_WG(q.w(), q.x(), q.y(), q.z());
    const double n = q_WG.norm();
    if (!(n > 0.5 && n < 1.5)) return;
    pose_ = std::make_pair(seconds(pose.header().stamp()), q_WG);
  }
  void on_raw_wrench(const device::msg::RawWrench& r) {
    const double now = unstamped(r.stamp()) ? t_ : seconds(r.stamp());
    if (pose_ && pose_->first < now) ft_.set_gripper_orientation(pose_->first, pose_->second);
    ft_sensor::Vector6 raw_S{r.force_S()[0], r.force_S()[1], r.force_S()[2], r.torque_S()[0], r.torque_S()[1], r.torque_S()[2]};
    if (!ft_.process(now, raw_S, ft_out_)) return;  // rejected: nothing published
    if (!all_finite(ft_out_.wrench_S)) finding("ft_sensor: ft/wrench not finite");
    if (ft_out_.world_valid && !all_finite(ft_out_.wrench_W)) finding("ft_sensor: ft/wrench_world not finite");
  }

  void check_tactile() {
    for (const auto& m : features_.modules)
      if (!finite(m.m00) || !finite(m.x_c) || !finite(m.y_c) || !finite(m.eccentricity) || !finite(m.theta))
        finding("tactile: tactile/features module values not finite");
    for (const auto& p : features_.pairs)
      if (!finite(p.phi) || !finite(p.rho) || !finite(p.force_difference)) finding("tactile: tactile/features pair values not finite");
    if (!finite(features_.total_force_a) || !finite(features_.total_force_b)) finding("tactile: total forces not finite");
  }

  double t_ = 0.0;
  planner::Planner planner_;
  std::optional<planner::Goal> pending_goal_;
  std::optional<planner::DoorView> observation_;
  std::optional<planner::MotionView> motion_;
  std::optional<planner::TactileView> tactile_view_;
  std::optional<planner::WrenchView> wrench_;
  std::optional<planner::GripperView> gripper_;
  std::vector<task::EventKind> events_;
  monitor::Monitor monitor_;
  monitor::Inputs monitor_in_;
  arm::ArmConfig arm_config_;
  arm::ArmController arm_;
  std::optional<arm::EquilibriumCommand> pending_ep_;
  bool have_last_arm_ = false;
  double last_arm_ = 0.0;
  ft_sensor::FtProcessor ft_;
  ft_sensor::FtOutput ft_out_;
  std::optional<std::pair<double, Eigen::Quaterniond>> pose_;
  tactile::TactileProcessor tactile_;
  tactile::CalibratedFrame frame_;
  tactile::Features features_;
  double finger_distance_ = 0.0;
};

}  // namespace
}  // namespace ajar::fuzz

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  ajar::fuzz::Components components;
  size_t at = 0;
  while (at + 3 <= size) {
    const uint8_t topic = data[at];
    size_t n = data[at + 1] | (size_t{data[at + 2]} << 8);
    at += 3;
    n = std::min(n, size - at);
    components.on_record(topic, data + at, n);
    at += n;
  }
  return 0;
}
