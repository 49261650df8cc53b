#include "ajar/arm/command_limits.hpp"

#include <algorithm>
#include <cmath>

namespace ajar::arm {

std::optional<GripperCommandValues> limit_gripper_command(const GripperCommandValues& in,
                                                          const GripperLimits& limits, std::string* why) {
  auto fail = [&](const char* text) -> std::optional<GripperCommandValues> {
    if (why) *why = text;
    return std::nullopt;
  };
  if (in.mode > 1) return fail("gripper command rejected: mode must be 0 (POSITION) or 1 (FORCE)");
  if (!std::isfinite(in.width) || !std::isfinite(in.speed) || !std::isfinite(in.max_force)) {
    return fail("gripper command rejected: non-finite width, speed or max_force");
  }
  GripperCommandValues out = in;
  out.width = std::clamp(in.width, 0.0, limits.max_width);
  out.speed = in.speed <= 0 ? limits.max_speed : std::min(in.speed, limits.max_speed);
  out.max_force = std::clamp(in.max_force, 0.0, limits.max_force);
  if (why) why->clear();
  return out;
}

bool BaseCommandLimiter::on_command(const BaseVelocityValues& cmd, double now) {
  if (!std::isfinite(cmd.vx) || !std::isfinite(cmd.vy) || !std::isfinite(cmd.wz)) return false;
  target_ = cmd;
  const double v = std::hypot(cmd.vx, cmd.vy);
  if (v > limits_.max_linear_speed) {
    target_.vx *= limits_.max_linear_speed / v;
    target_.vy *= limits_.max_linear_speed / v;
  }
  target_.wz = std::clamp(cmd.wz, -limits_.max_angular_speed, limits_.max_angular_speed);
  command_time_ = now;
  has_command_ = true;
  return true;
}

BaseVelocityValues BaseCommandLimiter::update(double now, double period) {
  timed_out_ = !has_command_ || now - command_time_ > limits_.timeout;
  const BaseVelocityValues goal = timed_out_ ? BaseVelocityValues{} : target_;
  period = std::max(period, 0.0);
  // Linear: ramp the velocity vector along the difference, so direction changes stay bounded.
  const double dvx = goal.vx - out_.vx, dvy = goal.vy - out_.vy;
  const double dv = std::hypot(dvx, dvy), cap = limits_.max_linear_accel * period;
  const double s = dv > cap ? cap / dv : 1.0;
  out_.vx += dvx * s;
  out_.vy += dvy * s;
  const double capw = limits_.max_angular_accel * period;
  out_.wz += std::clamp(goal.wz - out_.wz, -capw, capw);
  return out_;
}

}  // namespace ajar::arm
