// Bad frames never crash and never make up a pose: all invalid depth, the designated point
// outside the view or behind the camera, NaNs in the point / intrinsics / pose, no door, no
// colour image, for every strategy.
#include <gtest/gtest.h>

#include <limits>

#include "ajar/perception/template_library.hpp"
#include "config/knowledge_base.pb.h"
#include "scene_helpers.hpp"

namespace ajar::perception {
namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();

// A library with one template is enough to construct the recognition strategy.
std::shared_ptr<const TemplateLibrary> tiny_library() {
  ajar::config::KnowledgeBase kb;
  auto* t = kb.add_templates();
  t->set_object("x");
  t->set_handle_type("lever");
  auto* v = t->add_views();
  for (int i = 0; i < 308; ++i) v->add_vfh(1.0f);
  return std::make_shared<const TemplateLibrary>(kb);
}

class BadFrames : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    params_.strategy = GetParam();
    det_ = make_detector(params_, tiny_library());
    rv_ = test::view_of({"lever_round_13", 0, 1.4, 0.3, false});
  }
  void expect_not_found(const DetectorInput& in, const std::string& needle) {
    const Observation o = det_->detect(in);
    EXPECT_FALSE(o.found);
    EXPECT_EQ(o.strategy, GetParam());
    EXPECT_FALSE(o.reason.empty());
    EXPECT_NE(o.reason.find(needle), std::string::npos) << "reason: " << o.reason;
  }
  DetectorParams params_;
  std::unique_ptr<DoorDetector> det_;
  RenderedView rv_;
};

TEST_P(BadFrames, AllInvalidDepth) {
  Frame f = rv_.frame;
  std::fill(f.depth_mm.begin(), f.depth_mm.end(), 0);
  DetectorInput in;
  in.frame = f.view();
  in.p_W_designated = rv_.designated_W;
  expect_not_found(in, "no valid depth");
}

TEST_P(BadFrames, PointOutsideTheView) {
  DetectorInput in = test::input_of(rv_);
  in.p_W_designated = Eigen::Vector3d(1.5, 3.0, 1.0);  // far to the left
  expect_not_found(in, "outside the 640x480 image");
  in.p_W_designated = Eigen::Vector3d(-1.0, 0.0, 1.0);  // behind the robot
  expect_not_found(in, "behind the camera");
}

TEST_P(BadFrames, NaNs) {
  DetectorInput in = test::input_of(rv_);
  in.p_W_designated = Eigen::Vector3d(kNaN, 0, 1);
  expect_not_found(in, "not finite");
  in = test::input_of(rv_);
  in.frame.K.fx = kNaN;
  expect_not_found(in, "intrinsics");
  in = test::input_of(rv_);
  in.frame.X_WC.matrix()(0, 3) = kNaN;
  expect_not_found(in, "X_WC");
  in = test::input_of(rv_);
  in.frame.depth_mm = nullptr;
  expect_not_found(in, "no depth buffer");
}

TEST_P(BadFrames, NoDoor) {
  synthetic::DoorSceneSpec s;
  s.with_door = false;  // a plain wall, no door, no handle
  const auto scene = synthetic::make_door_scene(s);
  const Frame f = synthetic::render(scene.scene, Intrinsics{}, synthetic::camera_pose({0, 0, 1.3}, 0, 0.2), 640, 480,
                                    synthetic::KinectNoise{});
  DetectorInput in;
  in.frame = f.view();
  in.p_W_designated = Eigen::Vector3d(1.45, 0.3, 1.0);
  const Observation o = det_->detect(in);
  EXPECT_FALSE(o.found) << GetParam() << " found a handle on a bare wall";
  EXPECT_FALSE(o.reason.empty());
}

TEST_P(BadFrames, NothingInFront) {
  // Only the floor far below the point: the point is in view but the volume around it is empty.
  synthetic::Scene scene;
  synthetic::Primitive floor;
  floor.X_WP.translation() = Eigen::Vector3d(2.5, 0, -0.01);
  floor.size = Eigen::Vector3d(3, 3, 0.01);
  scene.primitives.push_back(floor);
  const Frame f = synthetic::render(scene, Intrinsics{}, synthetic::camera_pose({0, 0, 1.3}, 0, 0.3), 640, 480,
                                    synthetic::KinectNoise{});
  DetectorInput in;
  in.frame = f.view();
  in.p_W_designated = Eigen::Vector3d(1.5, 0.0, 1.0);
  const Observation o = det_->detect(in);
  EXPECT_FALSE(o.found);
  EXPECT_FALSE(o.reason.empty());
}

INSTANTIATE_TEST_SUITE_P(Strategies, BadFrames, ::testing::Values("geometric", "recognition", "colour"));

TEST(BadFramesColour, NoColourImage) {
  auto rv = test::view_of({"lever_round_13", 0, 1.4, 0.3, false});
  rv.frame.rgb.clear();
  DetectorParams p;
  p.strategy = "colour";
  const Observation o = make_detector(p, nullptr)->detect(test::input_of(rv));
  EXPECT_FALSE(o.found);
  EXPECT_NE(o.reason.find("no colour image"), std::string::npos) << o.reason;
}

TEST(BadConfig, UnknownStrategyAndMissingLibrary) {
  DetectorParams p;
  p.strategy = "telepathy";
  EXPECT_THROW(make_detector(p, nullptr), std::invalid_argument);
  p.strategy = "recognition";
  EXPECT_THROW(make_detector(p, nullptr), std::invalid_argument);
  EXPECT_THROW(TemplateLibrary::load("/nonexistent/kb.pb"), std::runtime_error);
}

}  // namespace
}  // namespace ajar::perception
