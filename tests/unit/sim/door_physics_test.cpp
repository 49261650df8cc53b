// Physics of the fixtures (issue 6 "Must show"): a door under a known torque follows its hinge
// damping and spring within 5 %; a locked door does not move under 50 N; a drawer's travel is
// bounded; the latch holds until the lever is turned past its latch angle; a blocked door stops.
#include <gtest/gtest.h>

#include <cmath>

#include "ajar/sim/world_file.hpp"
#include "sim_test_util.hpp"

namespace ajar::sim {
namespace {

using test::hold_step;

const std::array<double, 7> kArmUp{0, 0, 0, 0, 0, 0, 0};  // arm straight up, clear of every swing

std::unique_ptr<World> door_world(double damping, double spring) {
  ajar::config::World w;
  w.set_name("hinge_test");
  auto& d = *w.mutable_door();
  d.set_opens(ajar::config::PUSH);  // swings away from the robot: nothing in its way
  d.set_damping(damping);
  d.set_spring(spring);
  d.set_friction(0.0);
  d.mutable_handle()->set_kind(ajar::config::PULL_HANDLE);  // no latch
  apply_defaults(w);
  const std::string path = test::world_path("hinge_test");
  return std::make_unique<World>(w, load_robot(resolve_relative_to(path, w.robot())), path, World::Options{});
}

// Reference: I th'' + b th' + k th = tau from rest, RK4 with a step 10 times finer.
std::vector<double> reference(double I, double b, double k, double tau, double dt, int steps) {
  std::vector<double> out;
  double th = 0, om = 0;
  const double h = dt / 10;
  auto acc = [&](double t, double o) { return (tau - b * o - k * t) / I; };
  for (int s = 0; s < steps; ++s) {
    for (int j = 0; j < 10; ++j) {
      const double k1t = om, k1o = acc(th, om);
      const double k2t = om + h / 2 * k1o, k2o = acc(th + h / 2 * k1t, om + h / 2 * k1o);
      const double k3t = om + h / 2 * k2o, k3o = acc(th + h / 2 * k2t, om + h / 2 * k2o);
      const double k4t = om + h * k3o, k4o = acc(th + h * k3t, om + h * k3o);
      th += h / 6 * (k1t + 2 * k2t + 2 * k3t + k4t);
      om += h / 6 * (k1o + 2 * k2o + 2 * k3o + k4o);
    }
    out.push_back(th);
  }
  return out;
}

void expect_follows(double damping, double spring, double tau, double seconds) {
  auto w = door_world(damping, spring);
  w->set_arm_state(kArmUp);
  const double I = w->fixture_inertia();
  const int steps = static_cast<int>(seconds / w->timestep());
  const auto ref = reference(I, damping, spring, tau, w->timestep(), steps);
  w->set_fixture_effort(tau);
  double worst = 0, peak = 0;
  for (int s = 0; s < steps; ++s) {
    hold_step(*w, kArmUp);
    worst = std::max(worst, std::abs(w->truth().fixture_position - ref[s]));
    peak = std::max(peak, std::abs(ref[s]));
  }
  ASSERT_GT(peak, 0.2) << "the test should swing the door noticeably";
  EXPECT_LT(worst, 0.05 * peak) << "door inertia " << I << " kg m^2, damping " << damping << ", spring " << spring;
}

TEST(DoorPhysics, FollowsDoorGymDampingAndSpringWithinFivePercent) {
  // DoorGym's middle values: 1.5 N m s/rad, 0.15 N m/rad; 0.15 N m settles at 1 rad.
  expect_follows(1.5, 0.15, 0.15, 40.0);
}

TEST(DoorPhysics, FollowsStiffSpringWithLightDampingWithinFivePercent) {
  expect_follows(0.3, 2.0, 1.5, 10.0);  // underdamped: overshoot and ringing must match too
}

TEST(DoorPhysics, DampingOnlyGivesTerminalVelocityTorqueOverDamping) {
  auto w = door_world(1.9, 0.0);
  w->set_arm_state(kArmUp);
  const double tau = 0.19, time_constant = w->fixture_inertia() / 1.9;
  w->set_fixture_effort(tau);
  const int settle = static_cast<int>(5 * time_constant / w->timestep());
  for (int s = 0; s < settle; ++s) hold_step(*w, kArmUp);
  const double a0 = w->truth().fixture_position;
  for (int s = 0; s < 1000; ++s) hold_step(*w, kArmUp);
  const double rate = (w->truth().fixture_position - a0) / 1.0;
  ASSERT_LT(w->truth().fixture_position, w->config().door().max_angle() - 0.05) << "still swinging freely";
  EXPECT_NEAR(rate, tau / 1.9, 0.05 * tau / 1.9);
}

// 50 N on the handle, normal to the door, pulling (towards the robot) then pushing.
double max_angle_under(World& w, double force, double latch_torque, double seconds) {
  w.set_arm_state(kArmUp);
  w.set_latch_effort(latch_torque);
  double worst = 0;
  for (double sign : {-1.0, 1.0}) {
    const Pose h = w.body_pose("handle");
    // D's x is W's x for these worlds (robot yaw 0): -x pulls towards the robot.
    w.set_external_force("handle", h.p, {sign * force, 0, 0});
    for (int s = 0; s < static_cast<int>(seconds / w.timestep()); ++s) {
      hold_step(w, kArmUp);
      worst = std::max(worst, std::abs(w.truth().fixture_position));
    }
  }
  return worst;
}

TEST(DoorPhysics, LockedDoorDoesNotMoveUnder50NEvenWithTheLeverTurned) {
  auto w = test::load("locked");
  const double play = w->config().door().latch_play();
  EXPECT_LT(max_angle_under(*w, 50.0, 3.0, 2.0), play + 1e-3);
  EXPECT_TRUE(w->truth().latched);
  EXPECT_GT(w->truth().latch_angle, w->config().door().handle().latch_angle()) << "the lever did turn";
}

TEST(DoorPhysics, LatchHoldsUntilTheLeverPassesItsLatchAngle) {
  auto w = test::load("default");
  const double play = w->config().door().latch_play();
  // Lever untouched: the latch holds against 50 N.
  EXPECT_LT(max_angle_under(*w, 50.0, 0.0, 1.0), play + 1e-3);
  // A torque that turns the lever but not past the latch angle: spring 1.2 N m/rad, preload
  // 0.3 N m, the lever's own weight about 0.15 N m -> about 0.37 rad.
  EXPECT_LT(max_angle_under(*w, 50.0, 0.6, 1.0), play + 1e-3);
  EXPECT_GT(w->truth().latch_angle, 0.2);
  EXPECT_LT(w->truth().latch_angle, w->config().door().handle().latch_angle());
  // Past it (2 N m reaches the 0.9 rad stop): the door opens towards the robot.
  w->set_latch_effort(2.0);
  w->set_external_force("handle", w->body_pose("handle").p, {-50, 0, 0});
  for (int s = 0; s < 1500; ++s) hold_step(*w, kArmUp);
  EXPECT_FALSE(w->truth().latched);
  EXPECT_GT(w->truth().fixture_position, 0.1);
}

TEST(DoorPhysics, BlockedDoorStopsAtTheObstacle) {
  auto w = test::load("blocked");
  w->set_arm_state(kArmUp);
  w->set_latch_effort(2.0);
  for (int s = 0; s < 300; ++s) hold_step(*w, kArmUp);  // lever turned, latch released
  double worst = 0;
  for (int s = 0; s < 4000; ++s) {
    w->set_external_force("handle", w->body_pose("handle").p, {-40, 0, 0});
    hold_step(*w, kArmUp);
    worst = std::max(worst, w->truth().fixture_position);
  }
  EXPECT_GT(worst, 0.24);
  EXPECT_LT(worst, 0.25 + 0.005);
}

TEST(DrawerPhysics, TravelIsBoundedBothWays) {
  auto w = test::load("drawer");
  const double travel = w->config().drawer().travel();
  w->set_arm_state(kArmUp);
  auto push = [&](double f, double seconds, double& lo, double& hi) {
    for (int s = 0; s < static_cast<int>(seconds / w->timestep()); ++s) {
      w->set_external_force("handle", w->body_pose("handle").p, {f, 0, 0});
      hold_step(*w, kArmUp);
      lo = std::min(lo, w->truth().fixture_position);
      hi = std::max(hi, w->truth().fixture_position);
    }
  };
  double lo = 0, hi = 0;
  push(-30.0, 3.0, lo, hi);  // out
  EXPECT_TRUE(w->truth().is_drawer);
  EXPECT_NEAR(w->truth().fixture_position, travel, 0.002) << "30 N pulls it to its end stop";
  EXPECT_LT(hi, travel + 0.005) << "the stop gives way by millimetres at most";
  push(30.0, 3.0, lo, hi);  // back in
  EXPECT_NEAR(w->truth().fixture_position, 0.0, 0.002);
  EXPECT_GT(lo, -0.005);
  push(-30.0, 3.0, lo, hi);  // out again: the same end
  EXPECT_NEAR(w->truth().fixture_position, travel, 0.002);
}

TEST(DrawerPhysics, LockedDrawerDoesNotMove) {
  ajar::config::World cfg = load_world(test::world_path("drawer"));
  cfg.mutable_drawer()->set_locked(true);
  const std::string path = test::world_path("drawer");
  World w(cfg, load_robot(resolve_relative_to(path, cfg.robot())), path, {});
  EXPECT_LT(max_angle_under(w, 50.0, 0.0, 1.0), cfg.drawer().latch_play() + 1e-3);
}

}  // namespace
}  // namespace ajar::sim
