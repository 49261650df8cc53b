// Parameters of the arm component (idl/config/arm.proto, ArmParameters) resolved to the core's
// settings, with the defaults of seed 001 (section VI-A) and issue 7 for every field left at 0.
#pragma once

#include <string>

#include "ajar/arm/arm_controller.hpp"
#include "ajar/arm/command_limits.hpp"
#include "config/arm.pb.h"
#include "config/robot.pb.h"

namespace ajar::arm {

/// Reads a RobotModel protobuf text file; throws ModelError("FILE:LINE:COLUMN: what") on a parse
/// error, or when the file cannot be read.
ajar::config::RobotModel load_robot_model(const std::string& path);

/// Default joint stiffness [N m/rad] and damping [N m s/rad] for a 7-joint arm like the iiwa 14:
/// about 1800 N/m at the TCP along x (normal to the door) in front of the robot at handle
/// height (seed 001: 1800 N/m normal, 200-250 N/m in plane), damped and stable at 1 kHz.
EpcGains default_gains(const ajar::config::RobotModel& model);

/// A ready pose in front of the robot (elbow up, gripper forward), used as a fallback IK seed.
Eigen::VectorXd ready_pose(const ajar::config::RobotModel& model);

struct ArmConfig {
  ArmSettings settings;
  GripperLimits gripper;
  BaseLimits base;
  double publish_rate_hz = 100;  // arm/joint_states, arm/gripper_pose
};

/// Throws std::invalid_argument naming the field on a bad value (wrong count, negative, ...).
ArmConfig resolve_arm_config(const ajar::config::ArmParameters& p, const ajar::config::RobotModel& model);

/// One line per setting, for the start-up log.
std::string describe(const ArmConfig& c);

}  // namespace ajar::arm
