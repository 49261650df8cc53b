#include "arm_node.hpp"

#include "arm_messages.hpp"

#include <cmath>

#include <spdlog/spdlog.h>

namespace ajar::arm {
namespace {

using ajar::runtime::from_msg;
using ajar::runtime::to_msg;
using ajar::runtime::to_seconds;
using ajar::runtime::time_from_seconds;

constexpr double kSlowPeriod = 0.02;  // [s] gripper repeat and base command rate (50 Hz)

}  // namespace

ArmNode::ArmNode(ajar::runtime::NodeContext& ctx) : Node(ctx) {
  const auto& c = ctx.component();
  if (c.parameters_case() != ajar::config::Component::kArm) {
    throw ajar::runtime::ConfigError(ctx.deployment_path() + ": component '" + c.name() +
                                     "' has no `arm { ... }` parameters (at least `robot: \"robots/...pbtxt\"`)");
  }
  const auto& p = c.arm();
  if (p.robot().empty()) {
    throw ajar::runtime::ConfigError(ctx.deployment_path() + ": component '" + c.name() +
                                     "': arm.robot is empty; give the RobotModel .pbtxt relative to the deployment");
  }
  ajar::config::RobotModel model;
  try {
    model = load_robot_model(ctx.resolve_path(p.robot()));
    config_ = resolve_arm_config(p, model);
    controller_ = std::make_unique<ArmController>(model, config_.settings);
  } catch (const std::exception& e) {
    throw ajar::runtime::ConfigError(ctx.deployment_path() + ": component '" + c.name() + "': " + e.what());
  }
  if (model.joints_size() != 7) {
    throw ajar::runtime::ConfigError(ctx.resolve_path(p.robot()) + ": the arm device carries 7 joints, the model has " +
                                     std::to_string(model.joints_size()));
  }
  has_base_ = model.has_base();
  joint_names_ = controller_->robot().joint_names();
  base_limiter_ = std::make_unique<BaseCommandLimiter>(config_.base);
  ctx.log().info("robot '{}' ({} joints{}), {}", model.name(), model.joints_size(), has_base_ ? ", mobile base" : "",
                 describe(config_));

  // "control_fast": reliable writer, best-effort data-sharing reader (deployments/qos/ajar_qos.xml):
  // the lockstep pair without acknowledgements; matches "control" peers both ways.
  torque_writer_ = ctx.make_writer<device::msg::ArmTorqueCommandPubSubType>("hw/arm/torque_cmd", "control_fast");
  joint_state_writer_ = ctx.make_writer<sensor_msgs::msg::JointStatePubSubType>("arm/joint_states", "state");
  gripper_pose_writer_ = ctx.make_writer<ajar::msg::GripperPosePubSubType>("arm/gripper_pose", "state");
  gripper_writer_ = ctx.make_writer<device::msg::GripperCommandPubSubType>("hw/gripper/cmd", "command");
  if (has_base_) base_writer_ = ctx.make_writer<device::msg::BaseVelocityPubSubType>("hw/base/cmd_vel", "command");

  ep_reader_ = ctx.make_reader<ajar::msg::EquilibriumPointPubSubType>(
      "arm/equilibrium_point", "command", [this](const ajar::msg::EquilibriumPoint& ep) { on_equilibrium_point(ep); });
  ctx.on_liveliness_lost(ep_reader_, [this] {
    // On sim time the lease (1 s of wall time) is no measure of the planner: on a loaded machine
    // its announcements came late while the world ran slowly, and the arm held in the middle of a
    // task, a different run on a busier machine (ajar eval --jobs 2, 2026-12-21). There a planner
    // that stops is caught by command_timeout (sim s) and, in lockstep, stops the world itself.
    if (ctx_.clock().is_sim()) {
      ctx_.log().info("the planner's liveliness on arm/equilibrium_point lapsed on the wall clock: not acted on, on sim time");
      return;
    }
    std::lock_guard<std::mutex> lock(inbox_mutex_);
    pending_lost_ = "the planner lost liveliness on arm/equilibrium_point";
  });
  ctx.on_deadline_missed(ep_reader_, [this] {
    // On sim time the world may run slower than the wall: only command_timeout (sim s) counts.
    if (ctx_.clock().is_sim()) return;
    std::lock_guard<std::mutex> lock(inbox_mutex_);
    pending_lost_ = "arm/equilibrium_point missed its DDS deadline";
  });
  gripper_cmd_reader_ = ctx.make_reader<device::msg::GripperCommandPubSubType>(
      "gripper/cmd", "command", [this](const device::msg::GripperCommand& g) { on_gripper_command(g); });
  gripper_state_reader_ = ctx.make_reader<device::msg::GripperStatePubSubType>(
      "hw/gripper/state", "sensor", [this](const device::msg::GripperState& g) {
        std::lock_guard<std::mutex> lock(inbox_mutex_);
        gripper_states_.put(from_msg(g.stamp()), GripperReading{g.width(), g.force()});
      });
  if (has_base_) {
    base_reader_ = ctx.make_reader<device::msg::BaseVelocityPubSubType>(
        "base/cmd_vel", "command", [this](const device::msg::BaseVelocity& v) {
          std::lock_guard<std::mutex> lock(inbox_mutex_);
          pending_base_ = BaseVelocityValues{v.vx(), v.vy(), v.wz()};
        });
  }
  // Last: the state reader starts the control loop, everything it uses exists now.
  state_reader_ = ctx.make_reader<device::msg::ArmStatePubSubType>(
      "hw/arm/state", "control_fast", [this](const device::msg::ArmState& s) { on_state(s); });
}

void ArmNode::on_activate() {
  // (Re)activation never jumps: the next state restarts from the measured pose.
  std::lock_guard<std::mutex> lock(control_mutex_);
  controller_->reset();
  have_last_ = false;
}

void ArmNode::on_equilibrium_point(const ajar::msg::EquilibriumPoint& ep) {
  std::string why;
  const auto cmd = equilibrium_command_from_msg(ep, &why);
  std::lock_guard<std::mutex> lock(inbox_mutex_);
  if (!cmd) {
    if (rejected_eps_++ % 100 == 0) ctx_.log().warn("{} ({} so far)", why, rejected_eps_);
    return;
  }
  pending_ep_ = *cmd;
}

void ArmNode::on_gripper_command(const device::msg::GripperCommand& g) {
  std::string why;
  const auto limited = limit_gripper_command({g.mode(), g.width(), g.speed(), g.max_force()}, config_.gripper, &why);
  if (!limited) {
    ctx_.log().warn("{}", why);
    return;
  }
  device::msg::GripperCommand out = g;
  out.width(limited->width);
  out.speed(limited->speed);
  out.max_force(limited->max_force);
  {
    std::lock_guard<std::mutex> lock(inbox_mutex_);
    last_gripper_cmd_ = out;
  }
  gripper_writer_->publish(out);
}

void ArmNode::on_state(const device::msg::ArmState& s) {
  std::lock_guard<std::mutex> lock(control_mutex_);
  // A state sent again (the lockstep world re-sends one it thinks unanswered) gets the same
  // answer again: stepping the controller twice for one step would change the run.
  if (answered_any_ && s.step() == torque_msg_.step()) {
    torque_writer_->publish(torque_msg_);
    return;
  }
  const bool stamped = s.stamp().sec() != 0 || s.stamp().nanosec() != 0;
  const double now = stamped ? to_seconds(from_msg(s.stamp())) : to_seconds(ctx_.clock().now());
  if (stamped && answered_any_ && state_guard_.check(now) == runtime::StreamGuard::Verdict::kFlood) {
    torque_msg_.stamp(s.stamp());
    torque_msg_.step(s.step());
    torque_writer_->publish(torque_msg_);
    if (runtime::StreamGuard::should_log(state_guard_.flood_dropped())) {
      ctx_.log().warn("hw/arm/state comes faster than {:.0f} Hz (a state {:.6f} s after the last one stepped): "
                      "answered with the last torque, the controller not stepped ({} so far)",
                      kControlRateHz, now - state_guard_.last_taken(), state_guard_.flood_dropped());
    }
    return;
  }
  if (stamped && !answered_any_) state_guard_.check(now);  // the first state starts the schedule
  answered_any_ = true;
  const double period = have_last_ ? now - last_now_ : 0.001;
  last_now_ = now;
  have_last_ = true;

  std::optional<EquilibriumCommand> ep;
  std::string lost;
  std::optional<BaseVelocityValues> base;
  {
    std::lock_guard<std::mutex> inbox(inbox_mutex_);
    ep.swap(pending_ep_);
    lost.swap(pending_lost_);
    base.swap(pending_base_);
  }
  if (!lost.empty()) controller_->on_planner_lost(now, lost);
  if (ep) controller_->on_equilibrium_point(*ep, now);

  ArmStepInput in;
  in.now = now;
  in.period = period;
  in.q = Eigen::Map<const Eigen::Matrix<double, 7, 1>>(s.q().data());
  in.qdot = Eigen::Map<const Eigen::Matrix<double, 7, 1>>(s.qdot().data());
  if (has_base_) {
    const auto& b = s.base_pose();
    in.X_WB = KDL::Frame(KDL::Rotation::RotZ(b[2]), KDL::Vector(b[0], b[1], 0.0));
  }
  const ArmStepOutput& out = controller_->step(in);

  // The answer first: in lockstep the world waits for it.
  // A member, filled in place: a generated message's constructor registers its type object (a
  // map lookup under a lock) every time.
  device::msg::ArmTorqueCommand& cmd = torque_msg_;
  cmd.stamp(s.stamp());
  cmd.step(s.step());
  for (int i = 0; i < 7; ++i) cmd.tau()[i] = out.tau[i];
  torque_writer_->publish(cmd);
  ++steps_;

  if (base) base_limiter_->on_command(*base, now);
  publish_outputs(s, out, now);
  log_events();
}

void ArmNode::publish_outputs(const device::msg::ArmState& s, const ArmStepOutput& out, double now) {
  const double publish_period = 1.0 / config_.publish_rate_hz;
  if (now + 1e-9 >= next_publish_ || now < next_publish_ - 1.0) {
    next_publish_ = now + publish_period;
    GripperReading gripper;
    {
      std::lock_guard<std::mutex> inbox(inbox_mutex_);
      if (const auto* g = gripper_states_.before(time_from_seconds(now))) gripper = *g;
    }
    std_msgs::msg::Header header;
    header.stamp(s.stamp());
    header.frame_id("world");
    sensor_msgs::msg::JointState js;
    js.header(header);
    js.name(joint_names_);
    js.position(std::vector<double>(s.q().begin(), s.q().end()));
    js.velocity(std::vector<double>(s.qdot().begin(), s.qdot().end()));
    js.effort(std::vector<double>(s.tau().begin(), s.tau().end()));
    joint_state_writer_->publish(js);

    ajar::msg::GripperPose gp;
    gp.header(header);
    gp.X_WG(to_pose(out.X_WG));
    gp.X_WG_eq(to_pose(out.X_WG_eq));
    gp.gripper_width(gripper.width);
    gp.gripper_force(gripper.force);
    gripper_pose_writer_->publish(gp);
  }
  if (now + 1e-9 >= next_slow_ || now < next_slow_ - 1.0) {
    next_slow_ = now + kSlowPeriod;
    std::optional<device::msg::GripperCommand> g;
    {
      std::lock_guard<std::mutex> inbox(inbox_mutex_);
      g = last_gripper_cmd_;
    }
    if (g) gripper_writer_->publish(*g);
    if (has_base_) {
      const BaseVelocityValues v = base_limiter_->update(now, kSlowPeriod);
      device::msg::BaseVelocity b;
      b.stamp(s.stamp());
      b.vx(v.vx);
      b.vy(v.vy);
      b.wz(v.wz);
      base_writer_->publish(b);
    }
  }
}

void ArmNode::log_events() {
  for (const ArmEvent& e : controller_->take_events()) {
    switch (e.level) {
      case ArmEvent::Level::kInfo: ctx_.log().info("t={:.3f} s: {}", e.time, e.text); break;
      case ArmEvent::Level::kWarn: ctx_.log().warn("t={:.3f} s: {}", e.time, e.text); break;
      case ArmEvent::Level::kError: ctx_.log().error("t={:.3f} s: {}", e.time, e.text); break;
    }
  }
}

}  // namespace ajar::arm
