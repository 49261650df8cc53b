// Strategy "geometric" (seed 001 IV) on synthetic Kinect v1 frames: handle position within
// 1.5 cm and door normal within 3 degrees at several poses, for lever, knob, cabinet bar and
// vertical pull handle (seed 001's size filter, read along each cluster's own long axis).
#include <gtest/gtest.h>

#include <limits>

#include "ajar/perception/door_geometry.hpp"
#include "scene_helpers.hpp"

namespace ajar::perception {
namespace {

using test::Pose;

// Scenes built here from primitives, in W (x forward, y left, z up), the camera 1.35 m up.
synthetic::Primitive box(const Eigen::Vector3d& centre, const Eigen::Vector3d& half, synthetic::Label label) {
  synthetic::Primitive b;
  b.kind = synthetic::Primitive::Kind::kBox;
  b.X_WP.translation() = centre;
  b.size = half;
  b.label = label;
  return b;
}

Observation detect_in(const synthetic::Scene& scene, const Eigen::Vector3d& camera_W, const Eigen::Vector3d& designated_W,
                      double pitch_down = 0.35) {
  synthetic::KinectNoise noise;
  noise.seed = 3;
  const Frame frame = synthetic::render(scene, Intrinsics{}, synthetic::camera_pose(camera_W, 0.0, pitch_down), 640, 480, noise);
  DetectorInput in;
  in.frame = frame.view();
  in.p_W_designated = designated_W;
  DetectorParams params;
  params.strategy = "geometric";
  return make_detector(params, nullptr)->detect(in);
}

// A drawer front 45 cm wide and 20 cm tall at 1.0-1.2 m, with a 22 cm bar 6 cm out, and
// nothing at 0.9 m: the scan must be taken at the designated point's height, and keep the
// surface behind the bar (the nearest return leaves two pieces of about 10 cm, under the 30 cm
// a door line needs). Failed with a scan at 0.9 m ("no door: ... 0 segments").
TEST(GeometricDrawer, FrontAtAnotherHeightIsFoundAtTheDesignatedHeight) {
  synthetic::Scene scene;
  const double x_front = 0.95, z = 1.10;
  scene.primitives.push_back(box({x_front + 0.01, 0.0, z}, {0.01, 0.225, 0.10}, synthetic::Label::kDoor));
  scene.primitives.push_back(box({x_front - 0.06, 0.0, z}, {0.006, 0.11, 0.006}, synthetic::Label::kHandle));
  for (double y : {-0.09, 0.09})
    scene.primitives.push_back(box({x_front - 0.03, y, z}, {0.03, 0.004, 0.004}, synthetic::Label::kHandle));
  const Observation obs = detect_in(scene, {0.0, 0.0, 1.35}, {x_front - 0.05, 0.01, z + 0.01});
  ASSERT_TRUE(obs.found) << obs.reason;
  EXPECT_LT(test::angle_deg(obs.door_normal_W, -Eigen::Vector3d::UnitX()), 3.0);
  EXPECT_NEAR(obs.grasp_point_W.z(), z, 0.015);
  EXPECT_NEAR(obs.grasp_point_W.x(), x_front - 0.06, 0.015);
  EXPECT_EQ(obs.fixture, "drawer") << "the front ends 10 cm above the bar";
}

// The same bar on a door leaf 2 m tall: the plane goes on above the handle, so it is a door.
TEST(GeometricDoor, APlaneThatGoesOnAboveTheHandleIsADoor) {
  synthetic::Scene scene;
  const double x_front = 0.95, z = 1.10;
  scene.primitives.push_back(box({x_front + 0.02, 0.0, 1.0}, {0.02, 0.45, 1.0}, synthetic::Label::kDoor));
  scene.primitives.push_back(box({x_front - 0.06, 0.0, z}, {0.006, 0.11, 0.006}, synthetic::Label::kHandle));
  for (double y : {-0.09, 0.09})
    scene.primitives.push_back(box({x_front - 0.03, y, z}, {0.03, 0.004, 0.004}, synthetic::Label::kHandle));
  const Observation obs = detect_in(scene, {0.0, 0.0, 1.35}, {x_front - 0.05, 0.01, z + 0.01});
  ASSERT_TRUE(obs.found) << obs.reason;
  EXPECT_EQ(obs.fixture, "door");
}

// The robot's own gripper in view below the handle at a close start (the random worlds' 0.75 m):
// a finger-like bar 12-18 cm out of the door, and the handle itself out of view. It was taken
// for a vertical pull handle (21 cm from the true one, issue 13's campaign, seed 1 world 2);
// nothing that far out of a door is a handle.
TEST(GeometricDoor, SomethingFartherOutThanAnyHandleIsNotTheHandle) {
  synthetic::Scene scene;
  const double x_door = 0.80;
  scene.primitives.push_back(box({x_door + 0.02, 0.0, 1.0}, {0.02, 0.45, 1.0}, synthetic::Label::kDoor));
  scene.primitives.push_back(box({x_door - 0.15, -0.05, 0.95}, {0.03, 0.008, 0.06}, synthetic::Label::kNone));
  const Observation obs = detect_in(scene, {0.0, 0.0, 1.35}, {x_door - 0.06, -0.05, 0.97});
  EXPECT_FALSE(obs.found) << "took the thing 15 cm out of the door for a " << obs.handle_type << " at "
                          << obs.grasp_point_W.transpose();
}

// A flat thing on the door where a person points, 30 cm long and 8 cm tall, 5 cm out (a letter
// box flap, a sign): seed 001's single "at most 10 cm tall" let it pass as a lever. An elongated
// grip is at most grip_max_thickness (5 cm) thick; only a round knob may be 10 cm across.
TEST(GeometricDoor, ASlabIsNotAHandle) {
  synthetic::Scene scene;
  const double x_door = 1.0;
  scene.primitives.push_back(box({x_door + 0.02, 0.0, 1.0}, {0.02, 0.45, 1.0}, synthetic::Label::kDoor));
  scene.primitives.push_back(box({x_door - 0.045, 0.0, 1.0}, {0.005, 0.15, 0.04}, synthetic::Label::kNone));
  for (double y : {-0.1, 0.1})
    scene.primitives.push_back(box({x_door - 0.02, y, 1.0}, {0.02, 0.01, 0.01}, synthetic::Label::kNone));
  const Observation obs = detect_in(scene, {0.0, 0.0, 1.35}, {x_door - 0.05, 0.0, 1.0});
  EXPECT_FALSE(obs.found) << "took a 30 x 8 cm slab for a " << obs.handle_type;
  EXPECT_NE(obs.reason.find("over 5 cm thick"), std::string::npos) << obs.reason;
}

TEST(HandleSizeLimits, PerShape) {
  DetectorParams p;
  EXPECT_EQ(handle_size_problem(0.06, 0.06, p), "");   // a 6 cm knob
  EXPECT_EQ(handle_size_problem(0.12, 0.025, p), "");  // a lever
  EXPECT_EQ(handle_size_problem(0.02, 0.30, p), "");   // a vertical pull handle
  EXPECT_NE(handle_size_problem(0.12, 0.10, p), "");   // round-ish and 12 cm: no knob is that big
  EXPECT_NE(handle_size_problem(0.30, 0.08, p), "");   // elongated and 8 cm thick
  EXPECT_NE(handle_size_problem(0.03, 0.02, p), "");   // under 4 cm
}

// A bar seen from straight ahead, its two posts (thinner than the bar) hidden behind it: no
// mount in sight. A lever always shows its rosette; this was called a lever whose "pivot was not
// seen" (issue 13's campaign: the drawer bars the colour strategy called levers).
TEST(GeometricDoor, ABarWithItsPostsHiddenIsABar) {
  synthetic::Scene scene;
  const double x_door = 0.9, z = 1.0;
  scene.primitives.push_back(box({x_door + 0.02, 0.0, 1.0}, {0.02, 0.45, 1.0}, synthetic::Label::kDoor));
  scene.primitives.push_back(box({x_door - 0.06, 0.0, z}, {0.011, 0.09, 0.011}, synthetic::Label::kHandle));
  for (double y : {-0.075, 0.075})
    scene.primitives.push_back(box({x_door - 0.025, y, z}, {0.025, 0.005, 0.005}, synthetic::Label::kHandle));
  const Observation obs = detect_in(scene, {0.0, 0.0, z}, {x_door - 0.05, 0.01, z + 0.01}, 0.0);
  ASSERT_TRUE(obs.found) << obs.reason;
  EXPECT_EQ(obs.handle_type, "bar") << obs.reason;
}

// A door flush with its wall shows no edge in depth (the campaign's doors: hinge side unknown
// for every knob and pull, and for recognition's levers). A lever's free end points to the hinge.
TEST(DescribeDoor, WithNoEdgeInSightALeverPointsToTheHinge) {
  const DoorPlane plane = make_plane(Eigen::Vector3d(-1, 0, 0), Eigen::Vector3d(1.0, 0, 0), Eigen::Vector3d::Zero());
  const Eigen::Isometry3d X_WD = door_frame(plane, Eigen::Vector3d(1.0, 0.2, 1.0));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const double side : {1.0, -1.0}) {  // free end to the robot's left (+y), then right
    Observation obs;
    obs.handle_type = "lever";
    obs.X_WH.translation() = Eigen::Vector3d(0.94, 0.2, 1.0);
    obs.X_WH.linear().col(0) = Eigen::Vector3d(0, side, 0);
    obs.X_WH.linear().col(2) = plane.n_W;
    obs.X_WH.linear().col(1) = plane.n_W.cross(Eigen::Vector3d(0, side, 0));
    describe_door(plane, X_WD, nan, nan, obs);
    EXPECT_EQ(obs.hinge_side, side > 0 ? HingeSide::kLeft : HingeSide::kRight);
  }
  Observation knob;  // no such cue for a knob: unknown, not a guess
  knob.handle_type = "knob";
  knob.X_WH.translation() = Eigen::Vector3d(0.94, 0.2, 1.0);
  describe_door(plane, X_WD, nan, nan, knob);
  EXPECT_EQ(knob.hinge_side, HingeSide::kUnknown);
}

class Geometric : public ::testing::TestWithParam<Pose> {};

TEST_P(Geometric, FindsDoorAndHandle) {
  const Pose pose = GetParam();
  const auto rv = test::view_of(pose);
  DetectorParams params;
  params.strategy = "geometric";
  const auto det = make_detector(params, nullptr);
  const Observation obs = det->detect(test::input_of(rv));
  ASSERT_TRUE(obs.found) << test::describe(pose) << ": " << obs.reason;
  EXPECT_EQ(obs.strategy, "geometric");
  EXPECT_LT(test::angle_deg(obs.door_normal_W, rv.truth.normal_W), 3.0) << test::describe(pose);
  EXPECT_LT((obs.X_WH.translation() - rv.truth.p_WH).norm(), 0.015)
      << test::describe(pose) << ": found " << obs.X_WH.translation().transpose() << " true " << rv.truth.p_WH.transpose();
  EXPECT_EQ(obs.handle_type, rv.truth.type) << test::describe(pose) << ": " << obs.reason;
  EXPECT_NEAR(obs.handle_height, rv.truth.p_WH.z(), 0.015);
  // The plane offset agrees with the true door surface at the handle.
  EXPECT_NEAR(rv.truth.normal_W.dot(obs.X_WH.translation()) + rv.truth.offset,
              obs.door_normal_W.dot(obs.X_WH.translation()) + obs.door_offset, 0.01);
  EXPECT_NEAR(obs.approach_W.dot(obs.door_normal_W), -1.0, 1e-9);
  if (rv.truth.type == "lever") {
    EXPECT_LT((obs.knob_center_W - rv.truth.pivot_W).norm(), 0.03) << "lever pivot";
    EXPECT_EQ(obs.hinge_side, pose.hinge_left ? HingeSide::kLeft : HingeSide::kRight);
  }
}

INSTANTIATE_TEST_SUITE_P(Poses, Geometric,
                         ::testing::Values(Pose{"lever_round_13", 0, 1.5, 0.3, false},
                                           Pose{"lever_round_13", 20, 1.3, 0.35, true},
                                           Pose{"lever_round_15", -25, 1.6, 0.25, false},
                                           Pose{"lever_flat_13", 10, 1.2, 0.4, true},
                                           Pose{"knob_sphere_55", 0, 1.2, 0.3, false},
                                           Pose{"knob_sphere_65", -15, 1.4, 0.3, true},
                                           Pose{"bar_round_23", 15, 1.3, 0.3, false},
                                           Pose{"pull_round_25", 0, 1.3, 0.3, false},
                                           Pose{"pull_square_22", -15, 1.2, 0.35, true},
                                           Pose{"pull_round_32", 10, 1.5, 0.3, false}),
                         test::PoseName());

}  // namespace
}  // namespace ajar::perception
