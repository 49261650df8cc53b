// Builds the MuJoCo model (MJCF text) of a world from its RobotModel and World messages, so the
// arm driver's KDL chain (same robot file) and the world agree by construction.
//
// Frames: W = robot base frame at start (x forward, y left, z up, on the floor). The arm base sits
// at base_xyz/base_rpy in the robot base body; each joint frame is placed by origin_xyz and
// origin_rpy = Rz(yaw) Ry(pitch) Rx(roll) relative to the previous link, then rotates about
// `axis`. The gripper body's frame is the F/T sensor frame S (flange_to_sensor in the last link);
// fingers slide along S's y (finger A on +y, B on -y), the TCP site is at gripper.tcp_xyz in S.
// The fixture (door in its wall, or drawer in its cabinet) is placed in frame D (world.proto).
//
// Collision groups: the robot (contype 2, conaffinity 1) touches the environment (contype 1,
// conaffinity 2) but not itself; the environment's parts do not touch each other (joints and
// their limits hold the door and drawer, not contacts).
#pragma once

#include <array>
#include <string>

#include "config/robot.pb.h"
#include "config/world.pb.h"

namespace ajar::sim {

/// Element names in the built model (the world looks them up by these).
namespace names {
inline constexpr const char* kFixtureJoint = "fixture_joint";  // door hinge or drawer slide
inline constexpr const char* kLatchJoint = "latch_joint";      // lever or knob rotation
inline constexpr const char* kHandleBody = "handle";
inline constexpr const char* kGripperBody = "gripper";         // frame S
inline constexpr const char* kFtSite = "ft_site";
inline constexpr const char* kTcpSite = "tcp";
inline constexpr const char* kFingerA = "finger_a";
inline constexpr const char* kFingerB = "finger_b";
inline constexpr const char* kCamera = "kinect";
inline constexpr const char* kFtForce = "ft_force";
inline constexpr const char* kFtTorque = "ft_torque";
inline constexpr const char* kBaseJoints[3] = {"base_x", "base_y", "base_yaw"};
}  // namespace names

/// Tactile pad geometry, in the finger's pad frame: modules along the finger, two per finger,
/// module "upper" (index 0 / 2) at the fingertip end, "lower" (1 / 3) towards the palm; in each
/// module row 0 is at the fingertip end, 7 rows along the finger (S's z), 4 columns across it
/// (S's x, column 0 at -x, the same direction on both fingers, so not mirrored).
struct PadLayout {
  static constexpr int kRows = 7;
  static constexpr int kColumns = 4;
  static constexpr double kPitch = 0.0038;              // [m]
  static constexpr double kThickness = 0.003;           // [m] elastomer pad
  double tip_z = 0;                                     // [m] fingertip end of the pads, in S
  /// Centre of cell (row, column) of module m (0..3), in S, on the pad surface, at the given
  /// finger half-openings (pad surface y = +half_a for A, -half_b for B).
  std::array<double, 3> cell_centre_S(int module, int row, int column, double half_a, double half_b) const;
  /// z in S of the centre of module m's row 0..6 (fingertip end first).
  double row_z(int module, int row) const;
};
PadLayout pad_layout(const ajar::config::RobotModel& robot);

struct BuildOptions {
  std::string extra_worldbody_xml;  // spliced into <worldbody> in frame W (probe objects in tests)
  bool robot_only = false;          // no fixture, no walls (gravity model for tools)
};

/// The MJCF document. `world_path` resolves the external door file. Throws WorldError.
std::string build_mjcf(const ajar::config::RobotModel& robot, const ajar::config::World& world,
                       const std::string& world_path, const BuildOptions& options = {});

/// Pose of frame D in W: p_WD (3) and yaw [rad] (D and W share z).
struct PlanarPose {
  double x = 0, y = 0, yaw = 0;
};
PlanarPose X_WD_of(const ajar::config::World& world);

namespace detail {
/// Helpers shared by the builder's files.
std::string vec(const double* v, int n = 3);
std::string quat_from_rpy(double roll, double pitch, double yaw);
std::string fixture_mjcf(const ajar::config::World& world, const std::string& world_path);
/// What the fixture needs before <worldbody> (an external door's assets and default classes) and
/// after it (its contact settings); empty for the built-in door and drawer.
std::string fixture_preamble(const ajar::config::World& world, const std::string& world_path);
std::string fixture_postamble(const ajar::config::World& world, const std::string& world_path);
}  // namespace detail

}  // namespace ajar::sim
