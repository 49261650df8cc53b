// Limits on the pass-through commands of the arm driver (no DDS):
//  - gripper: planner `gripper/cmd` -> checked and clamped -> device `hw/gripper/cmd`;
//  - base:    planner `base/cmd_vel` -> speed limits, acceleration ramp and a deadline (no command
//             for `timeout` seconds -> ramp to a stop) -> device `hw/base/cmd_vel`.
// Units SI; base velocities in the base frame B (x forward, y left, yaw about z).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace ajar::arm {

struct GripperCommandValues {
  uint8_t mode = 0;      // device::msg::GripperCommand_Constants: 0 POSITION, 1 FORCE
  double width = 0;      // [m]
  double speed = 0;      // [m/s]
  double max_force = 0;  // [N]
};

struct GripperLimits {
  double max_width = 0.1;  // [m]
  double max_force = 80;   // [N]
  double max_speed = 0.1;  // [m/s]
};

/// The command clamped to the limits, or nullopt with `why` for a command that cannot be made
/// safe (unknown mode, non-finite values). A speed of 0 means "default" and becomes max_speed.
std::optional<GripperCommandValues> limit_gripper_command(const GripperCommandValues& in,
                                                          const GripperLimits& limits, std::string* why);

struct BaseVelocityValues {
  double vx = 0, vy = 0, wz = 0;  // [m/s], [m/s], [rad/s]
};

struct BaseLimits {
  double max_linear_speed = 0.5;    // [m/s] of |(vx, vy)|
  double max_angular_speed = 1.0;   // [rad/s]
  double max_linear_accel = 1.0;    // [m/s^2]
  double max_angular_accel = 2.0;   // [rad/s^2]
  double timeout = 0.25;            // [s]
};

class BaseCommandLimiter {
 public:
  explicit BaseCommandLimiter(BaseLimits limits) : limits_(limits) {}
  /// A new planner command at `now`; non-finite commands are rejected (returns false).
  bool on_command(const BaseVelocityValues& cmd, double now);
  /// The command to send this period: clamped, ramped, zero after the deadline.
  BaseVelocityValues update(double now, double period);
  bool timed_out() const { return timed_out_; }

 private:
  BaseLimits limits_;
  BaseVelocityValues target_{}, out_{};
  bool has_command_ = false, timed_out_ = true;
  double command_time_ = 0;
};

}  // namespace ajar::arm
