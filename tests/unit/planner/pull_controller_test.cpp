// PullController alone (controllers.hpp): seed 000 VII-B/C's compliance loops, the held turn and
// the level approach axis.
#include <gtest/gtest.h>

#include <cmath>

#include "ajar/planner/controllers.hpp"
#include "door_world.hpp"

namespace ajar::planner {
namespace {

TEST(PullController, ProjectsTheForceNormalToTheTcpAxisAndSelectsLoops) {
  const Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
  const Eigen::Vector3d f = project_normal_to_axis(Eigen::Vector3d(5, 2, -3), axis);
  EXPECT_NEAR(f.x(), 0.0, 1e-12);
  EXPECT_NEAR(f.y(), 2.0, 1e-12);
  EXPECT_NEAR(f.z(), -3.0, 1e-12);

  PlannerSettings s;
  PullController c(s);
  const Pose X = test::start_pose();
  WrenchView w;
  w.force_W = Eigen::Vector3d(0, 4, 0);
  // Applied at the TCP: no torque about it.
  w.torque_W = (s.ft_to_tcp * X.linear().col(2)).cross(w.force_W);
  TactileView t;
  t.pair_valid = true;
  t.force_difference = 2.0;  // finger A (+y_G = up) pressed harder
  Pose ep = c.update(X, X, w, t, Strategy::kFtOnly, 0.02, s.pull_speed);
  EXPECT_GT(c.dx_ft.y(), 0.0);
  EXPECT_NEAR((ep.translation() - X.translation()).z(), 0.0, 1e-12);
  EXPECT_NEAR((ep.translation() - X.translation()).x(), -s.pull_speed * 0.02, 1e-12);
  ep = c.update(X, X, w, t, Strategy::kTactileOnly, 0.02, s.pull_speed);
  EXPECT_GT((ep.translation() - X.translation()).z(), 0.0);
  EXPECT_NEAR((ep.translation() - X.translation()).y(), 0.0, 1e-12);
  c.reset();
  ep = c.update(X, X, w, t, Strategy::kFused, 0.02, s.pull_speed);
  const Eigen::Vector3d d = ep.translation() - X.translation() + s.pull_speed * 0.02 * X.linear().col(2);
  EXPECT_NEAR(d.y(), 0.5 * c.dx_ft.y(), 1e-12);
  EXPECT_NEAR(d.z(), 0.5 * c.dx_tactile.z(), 1e-12);
}

// A turned handle's spring twists the grasp back about the approach axis: the loops give way to
// it only while the turn is not held.
TEST(PullController, AHeldTurnGetsNoCorrectionAboutTheApproachAxis) {
  PlannerSettings s;
  PullController c(s);
  const Pose X = test::start_pose();
  const Eigen::Vector3d z = X.linear().col(2);
  WrenchView w;
  w.torque_W = 0.8 * z + 0.3 * X.linear().col(1);  // the knob's spring, and a yaw (y_G is up)
  TactileView t;
  t.pair_valid = true;
  t.phi = 0.2;  // the handle turning in the fingers
  Pose ep = c.update(X, X, w, t, Strategy::kFused, 0.02, 0.0);
  EXPECT_GT(std::abs(turn_about(X.linear(), ep.linear(), z)), 1e-4);
  c.reset();
  c.hold_turn(true);
  ep = c.update(X, X, w, t, Strategy::kFused, 0.02, 0.0);
  EXPECT_NEAR(turn_about(X.linear(), ep.linear(), z), 0.0, 1e-12);
  EXPECT_GT(rotation_angle(X.linear(), ep.linear()), 1e-4);  // the yaw is still corrected
}

// A door's hinge is vertical, a drawer runs level: whatever the torque, the loops never pitch the
// approach axis out of its tilt from the horizontal (seen: a lever's spring integrated into a
// 45-degree upward tilt, and the pull along -z_G dragged the lever to its stop at 48 N).
TEST(PullController, TheApproachAxisNeverPitches) {
  PlannerSettings s;
  PullController c(s);
  Pose X = test::start_pose();
  const Eigen::Vector3d pitch_axis = X.linear().col(0);  // horizontal, normal to z_G
  ASSERT_NEAR(pitch_axis.z(), 0.0, 1e-12);
  WrenchView w;
  w.torque_W = 0.8 * pitch_axis + 0.3 * Eigen::Vector3d::UnitZ();  // a pitch, and a yaw
  TactileView t;
  t.pair_valid = true;
  t.rho = 0.2;  // and the handle tilting in the fingers
  t.phi = 0.1;
  Pose ep = X;
  for (int i = 0; i < 500; ++i) ep = c.update(ep, ep, w, t, Strategy::kFused, 0.02, s.pull_speed);
  EXPECT_NEAR(ep.linear().col(2).z(), 0.0, 1e-9);  // still level
  EXPECT_GT(rotation_angle(X.linear(), ep.linear()), 0.1);  // but it turned (yaw, roll)
  EXPECT_LT(ep.translation().z() - X.translation().z(), 1e-9);  // and the pull stays level too
  EXPECT_GT(ep.translation().z() - X.translation().z(), -1e-9);
}

}  // namespace
}  // namespace ajar::planner
