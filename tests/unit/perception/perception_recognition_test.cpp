// Strategy "recognition" (seed 002 III) with a knowledge base built in the test from a subset of
// the catalogue (the full one is `ajar kb build`): on views not used to build it, the door
// normal within 3 degrees, the handle within 1.5 cm, the type recognised, the grasp by the type's
// pattern; a look-alike distractor gives NOT_FOUND.
#include <gtest/gtest.h>

#include "ajar/perception/template_library.hpp"
#include "config/knowledge_base.pb.h"
#include "scene_helpers.hpp"

namespace ajar::perception {
namespace {

using test::Pose;

class Recognition : public ::testing::TestWithParam<Pose> {
 public:
  static void SetUpTestSuite() {
    KbBuildOptions opt;
    opt.objects = {"lever_round_13", "lever_flat_13", "knob_sphere_55", "knob_cylinder_48", "pull_round_25",
                   "bar_round_17", "thermostat", "coat_hook", "cube_6"};
    opt.views_per_object = 12;
    opt.store_points = false;
    library_ = std::make_shared<const TemplateLibrary>(build_knowledge_base(opt, nullptr));
  }
  static void TearDownTestSuite() { library_.reset(); }
  static std::shared_ptr<const TemplateLibrary> library_;
};
std::shared_ptr<const TemplateLibrary> Recognition::library_;

TEST_P(Recognition, FindsDoorHandleAndType) {
  const Pose pose = GetParam();
  const auto rv = test::view_of(pose, 21);  // seed and pose off the template grid
  DetectorParams params;
  params.strategy = "recognition";
  const Observation obs = make_detector(params, library_)->detect(test::input_of(rv));
  ASSERT_TRUE(obs.found) << test::describe(pose) << ": " << obs.reason;
  EXPECT_EQ(obs.strategy, "recognition");
  EXPECT_LT(test::angle_deg(obs.door_normal_W, rv.truth.normal_W), 3.0) << test::describe(pose);
  EXPECT_LT((obs.X_WH.translation() - rv.truth.p_WH).norm(), 0.015)
      << test::describe(pose) << ": found " << obs.X_WH.translation().transpose() << " true " << rv.truth.p_WH.transpose();
  EXPECT_EQ(obs.handle_type, rv.truth.type) << obs.reason;
  EXPECT_GT(obs.confidence, 0.5);
  EXPECT_LE(obs.confidence, 1.0);
  if (obs.handle_type == "lever") {
    // Seed 002 type 2: alpha = 0.35 of the length from the free end, i.e. on the free side of the centre.
    const Eigen::Vector3d x_H = obs.X_WH.linear().col(0);
    EXPECT_GT((obs.grasp_point_W - obs.X_WH.translation()).dot(x_H), 0.01);
    EXPECT_LT((obs.knob_center_W - rv.truth.pivot_W).norm(), 0.03);
  } else if (obs.handle_type == "knob") {
    EXPECT_LT((obs.knob_center_W - rv.truth.pivot_W).norm(), 0.015);
    EXPECT_LT((obs.grasp_point_W - obs.X_WH.translation()).norm(), 1e-9);
  }
}

INSTANTIATE_TEST_SUITE_P(Poses, Recognition,
                         ::testing::Values(Pose{"lever_round_13", 7, 1.35, 0.33, false},
                                           Pose{"lever_round_13", -22, 1.25, 0.3, true},
                                           Pose{"knob_sphere_55", 12, 1.45, 0.35, false},
                                           Pose{"knob_cylinder_48", -8, 1.3, 0.28, true},
                                           Pose{"pull_round_25", 20, 1.4, 0.3, false},
                                           Pose{"bar_round_17", -5, 1.2, 0.38, true}),
                         test::PoseName());

TEST_F(Recognition, DistractorIsNotAHandle) {
  const auto rv = test::view_of({"thermostat", 5, 1.3, 0.3, false}, 22);
  DetectorParams params;
  params.strategy = "recognition";
  const Observation obs = make_detector(params, library_)->detect(test::input_of(rv));
  EXPECT_FALSE(obs.found);
  EXPECT_NE(obs.reason.find("thermostat"), std::string::npos) << obs.reason;
}

TEST_F(Recognition, CvfhAlsoRecognises) {
  const auto rv = test::view_of({"knob_sphere_55", 3, 1.3, 0.3, false}, 23);
  DetectorParams params;
  params.strategy = "recognition";
  params.descriptor = "cvfh";
  const Observation obs = make_detector(params, library_)->detect(test::input_of(rv));
  ASSERT_TRUE(obs.found) << obs.reason;
  EXPECT_EQ(obs.handle_type, "knob");
}

}  // namespace
}  // namespace ajar::perception
