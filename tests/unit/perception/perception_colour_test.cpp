// Strategy "colour" (seed 000 III): door by its colour, the handle as the non-door region inside
// it. Handle position within 1.5 cm, door normal within 3 degrees, lever, knob and pull handles.
#include <gtest/gtest.h>

#include "scene_helpers.hpp"

namespace ajar::perception {
namespace {

using test::Pose;

class Colour : public ::testing::TestWithParam<Pose> {};

TEST_P(Colour, FindsDoorAndHandle) {
  const Pose pose = GetParam();
  const auto rv = test::view_of(pose, 11);
  DetectorParams params;
  params.strategy = "colour";
  const Observation obs = make_detector(params, nullptr)->detect(test::input_of(rv));
  ASSERT_TRUE(obs.found) << test::describe(pose) << ": " << obs.reason;
  EXPECT_EQ(obs.strategy, "colour");
  EXPECT_LT(test::angle_deg(obs.door_normal_W, rv.truth.normal_W), 3.0) << test::describe(pose);
  EXPECT_LT((obs.X_WH.translation() - rv.truth.p_WH).norm(), 0.015)
      << test::describe(pose) << ": found " << obs.X_WH.translation().transpose() << " true " << rv.truth.p_WH.transpose();
  EXPECT_EQ(obs.handle_type, rv.truth.type) << test::describe(pose) << ": " << obs.reason;
  EXPECT_EQ(obs.hinge_side, pose.hinge_left ? HingeSide::kLeft : HingeSide::kRight) << obs.reason;
  EXPECT_LT((obs.hinge_axis_point_W - rv.truth.hinge_point_W).norm(), 0.1);
}

INSTANTIATE_TEST_SUITE_P(Poses, Colour,
                         ::testing::Values(Pose{"lever_round_13", 0, 1.5, 0.3, false},
                                           Pose{"lever_round_11", 25, 1.3, 0.35, true},
                                           Pose{"knob_sphere_55", -20, 1.4, 0.3, true},
                                           Pose{"knob_mushroom_60", 10, 1.2, 0.4, true},
                                           Pose{"pull_round_25", 0, 1.3, 0.2, false},
                                           Pose{"pull_round_32", -15, 1.6, 0.25, true}),
                         test::PoseName());

TEST(Colour, FixedColourModelFromParameters) {
  const auto rv = test::view_of({"lever_round_13", 5, 1.4, 0.3, false}, 12);
  DetectorParams params;
  params.strategy = "colour";
  params.door_colour_rgb = {150, 100, 60};
  EXPECT_TRUE(make_detector(params, nullptr)->detect(test::input_of(rv)).found);
  // The knob next to the latch edge seen obliquely, the point clicked beside it: the wall fills
  // half the image around the point, the learnt model is ambiguous; the fixed one is not.
  const auto edge = test::view_of({"knob_sphere_55", -20, 1.4, 0.3, false}, 11);
  const Observation at_edge = make_detector(params, nullptr)->detect(test::input_of(edge));
  ASSERT_TRUE(at_edge.found) << at_edge.reason;
  EXPECT_LT((at_edge.X_WH.translation() - edge.truth.p_WH).norm(), 0.015);
  params.door_colour_rgb = {20, 200, 20};  // a green door is not there
  const Observation obs = make_detector(params, nullptr)->detect(test::input_of(rv));
  EXPECT_FALSE(obs.found);
  EXPECT_NE(obs.reason.find("door-coloured"), std::string::npos) << obs.reason;
}

}  // namespace
}  // namespace ajar::perception
