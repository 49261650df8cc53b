#pragma once
// Synthetic Kinect v1 scenes for tests, benchmarks and the knowledge-base builder: a door in a
// wall (with a lever, knob, pull handle, cabinet bar or a look-alike distractor) ray-cast into a
// 640x480 depth + RGB frame with the Kinect v1 depth model:
//   axial noise sigma_z = 1.2 mm + 1.9 mm * (z - 0.4 m)^2 (Nguyen et al. 2012),
//   11-bit disparity quantisation z = 1 / (-0.00307 * raw + 3.3309) (one step ~ 3.07e-3 z^2 m),
//   invalid pixels: out of range, at depth discontinuities (projector shadow) and random dropout.
// All in the world frame W (x forward, y left, z up, floor at z = 0).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "ajar/perception/frame.hpp"

namespace ajar::perception::synthetic {

enum class Label : std::uint8_t { kNone = 0, kFloor, kWall, kDoor, kHandle };

struct Primitive {
  enum class Kind { kBox, kSphere, kCylinder };
  Kind kind = Kind::kBox;
  Eigen::Isometry3d X_WP = Eigen::Isometry3d::Identity();  // (in a model: X_MP)
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  // box: half extents; sphere: x = radius;
                                                   // cylinder: x = radius, z = half length (axis z)
  std::array<std::uint8_t, 3> rgb{128, 128, 128};
  Label label = Label::kNone;
};

struct Scene {
  std::vector<Primitive> primitives;
};

struct KinectNoise {
  bool enabled = true;
  double min_range = 0.5;     // [m] nearer is invalid
  double max_range = 4.0;     // [m]
  double dropout = 0.005;     // random invalid pixels
  double shadow_jump = 0.03;  // [m] a jump to a neighbour larger than this ...
  double shadow_prob = 0.5;   // ... makes the pixel invalid with this probability
  double rgb_noise = 3.0;     // [0-255] per channel
  std::uint32_t seed = 1;
};

/// Renders `scene` from camera pose X_WC (optical frame) into a frame of width x height.
Frame render(const Scene& scene, const Intrinsics& K, const Eigen::Isometry3d& X_WC, int width,
             int height, const KinectNoise& noise);

/// Kinect v1 depth model applied to one true depth [m] with a standard normal draw `n01`:
/// returns the measured depth [mm] (0 when out of range).
std::uint16_t kinect_depth_mm(double z_true, double n01, const KinectNoise& noise);

/// Optical-frame camera pose at `position_W` looking along the world yaw `yaw` (rad, about z)
/// pitched down by `pitch_down` (rad).
Eigen::Isometry3d camera_pose(const Eigen::Vector3d& position_W, double yaw, double pitch_down);

/// A handle or look-alike model in its mount frame M: origin on the door's front surface at the
/// mount, z out of the door (towards the viewer), x along the door to the viewer's right, y up.
struct HandleModel {
  std::string name;
  std::string type;  // "lever", "knob", "pull", "bar", or "distractor"
  std::vector<Primitive> parts;
  Eigen::Vector3d centre_M = Eigen::Vector3d::Zero();  // centre of the graspable part, on its axis
  Eigen::Vector3d pivot_M = Eigen::Vector3d::Zero();   // rotation centre (lever pivot, knob axis)
  double length = 0.0;                                 // [m] of the graspable part
};

/// The catalogue of 21 objects (5 levers, 4 knobs, 3 pulls, 3 cabinet bars, 6 distractors).
const std::vector<HandleModel>& handle_catalogue();
/// The model called `name`; throws std::invalid_argument listing the known names otherwise.
const HandleModel& handle_model(const std::string& name);

struct DoorSceneSpec {
  std::string handle = "lever_round_13";
  double door_width = 0.90, door_height = 2.00, door_thickness = 0.04;  // [m]
  double door_x = 1.5;        // [m] x of the door's front surface at its centre line
  double door_y = 0.0;        // [m] y of the door's centre
  double door_yaw = 0.0;      // [rad] door normal = -(cos yaw, sin yaw, 0)
  bool hinge_left = false;    // hinge on the robot's left (+y side of the door)
  double handle_height = 1.0; // [m]
  double handle_inset = 0.08; // [m] from the latch edge to the mount
  bool recessed = true;       // wall 4 cm in front of the door (else flush)
  bool lever_towards_hinge = true;  // a lever's free end points to the hinge side
  std::array<std::uint8_t, 3> door_rgb{150, 100, 60};
  std::array<std::uint8_t, 3> handle_rgb{185, 185, 190};
  std::array<std::uint8_t, 3> wall_rgb{225, 225, 215};
  bool with_door = true;      // false: wall only (a "no door" scene)
};

struct DoorTruth {
  Eigen::Vector3d normal_W;        // from the door towards the robot
  double offset;                   // n . p + offset = 0
  Eigen::Isometry3d X_WM;          // mount frame of the handle
  Eigen::Vector3d p_WH;            // centre of the graspable part
  Eigen::Vector3d pivot_W;         // rotation centre
  std::string type;
  Eigen::Vector3d hinge_point_W;   // on the floor
  bool hinge_left;
};

struct DoorScene {
  Scene scene;
  DoorTruth truth;
};

DoorScene make_door_scene(const DoorSceneSpec& spec);

}  // namespace ajar::perception::synthetic
