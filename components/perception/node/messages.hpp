#pragma once
// Conversions between perception's core types and its DDS samples, without a participant
// (unit-tested): a CameraFrame viewed as a FrameView (no copy), poses, and an Observation as an
// ajar::msg::DoorObservation.
#include <string>

#include <Eigen/Geometry>

#include "ajar/CameraFrame.h"
#include "ajar/DoorObservation.h"
#include "ajar/perception/frame.hpp"
#include "ajar/perception/observation.hpp"
#include "geometry_msgs/Pose.h"

namespace ajar::perception {

/// The pose, or nullopt when its quaternion is not unit (within 1e-3) or a value is not finite.
std::optional<Eigen::Isometry3d> from_msg(const geometry_msgs::msg::Pose& p);
geometry_msgs::msg::Pose to_msg(const Eigen::Isometry3d& X);

/// A view on the frame's arrays (valid while `f` lives). An unusable pose gives a view with a
/// NaN pose, which the detectors report as not found.
FrameView view_of(const ajar::msg::CameraFrame& f);

/// Every field of `door/observation`; stamp and frame_id ("world") in the header.
ajar::msg::DoorObservation to_message(const Observation& o, const std::string& task_id,
                                      const builtin_interfaces::msg::Time& stamp, std::uint32_t frame_sequence);

}  // namespace ajar::perception
