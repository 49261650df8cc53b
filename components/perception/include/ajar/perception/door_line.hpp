#pragma once
// Seed 001 IV-A: the door's orientation and distance from a planar scan. Line segments longer
// than 0.3 m (OpenCV probabilistic Hough transform on the scan drawn into a 1 cm image), within
// 0.5 m of the designated point, within 45 degrees of facing the robot; of those, the one
// farthest from the robot (doors are recessed or flush with the wall). The chosen segment is then
// refined by a total least-squares fit of the scan points near it.
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace ajar::perception {

struct DoorLine {
  Eigen::Vector2d normal;      // unit, horizontal, pointing from the door towards the robot
  Eigen::Vector2d point;       // on the line (centroid of the fitted scan points)
  Eigen::Vector2d end_a, end_b;  // the Hough segment's ends projected on the fitted line
  std::vector<Eigen::Vector2d> inliers;  // scan points within 2 cm of the line
};

struct DoorLineParams {
  double min_length = 0.30;        // [m]
  double max_distance = 0.50;      // [m] designated point to segment
  double max_facing_angle = 0.7853981633974483;  // [rad]
  double resolution = 0.01;        // [m] per pixel of the Hough image
};

/// `robot_xy` and `robot_heading` [rad]: where the robot (scanner) is and looks. Empty with
/// `why` set when no segment passes the tests.
std::optional<DoorLine> find_door_line(const std::vector<Eigen::Vector2d>& scan_W,
                                       const Eigen::Vector2d& designated_xy, const Eigen::Vector2d& robot_xy,
                                       double robot_heading, const DoorLineParams& params, std::string& why);

}  // namespace ajar::perception
