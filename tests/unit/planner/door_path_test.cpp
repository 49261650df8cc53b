// DoorPath: the door angle from the handle's circular path (door_path.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "ajar/planner/door_path.hpp"

namespace ajar::planner {
namespace {

// A handle 0.75 m from a hinge at the origin, the door closed along +y, opening towards -x.
Eigen::Vector3d handle_at(double q, double r = 0.75) {
  return Eigen::Vector3d(-r * std::sin(q), r * std::cos(q), 1.0);
}

TEST(DoorPath, TheSweptAngleOfACircularPathIsTheDoorsAngleDespiteMillimetreNoise) {
  std::mt19937 rng(7);
  std::normal_distribution<double> mm(0.0, 0.001);
  DoorPath path;
  path.reset(handle_at(0.0));
  const double target = 35.0 * M_PI / 180.0;
  for (double q = 0.0; q <= target; q += 0.001) {
    path.add(handle_at(q) + Eigen::Vector3d(mm(rng), mm(rng), mm(rng)));
  }
  const auto a = path.swept_angle(0.2);
  ASSERT_TRUE(a.has_value());
  EXPECT_NEAR(*a * 180.0 / M_PI, 35.0, 1.0);
  const auto c = path.centre();
  ASSERT_TRUE(c.has_value());
  EXPECT_LT(c->head<2>().norm(), 0.03) << "the hinge estimate " << c->transpose();
}

TEST(DoorPath, NoAngleBeforeTheMinimumChordNorOnAStraightDrawerPath) {
  DoorPath door;
  door.reset(handle_at(0.0));
  for (double q = 0.0; q <= 0.1; q += 0.001) door.add(handle_at(q));  // 7.5 cm of chord
  EXPECT_FALSE(door.swept_angle(0.2).has_value());
  EXPECT_TRUE(door.swept_angle(0.05).has_value());

  DoorPath drawer;
  drawer.reset(Eigen::Vector3d(0.7, 0.0, 0.8));
  for (double s = 0.0; s <= 0.3; s += 0.001) drawer.add(Eigen::Vector3d(0.7 - s, 0.0002 * std::sin(50 * s), 0.8));
  EXPECT_FALSE(drawer.swept_angle(0.2).has_value()) << "a straight path has no door circle";
}

}  // namespace
}  // namespace ajar::planner
