// The node's conversions, without a participant: CameraFrame -> FrameView, Observation ->
// DoorObservation (every field), poses with a bad quaternion rejected.
#include <gtest/gtest.h>

#include "messages.hpp"

namespace ajar::perception {
namespace {

TEST(Messages, ObservationToMessage) {
  Observation o;
  o.found = true;
  o.strategy = "recognition";
  o.reason = "recognised lever_round_13";
  o.door_normal_W = Eigen::Vector3d(-1, 0, 0);
  o.door_offset = 1.5;
  o.hinge_side = HingeSide::kLeft;
  o.hinge_axis_point_W = Eigen::Vector3d(1.5, 0.45, 0);
  o.X_WH.translation() = Eigen::Vector3d(1.44, -0.3, 1.0);
  o.handle_type = "lever";
  o.confidence = 0.8;
  o.grasp_point_W = Eigen::Vector3d(1.44, -0.33, 1.0);
  o.approach_W = Eigen::Vector3d(1, 0, 0);
  o.finger_axis_W = Eigen::Vector3d(0, 0, 1);
  builtin_interfaces::msg::Time t;
  t.sec(12);
  const auto m = to_message(o, "task-7", t, 42);
  EXPECT_EQ(m.status(), ajar::msg::DoorObservation_Constants::FOUND);
  EXPECT_EQ(m.hinge_side(), ajar::msg::DoorObservation_Constants::HINGE_LEFT);
  EXPECT_EQ(m.task_id(), "task-7");
  EXPECT_EQ(m.header().stamp().sec(), 12);
  EXPECT_EQ(m.header().frame_id(), "world");
  EXPECT_EQ(m.frame_sequence(), 42u);
  EXPECT_DOUBLE_EQ(m.X_WH().position().y(), -0.3);
  EXPECT_DOUBLE_EQ(m.X_WH().orientation().w(), 1.0);
  EXPECT_DOUBLE_EQ(m.finger_axis_W().z(), 1.0);
  EXPECT_DOUBLE_EQ(m.confidence(), 0.8);
  o.found = false;
  const auto nf = to_message(o, "task-7", t, 43);
  EXPECT_EQ(nf.status(), ajar::msg::DoorObservation_Constants::NOT_FOUND);
  EXPECT_EQ(nf.handle_type(), "unknown");
  EXPECT_EQ(nf.confidence(), 0.0);
}

TEST(Messages, FrameViewAndPoses) {
  auto f = std::make_unique<ajar::msg::CameraFrame>();
  f->width(640);
  f->height(480);
  f->fx(594.2);
  f->X_WC().orientation().w(1.0);
  FrameView v = view_of(*f);
  EXPECT_EQ(v.width, 640);
  EXPECT_EQ(v.depth_mm, f->depth_mm().data());  // a view, not a copy
  EXPECT_TRUE(v.X_WC.matrix().allFinite());
  f->X_WC().orientation().w(0.0);  // all-zero quaternion: no pose
  v = view_of(*f);
  EXPECT_FALSE(v.X_WC.matrix().allFinite());
  EXPECT_FALSE(frame_problem(v).empty());
  f->width(100000);  // claims more than the arrays hold
  EXPECT_EQ(view_of(*f).width, 0);
}

}  // namespace
}  // namespace ajar::perception
