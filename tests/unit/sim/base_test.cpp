// The omnidirectional base (lever_pull_far: the robot 1.5 m from the door, seed 001): velocity
// commands in the base frame B move the base, and the Kinect and the gripper ride along; the
// base pose (x, y, yaw in W) is what ArmState.base_pose reports. The mobile robot file equals
// the fixed one but for has_base.
#include <gtest/gtest.h>

#include <cmath>

#include <google/protobuf/util/message_differencer.h>

#include "ajar/sim/world_file.hpp"
#include "sim_test_util.hpp"

namespace ajar::sim {
namespace {

void run(World& w, const std::array<double, 7>& q, double seconds) {
  const int steps = static_cast<int>(std::lround(seconds / w.timestep()));
  for (int k = 0; k < steps; ++k) test::hold_step(w, q);
}

TEST(MobileBase, FarStartWorldStandsAboutOneAndAHalfMetresFromTheDoor) {
  auto w = test::load("lever_pull_far", {}, test::noise_off());
  ASSERT_TRUE(w->robot().has_base());
  const Pose D = w->body_pose("fixture_frame");  // door frame D in W
  EXPECT_NEAR(D.p[0], 1.55, 1e-9) << "door face 1.55 m ahead of the base";
  EXPECT_TRUE(w->truth().latched);
  const ArmReading a = w->arm();
  EXPECT_NEAR(a.base[0], 0.0, 1e-9);
  EXPECT_NEAR(a.base[1], 0.0, 1e-9);
  EXPECT_NEAR(a.base[2], 0.0, 1e-9);
}

TEST(MobileBase, VelocityCommandsMoveTheBaseAndTheCameraAndGripperWithIt) {
  auto w = test::load("lever_pull_far", {}, test::noise_off());
  const auto q = test::start_q(*w);
  run(*w, q, 0.2);
  const Pose C0 = w->camera_pose(), G0 = w->site_pose("tcp");
  // 0.2 m/s forward for 2 s: 0.4 m along W's x (B = W at start), minus the actuator's lag.
  w->set_base_velocity(0.2, 0.0, 0.0);
  run(*w, q, 2.0);
  w->set_base_velocity(0.0, 0.0, 0.0);
  run(*w, q, 0.5);
  ArmReading a = w->arm();
  EXPECT_NEAR(a.base[0], 0.4, 0.02);
  EXPECT_NEAR(a.base[1], 0.0, 0.005);
  EXPECT_NEAR(a.base[2], 0.0, 0.005);
  const Pose C1 = w->camera_pose(), G1 = w->site_pose("tcp");
  EXPECT_NEAR(C1.p[0] - C0.p[0], a.base[0], 0.005) << "the Kinect rides on the base";
  EXPECT_NEAR(C1.p[1] - C0.p[1], 0.0, 0.005);
  EXPECT_NEAR(G1.p[0] - G0.p[0], a.base[0], 0.01) << "the arm rides on the base";
  // Stopped: it stays.
  const double x_stop = a.base[0];
  run(*w, q, 0.5);
  EXPECT_NEAR(w->arm().base[0], x_stop, 0.002);

  // Turn a quarter left, then "forward" in B is +y in W.
  w->set_base_velocity(0.0, 0.0, M_PI / 4);
  run(*w, q, 2.0);
  w->set_base_velocity(0.0, 0.0, 0.0);
  run(*w, q, 0.5);
  a = w->arm();
  EXPECT_NEAR(a.base[2], M_PI / 2, 0.05);
  const Pose C2 = w->camera_pose();
  // The optical axis (C's z, third column of R_WC) turned a quarter about W's z with the base:
  // (x, y, z) -> (-y, x, z) (the Kinect looks forward and somewhat down).
  EXPECT_NEAR(C2.R[2], -C0.R[5], 0.05) << "the camera turned with the base";
  EXPECT_NEAR(C2.R[5], C0.R[2], 0.05) << "the camera turned with the base";
  EXPECT_NEAR(C2.R[8], C0.R[8], 0.01);
  const double y0 = a.base[1];
  w->set_base_velocity(0.2, 0.0, 0.0);
  run(*w, q, 1.0);
  w->set_base_velocity(0.0, 0.0, 0.0);
  run(*w, q, 0.5);
  a = w->arm();
  EXPECT_NEAR(a.base[1] - y0, 0.2, 0.02) << "B's forward is W's +y after the turn";
  EXPECT_NEAR(a.base[0], x_stop, 0.02);
}

TEST(MobileBase, MobileRobotFileEqualsTheFixedOneButForTheBase) {
  const char* root = std::getenv("AJAR_SOURCE_DIR");
  const std::string src = root ? root : ".";
  auto fixed = load_robot(src + "/deployments/robots/iiwa14.pbtxt");
  const auto mobile = load_robot(src + "/hw_emulators/worlds/robots/iiwa14_mobile.pbtxt");
  EXPECT_FALSE(fixed.has_base());
  EXPECT_TRUE(mobile.has_base());
  fixed.set_has_base(true);
  std::string diff;
  google::protobuf::util::MessageDifferencer d;
  d.ReportDifferencesToString(&diff);
  EXPECT_TRUE(d.Compare(fixed, mobile)) << "hw_emulators/worlds/robots/iiwa14_mobile.pbtxt drifted from "
                                           "deployments/robots/iiwa14.pbtxt:\n" << diff;
}

}  // namespace
}  // namespace ajar::sim
