#pragma once
// What perception reports about the door and its handle, in the world frame W, without DDS. The
// node copies it field for field into ajar::msg::DoorObservation (`door/observation`).
#include <string>

#include <Eigen/Geometry>

namespace ajar::perception {

enum class HingeSide { kUnknown = 0, kLeft = 1, kRight = 2 };  // as seen from the robot

struct Observation {
  bool found = false;
  std::string reason;    // why not found, or notes when found
  std::string strategy;  // "geometric", "recognition", "colour"

  // Door plane n . p + offset = 0, n unit and pointing from the door towards the robot.
  Eigen::Vector3d door_normal_W = Eigen::Vector3d::Zero();
  double door_offset = 0.0;  // [m]
  HingeSide hinge_side = HingeSide::kUnknown;
  // What the plane holding the handle is: "door" (it goes on above the handle, as a door leaf
  // does), "drawer" (a front that ends within a drawer's height above it), or "unknown".
  std::string fixture = "unknown";
  Eigen::Vector3d hinge_axis_point_W = Eigen::Vector3d::Zero();  // on the floor (z = 0)
  Eigen::Vector3d hinge_axis_W = Eigen::Vector3d::UnitZ();

  // Handle frame H: origin at the centre of the graspable part (on its axis), x along the handle
  // (from the pivot to the free end for a lever; upwards for a vertical pull; to the robot's left
  // otherwise), z out of the door (= door normal), y = z x x.
  Eigen::Isometry3d X_WH = Eigen::Isometry3d::Identity();
  Eigen::Vector3d tip_left_W = Eigen::Vector3d::Zero();   // extreme of the handle on the robot's left
  Eigen::Vector3d tip_right_W = Eigen::Vector3d::Zero();  // ... and on its right
  double handle_height = 0.0;  // [m] above the floor (z of X_WH)
  double handle_length = 0.0;  // [m] along x_H
  std::string handle_type = "unknown";  // "lever", "knob", "pull", "bar", "unknown"
  double confidence = 0.0;              // [0, 1]
  Eigen::Vector3d grasp_point_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d approach_W = Eigen::Vector3d::Zero();    // unit, gripper motion to grasp (-n)
  Eigen::Vector3d finger_axis_W = Eigen::Vector3d::Zero(); // unit, the fingers close along it
  Eigen::Vector3d knob_center_W = Eigen::Vector3d::Zero(); // rotation centre (knob axis / lever pivot)
  double processing_time = 0.0;  // [s] filled by the caller

  static Observation not_found(const std::string& strategy, const std::string& why) {
    Observation o;
    o.strategy = strategy;
    o.reason = why;
    return o;
  }
};

}  // namespace ajar::perception
