// The planner as a separate process (build/bin/ajar_planner) against this test playing
// perception, an ideal arm (the gripper is where the last equilibrium point put it), the F/T and
// tactile drivers and the monitor (domain kPlannerNode). Checks that a goal with an observation starts the
// grasp with continuous TRACK equilibrium points and an open gripper, that a stale wrench or
// gripper pose turns the points into HOLD (and fresh inputs resume), that a monitor LOCKED ends the
// task as FAILED/locked after the retreat, and (domain kPlannerExit) that a task from the parameters with
// exit_when_done publishes its goal for perception and exits 3 when it fails.
#include <atomic>
#include <chrono>

#include <gtest/gtest.h>

#include "../support/domains.hpp"
#include "../support/participant.hpp"
#include "../support/process.hpp"
#include "ajar/DoorObservationPubSubTypes.h"
#include "ajar/EquilibriumPointPubSubTypes.h"
#include "ajar/GripperPosePubSubTypes.h"
#include "ajar/SemanticEventPubSubTypes.h"
#include "ajar/TactileFeaturesPubSubTypes.h"
#include "ajar/TaskGoalPubSubTypes.h"
#include "ajar/TaskStatusPubSubTypes.h"
#include "ajar/runtime/participant.hpp"
#include "device/GripperCommandPubSubTypes.h"
#include "e2e_support.hpp"
#include "geometry_msgs/WrenchStampedPubSubTypes.h"

namespace {

using namespace std::chrono_literals;
using ajar::test::bin;
using ajar::test::Box;
using ajar::test::ChildProcess;
using ajar::test::source_dir;
namespace msg = ajar::msg;

constexpr uint8_t kHold = msg::EquilibriumPoint_Constants::HOLD;
constexpr uint8_t kTrack = msg::EquilibriumPoint_Constants::TRACK;

msg::DoorObservation lever_door(const std::string& task_id) {
  msg::DoorObservation o;
  o.task_id(task_id);
  o.status(msg::DoorObservation_Constants::FOUND);
  o.strategy("geometric");
  o.door_normal_W().x(-1.0);
  o.hinge_side(msg::DoorObservation_Constants::HINGE_RIGHT);
  o.X_WH().orientation().w(1.0);
  o.X_WH().position().x(0.62);
  o.X_WH().position().y(-0.2);
  o.X_WH().position().z(1.0);
  o.tip_left_W().x(0.62); o.tip_left_W().y(-0.14); o.tip_left_W().z(1.0);
  o.tip_right_W().x(0.62); o.tip_right_W().y(-0.26); o.tip_right_W().z(1.0);
  o.handle_type("lever");
  o.confidence(1.0);
  o.grasp_point_W().x(0.62); o.grasp_point_W().y(-0.18); o.grasp_point_W().z(1.0);
  o.approach_W().x(1.0);
  return o;
}

class PlannerNodeTest : public ::testing::Test {
 protected:
  static constexpr int kDomain = ajar::test::domain::kPlannerNode;

  void SetUp() override {
    ASSERT_TRUE(claim_.ok()) << claim_.error();
    p_ = ajar::test::test_participant(kDomain, "planner_node_test");
    goal_ = p_->make_writer<msg::TaskGoalPubSubType>("task/goal", "event");
    observation_ = p_->make_writer<msg::DoorObservationPubSubType>("door/observation", "state");
    pose_ = p_->make_writer<msg::GripperPosePubSubType>("arm/gripper_pose", "state");
    wrench_ = p_->make_writer<geometry_msgs::msg::WrenchStampedPubSubType>("ft/wrench_world", "sensor_1khz_owned");
    tactile_ = p_->make_writer<msg::TactileFeaturesPubSubType>("tactile/features", "sensor");
    event_ = p_->make_writer<msg::SemanticEventPubSubType>("task/event", "event");
    ep_reader_ = p_->make_reader<msg::EquilibriumPointPubSubType>(
        "arm/equilibrium_point", "command", [this](const msg::EquilibriumPoint& ep) {
          box_.update([&] {
            last_ep_ = ep;
            ++eps_;
            if (ep.mode() == kHold) ++holds_;
            else ++tracks_;
          });
        });
    gripper_reader_ = p_->make_reader<device::msg::GripperCommandPubSubType>(
        "gripper/cmd", "command", [this](const device::msg::GripperCommand& c) {
          box_.update([&] { last_gripper_ = c; ++gripper_cmds_; });
        });
    // The ideal arm and the sensors answer every status sample (the planner's loop rate).
    status_reader_ = p_->make_reader<msg::TaskStatusPubSubType>(
        "task/status", "state", [this](const msg::TaskStatus& s) {
          box_.update([&] { status_ = s; });
          feed();
        });
    planner_ = std::make_unique<ChildProcess>(std::vector<std::string>{
        bin("ajar_planner"), "--deployment", source_dir() + "/tests/integration/data/planner_node.pbtxt",
        "--component", "planner", "--domain", std::to_string(kDomain)});
    ASSERT_TRUE(planner_->started());
    ASSERT_TRUE(goal_->wait_for_matched(1, 30s)) << "ajar_planner did not subscribe task/goal";
    ASSERT_TRUE(status_reader_->wait_for_matched(1, 30s));
    ASSERT_TRUE(ep_reader_->wait_for_matched(1, 30s));
    ASSERT_TRUE(pose_->wait_for_matched(1, 30s));
    ASSERT_TRUE(wrench_->wait_for_matched(1, 30s));
    ASSERT_TRUE(event_->wait_for_matched(1, 30s));
  }

  // Readers go first: their callbacks use the members declared after them.
  void TearDown() override {
    status_reader_.reset();
    ep_reader_.reset();
    gripper_reader_.reset();
    planner_.reset();
  }

  void feed() {
    geometry_msgs::msg::Pose X = ajar::test::gripper_forward(0.4, 0.0, 1.0);
    box_.read([&] {
      if (eps_ > 0) X = last_ep_.X_WG();
      return 0;
    });
    if (gripper_on_) {
      msg::GripperPose g;
      g.header().frame_id("world");
      g.X_WG(X);
      g.X_WG_eq(X);
      g.gripper_width(0.08);
      pose_->publish(g);
    }
    if (wrench_on_) {
      geometry_msgs::msg::WrenchStamped w;
      w.header().frame_id("world");
      wrench_->publish(w);
    }
    msg::TactileFeatures t;
    tactile_->publish(t);
  }

  bool wait(const std::function<bool()>& pred, std::chrono::milliseconds timeout = 10s) {
    return box_.wait(pred, timeout);
  }

  ajar::test::domain::Claim claim_{kDomain};  // first: held until everything below is gone
  std::unique_ptr<ajar::runtime::Participant> p_;
  std::shared_ptr<ajar::runtime::Writer<msg::TaskGoalPubSubType>> goal_;
  std::shared_ptr<ajar::runtime::Writer<msg::DoorObservationPubSubType>> observation_;
  std::shared_ptr<ajar::runtime::Writer<msg::GripperPosePubSubType>> pose_;
  std::shared_ptr<ajar::runtime::Writer<geometry_msgs::msg::WrenchStampedPubSubType>> wrench_;
  std::shared_ptr<ajar::runtime::Writer<msg::TactileFeaturesPubSubType>> tactile_;
  std::shared_ptr<ajar::runtime::Writer<msg::SemanticEventPubSubType>> event_;
  std::shared_ptr<ajar::runtime::ReaderBase> ep_reader_, gripper_reader_, status_reader_;
  std::unique_ptr<ChildProcess> planner_;
  Box box_;
  std::atomic<bool> gripper_on_{true}, wrench_on_{true};
  msg::EquilibriumPoint last_ep_;
  msg::TaskStatus status_;
  device::msg::GripperCommand last_gripper_;
  int eps_ = 0, holds_ = 0, tracks_ = 0, gripper_cmds_ = 0;
};

TEST_F(PlannerNodeTest, GraspsWithTrackPointsHoldsOnStaleInputsAndEndsOnLocked) {
  msg::TaskGoal g;
  g.task_id("p1");
  g.designated_point_W().x(0.62); g.designated_point_W().y(-0.2); g.designated_point_W().z(1.0);
  g.strategy("fused");
  g.direction("pull");
  // Samples that reach the planner before it is active are dropped by its lifecycle gate: send
  // until the task shows on task/status (a goal with the running task's id is ignored).
  bool started = false;
  for (int i = 0; i < 100 && !started; ++i) {
    observation_->publish(lever_door("p1"));
    goal_->publish(g);
    started = wait([&] { return status_.task_id() == "p1"; }, 100ms);
  }
  ASSERT_TRUE(started) << "no task/status for the goal";
  ASSERT_TRUE(wait([&] { return status_.phase() == msg::TaskStatus_Constants::GRASP; }))
      << "planner did not start grasping; phase " << status_.phase_name() << ": " << status_.reason();
  // Continuous TRACK points that leave the start pose towards the pre-grasp pose, gripper opened.
  const auto start = ajar::test::gripper_forward(0.4, 0.0, 1.0);
  ASSERT_TRUE(wait([&] { return tracks_ > 20 && ajar::test::distance(last_ep_.X_WG(), start) > 0.05; }))
      << "equilibrium points did not move towards the pre-grasp pose";
  ASSERT_TRUE(wait([&] { return gripper_cmds_ > 0; }));
  EXPECT_NEAR(last_gripper_.width(), 0.09, 1e-9);
  EXPECT_EQ(last_gripper_.mode(), device::msg::GripperCommand_Constants::POSITION);

  // The wrench stops in a contact phase: HOLD, then TRACK again when it comes back.
  wrench_on_ = false;
  ASSERT_TRUE(wait([&] { return last_ep_.mode() == kHold; }, 5s)) << "no HOLD without ft/wrench_world";
  wrench_on_ = true;
  ASSERT_TRUE(wait([&] { return last_ep_.mode() == kTrack; }, 5s)) << "did not resume with fresh inputs";
  // The gripper pose stops: HOLD (the ideal arm still answers with the wrench, but not the pose).
  gripper_on_ = false;
  ASSERT_TRUE(wait([&] { return last_ep_.mode() == kHold; }, 5s)) << "no HOLD without arm/gripper_pose";
  gripper_on_ = true;
  ASSERT_TRUE(wait([&] { return last_ep_.mode() == kTrack; }, 5s));

  // The monitor reports LOCKED: release, retreat to the initial pose, FAILED with outcome locked.
  msg::SemanticEvent e;
  e.task_id("p1");
  e.kind(msg::SemanticEvent_Constants::LOCKED);
  e.kind_name("LOCKED");
  e.final(true);
  e.evidence("test");
  event_->publish(e);
  ASSERT_TRUE(wait([&] { return status_.phase() == msg::TaskStatus_Constants::RETREAT; }, 5s));
  ASSERT_TRUE(wait([&] { return status_.phase() == msg::TaskStatus_Constants::FAILED; }, 30s))
      << "retreat did not end; phase " << status_.phase_name() << "/" << status_.sub_operation();
  EXPECT_EQ(status_.outcome_kind(), msg::TaskStatus_Constants::OUTCOME_LOCKED);
  EXPECT_EQ(status_.outcome(), "locked");
  EXPECT_LT(ajar::test::distance(last_ep_.X_WG(), start), 0.01) << "retreat ends at the initial pose";
  EXPECT_NEAR(last_gripper_.width(), 0.09, 1e-9) << "the gripper is opened before the retreat";
}

TEST(PlannerExitTest, TaskFromParametersPublishesItsGoalAndExitsThreeOnFailure) {
  constexpr int kDomain = ajar::test::domain::kPlannerExit;
  ajar::test::domain::Claim claim(kDomain);
  ASSERT_TRUE(claim.ok()) << claim.error();
  auto p = ajar::test::test_participant(kDomain, "planner_exit_test");
  Box box;
  std::string goal_id, outcome;
  auto goals = p->make_reader<msg::TaskGoalPubSubType>("task/goal", "event", [&](const msg::TaskGoal& g) {
    box.update([&] { goal_id = g.task_id(); });
  });
  auto statuses = p->make_reader<msg::TaskStatusPubSubType>("task/status", "state", [&](const msg::TaskStatus& s) {
    box.update([&] { if (s.phase() == msg::TaskStatus_Constants::FAILED) outcome = s.outcome(); });
  });
  ChildProcess planner({bin("ajar_planner"), "--deployment",
                        source_dir() + "/tests/integration/data/planner_exit.pbtxt", "--component", "planner",
                        "--domain", std::to_string(kDomain)});
  ASSERT_TRUE(planner.started());
  int code = -1;
  ASSERT_TRUE(planner.wait_for_exit(30s, code)) << "planner did not exit after its task failed";
  EXPECT_EQ(code, 3);
  EXPECT_TRUE(box.wait([&] { return goal_id == "from-parameters"; }, 5s)) << "goal not published";
  EXPECT_TRUE(box.wait([&] { return outcome == "no_arm" || outcome == "not_found"; }, 5s)) << outcome;
}

}  // namespace
