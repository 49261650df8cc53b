// The arm node's sample conversions, without DDS (so tests/fuzz/fuzz_samples.cpp runs the exact
// code the node runs on each sample). Poses in W, SI units; quaternions (x, y, z, w).
#pragma once

#include <optional>
#include <string>

#include <kdl/frames.hpp>

#include "ajar/EquilibriumPoint.h"
#include "ajar/arm/arm_controller.hpp"
#include "geometry_msgs/Pose.h"

namespace ajar::arm {

geometry_msgs::msg::Pose to_pose(const KDL::Frame& X);

/// Pose -> frame; a quaternion more than 1 % off unit length, or a non-finite value, is an
/// error (nullopt), not a rotation.
std::optional<KDL::Frame> to_frame(const geometry_msgs::msg::Pose& p);

/// arm/equilibrium_point as the controller's command, or nullopt with `why` (what is wrong and
/// what a sample needs) for a sample the arm must not track: unknown mode, a pose that is not a
/// finite unit-quaternion pose, a non-finite stiffness scale.
std::optional<EquilibriumCommand> equilibrium_command_from_msg(const ajar::msg::EquilibriumPoint& ep, std::string* why);

}  // namespace ajar::arm
