// Seed 001 IV-A's door line from a planar scan (ajar/perception/door_line.hpp), on scans drawn
// here: a wall along y at x = 0 with a 0.9 m door opening, the robot at x = -0.8 looking along +x
// (W: x forward, y left). Points every 5 mm, as the Kinect's scan is at 0.8-1.5 m.
#include <gtest/gtest.h>

#include <cmath>

#include "ajar/perception/door_line.hpp"

namespace {

using ajar::perception::DoorLineParams;
using ajar::perception::find_door_line;
using Eigen::Vector2d;

constexpr double kHalfOpening = 0.45;  // [m] door opening from y = -0.45 (hinge) to +0.45
const Vector2d kRobot(-0.8, 0.0);
const Vector2d kHandle(-0.06, 0.37);   // designated: 8 cm from the free edge, 6 cm in front

void add_line(std::vector<Vector2d>& scan, const Vector2d& from, const Vector2d& to) {
  const int n = static_cast<int>((to - from).norm() / 0.005);
  for (int i = 0; i <= n; ++i) scan.push_back(from + (to - from) * (static_cast<double>(i) / n));
}

// The wall on both sides of the opening and the leaf turned `ajar` [rad] about its hinge at
// (0, -0.45) towards the robot (a pull door).
std::vector<Vector2d> scene(double ajar) {
  std::vector<Vector2d> scan;
  add_line(scan, {0.0, -1.2}, {0.0, -kHalfOpening - 0.01});
  add_line(scan, {0.0, kHalfOpening + 0.01}, {0.0, 1.2});
  const Vector2d hinge(0.0, -kHalfOpening);
  add_line(scan, hinge, hinge + 0.9 * Vector2d(-std::sin(ajar), std::cos(ajar)));
  return scan;
}

double angle_deg(const Vector2d& a, const Vector2d& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) * 180.0 / M_PI;
}

TEST(DoorLine, ClosedDoorFlushWithTheWall) {
  std::string why;
  const auto line = find_door_line(scene(0.0), kHandle, kRobot, 0.0, DoorLineParams{}, why);
  ASSERT_TRUE(line) << why;
  EXPECT_LT(angle_deg(line->normal, {-1.0, 0.0}), 1.0);
  EXPECT_NEAR(line->point.x(), 0.0, 0.01);
}

// Seed 001's reason for the farthest segment still holds: something flat in front of the door
// that spans the designated point (a box, a cart) is not the door.
TEST(DoorLine, ObjectInFrontOfTheDoorIsNotTheDoor) {
  std::vector<Vector2d> scan = scene(0.0);
  add_line(scan, {-0.30, 0.15}, {-0.30, 0.55});
  std::string why;
  const auto line = find_door_line(scan, kHandle, kRobot, 0.0, DoorLineParams{}, why);
  ASSERT_TRUE(line) << why;
  EXPECT_NEAR(line->point.x(), 0.0, 0.01);
}

TEST(DoorLine, NoSegmentSaysWhy) {
  std::vector<Vector2d> scan;
  add_line(scan, {0.0, 2.0}, {0.0, 2.2});  // 20 cm of wall, far from the designated point
  std::string why;
  EXPECT_FALSE(find_door_line(scan, kHandle, kRobot, 0.0, DoorLineParams{}, why));
  EXPECT_NE(why.find("no scan line segment"), std::string::npos) << why;
}

}  // namespace
