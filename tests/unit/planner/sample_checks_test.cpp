// The planner node refuses a sample whose fields are NaN, inf or beyond 1e6 (node/convert.hpp),
// naming the field, and takes every usable one: a NaN gripper pose or door observation made
// NaN equilibrium points, a 1e300 N wrench an inf max_force (tests/fuzz/fuzz_samples).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "convert.hpp"

namespace {

using ajar::planner::non_finite_field;

ajar::msg::GripperPose valid_gripper_pose() {
  ajar::msg::GripperPose g;
  g.X_WG().position().x(0.5);
  g.X_WG().orientation().w(1.0);
  g.X_WG_eq(g.X_WG());
  g.gripper_width(0.08);
  return g;
}

TEST(PlannerSampleChecks, UsableSamplesPass) {
  EXPECT_EQ(non_finite_field(valid_gripper_pose()), "");
  EXPECT_EQ(non_finite_field(geometry_msgs::msg::WrenchStamped{}), "");
  EXPECT_EQ(non_finite_field(ajar::msg::DoorObservation{}), "");
  EXPECT_EQ(non_finite_field(ajar::msg::TactileFeatures{}), "");
}

TEST(PlannerSampleChecks, NamesTheNonFiniteField) {
  auto g = valid_gripper_pose();
  g.X_WG().position().x(std::numeric_limits<double>::quiet_NaN());
  EXPECT_EQ(non_finite_field(g), "X_WG.position.x");
  g = valid_gripper_pose();
  g.X_WG_eq().orientation().z(std::numeric_limits<double>::infinity());
  EXPECT_EQ(non_finite_field(g), "X_WG_eq.orientation.z");

  ajar::msg::DoorObservation o;
  o.grasp_point_W().y(std::nan(""));
  EXPECT_EQ(non_finite_field(o), "grasp_point_W.y");

  ajar::msg::TactileFeatures f;
  f.pairs()[1].phi(std::nan(""));
  EXPECT_EQ(non_finite_field(f), "pairs[1].phi");
}

TEST(PlannerSampleChecks, RefusesAbsurdMagnitudes) {
  geometry_msgs::msg::WrenchStamped w;
  w.wrench().force().y(1e300);  // finite, but its square overflows to inf in |F|
  EXPECT_EQ(non_finite_field(w), "wrench.force.y");
  w.wrench().force().y(-2000.0);  // large for this robot, still a force a sensor can report
  EXPECT_EQ(non_finite_field(w), "");
}

}  // namespace
