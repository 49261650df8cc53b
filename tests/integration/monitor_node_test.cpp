// The monitor as a separate process (build/bin/ajar_monitor) against this test playing the
// planner and the sensors (domain kMonitorNode, tests/support/domains.hpp). One task per scenario, in sequence:
//   m1  grasped while pulling, both pads below 0.5 N: SLIP (a mistake, not final) with the finger
//       forces as evidence; then every sensor goes silent: SENSOR_LOST (final) naming the stream.
//   m2  a door pulled to 37 degrees, then DONE: SUCCESS with the opening angle.
//   m3  the planner's arm/equilibrium_point writer disappears mid-task: COMPONENT_LOST.
// A SLIP sent on purpose proves each task's status was seen (task/status keeps the last sample).
#include <chrono>
#include <functional>

#include <gtest/gtest.h>

#include "../support/domains.hpp"
#include "../support/participant.hpp"
#include "../support/process.hpp"
#include "ajar/DoorMotionPubSubTypes.h"
#include "ajar/EquilibriumPointPubSubTypes.h"
#include "ajar/GripperPosePubSubTypes.h"
#include "ajar/SemanticEventPubSubTypes.h"
#include "ajar/TactileFeaturesPubSubTypes.h"
#include "ajar/TaskStatusPubSubTypes.h"
#include "ajar/runtime/participant.hpp"
#include "e2e_support.hpp"
#include "geometry_msgs/WrenchStampedPubSubTypes.h"

namespace {

using namespace std::chrono_literals;
using ajar::test::bin;
using ajar::test::Box;
using ajar::test::ChildProcess;
using ajar::test::source_dir;
namespace msg = ajar::msg;
namespace K = ajar::msg::SemanticEvent_Constants;
namespace P = ajar::msg::TaskStatus_Constants;

constexpr int kDomain = ajar::test::domain::kMonitorNode;

class MonitorNodeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(claim_.ok()) << claim_.error();
    p_ = ajar::test::test_participant(kDomain, "monitor_node_test");
    status_ = p_->make_writer<msg::TaskStatusPubSubType>("task/status", "state");
    tactile_ = p_->make_writer<msg::TactileFeaturesPubSubType>("tactile/features", "sensor");
    wrench_ = p_->make_writer<geometry_msgs::msg::WrenchStampedPubSubType>("ft/wrench_world", "sensor_1khz_owned");
    pose_ = p_->make_writer<msg::GripperPosePubSubType>("arm/gripper_pose", "state");
    events_ = p_->make_reader<msg::SemanticEventPubSubType>("task/event", "event", [this](const msg::SemanticEvent& e) {
      box_.update([&] { received_.push_back(e); });
    });
    monitor_ = std::make_unique<ChildProcess>(std::vector<std::string>{
        bin("ajar_monitor"), "--deployment", source_dir() + "/tests/integration/data/monitor_node.pbtxt",
        "--component", "monitor", "--domain", std::to_string(kDomain)});
    ASSERT_TRUE(monitor_->started());
    ASSERT_TRUE(status_->wait_for_matched(1, 30s)) << "ajar_monitor did not subscribe task/status";
    ASSERT_TRUE(tactile_->wait_for_matched(1, 30s));
    ASSERT_TRUE(wrench_->wait_for_matched(1, 30s));
    ASSERT_TRUE(pose_->wait_for_matched(1, 30s));
    ASSERT_TRUE(events_->wait_for_matched(1, 30s));
  }

  // The reader goes first: its callback uses the members declared after it.
  void TearDown() override {
    events_.reset();
    monitor_.reset();
  }

  // The monitor reads the typed fields; the display strings go along as the planner sends them.
  void send_status(const std::string& id, uint8_t phase, bool grasped, double angle, double travel,
                   uint8_t kind = P::KIND_UNKNOWN, uint8_t outcome = P::OUTCOME_NONE) {
    msg::TaskStatus s;
    s.task_id(id);
    s.phase(phase);
    s.operation(phase == P::OPEN ? P::OP_PULL : P::OP_NONE);
    s.sub_operation(phase == P::OPEN ? "pull" : "");
    s.direction(P::DIRECTION_PULL);
    s.side(P::SIDE_NONE);
    s.variant("pull/none");
    s.variants_total(1);
    s.attempt(1);
    s.grasped(grasped);
    s.angle(angle);
    s.travel(travel);
    s.object_kind(kind);
    s.outcome_kind(outcome);
    s.outcome(outcome == P::OUTCOME_SUCCESS ? "success" : "");
    status_->publish(s);
  }
  void send_sensors(double force_a, double force_b, double force) {
    msg::TactileFeatures t;
    t.total_force_a(force_a);
    t.total_force_b(force_b);
    tactile_->publish(t);
    geometry_msgs::msg::WrenchStamped w;
    w.wrench().force().x(force);
    wrench_->publish(w);
    msg::GripperPose g;
    g.X_WG(ajar::test::gripper_forward(0.5, 0.0, 1.0));
    pose_->publish(g);
  }
  /// The first event of `kind` for `task`, waiting up to `timeout`.
  bool wait_event(const std::string& task, uint8_t kind, msg::SemanticEvent& out,
                  std::chrono::milliseconds timeout = 10s) {
    return box_.wait([&] { return find(task, kind, out); }, timeout);
  }
  /// Repeats `send` every 100 ms of waiting until the event arrives: samples that reach the
  /// monitor before it is active are dropped by its lifecycle gate, so the first try may be lost.
  bool send_until_event(const std::function<void()>& send, const std::string& task, uint8_t kind,
                        msg::SemanticEvent& out, int tries = 100) {
    for (int i = 0; i < tries; ++i) {
      send();
      if (box_.wait([&] { return find(task, kind, out); }, 100ms)) return true;
    }
    return false;
  }
  bool find(const std::string& task, uint8_t kind, msg::SemanticEvent& out) {
    for (const auto& e : received_)
      if (e.task_id() == task && e.kind() == kind) { out = e; return true; }
    return false;
  }

  ajar::test::domain::Claim claim_{kDomain};  // first: held until everything below is gone
  std::unique_ptr<ajar::runtime::Participant> p_;
  std::shared_ptr<ajar::runtime::Writer<msg::TaskStatusPubSubType>> status_;
  std::shared_ptr<ajar::runtime::Writer<msg::TactileFeaturesPubSubType>> tactile_;
  std::shared_ptr<ajar::runtime::Writer<geometry_msgs::msg::WrenchStampedPubSubType>> wrench_;
  std::shared_ptr<ajar::runtime::Writer<msg::GripperPosePubSubType>> pose_;
  std::shared_ptr<ajar::runtime::ReaderBase> events_;
  std::unique_ptr<ChildProcess> monitor_;
  Box box_;
  std::vector<msg::SemanticEvent> received_;
};

TEST_F(MonitorNodeTest, SlipSensorLostSuccessAndComponentLostWithEvidence) {
  // m1: slip while grasped, then silence.
  msg::SemanticEvent e;
  ASSERT_TRUE(send_until_event([&] {
    send_status("m1", P::OPEN, true, 0.05, 0.06, P::KIND_UNKNOWN);
    send_sensors(0.1, 0.2, 5.0);
  }, "m1", K::SLIP, e)) << "no SLIP";
  EXPECT_FALSE(e.final()) << "SLIP is a mistake the planner recovers from";
  EXPECT_EQ(e.kind_name(), "SLIP");
  EXPECT_NE(e.evidence().find("finger A 0.1 N"), std::string::npos) << e.evidence();
  EXPECT_EQ(e.source(), "tactile/features");
  ASSERT_TRUE(wait_event("m1", K::SENSOR_LOST, e)) << "no SENSOR_LOST after the sensors went silent";
  EXPECT_TRUE(e.final());
  EXPECT_NE(e.evidence().find("sensor_deadline 1 s"), std::string::npos) << e.evidence();

  // m2: a door opened to 37 degrees. A SLIP (sent on purpose) proves the OPEN status was seen
  // before DONE replaces it (task/status keeps only the last sample).
  send_sensors(3.0, 3.0, 8.0);
  send_status("m2", P::OPEN, true, 0.65, 0.45, P::KIND_DOOR);
  send_sensors(0.0, 0.0, 8.0);
  ASSERT_TRUE(wait_event("m2", K::SLIP, e));
  EXPECT_NEAR(e.opening_angle(), 0.65, 1e-9);
  send_sensors(3.0, 3.0, 8.0);
  send_status("m2", P::DONE, false, 0.65, 0.45, P::KIND_DOOR, P::OUTCOME_SUCCESS);
  ASSERT_TRUE(wait_event("m2", K::SUCCESS, e)) << "no SUCCESS verdict";
  EXPECT_TRUE(e.final());
  EXPECT_NE(e.evidence().find("door turned 37.2 deg"), std::string::npos) << e.evidence();
  EXPECT_GE(e.max_force(), 8.0);

  // m3: the planner (its equilibrium point writer) vanishes during the task.
  auto planner = ajar::test::test_participant(kDomain, "fake_planner");
  auto ep = planner->make_writer<msg::EquilibriumPointPubSubType>("arm/equilibrium_point", "command");
  ASSERT_TRUE(ep->wait_for_matched(1, 30s)) << "the monitor does not watch arm/equilibrium_point";
  ep->publish(msg::EquilibriumPoint{});
  // The SLIP proves the monitor runs m3 before the writer goes.
  send_sensors(3.0, 3.0, 5.0);
  send_status("m3", P::OPEN, true, 0.0, 0.01);
  send_sensors(0.0, 0.0, 5.0);
  ASSERT_TRUE(wait_event("m3", K::SLIP, e));
  send_sensors(0.0, 0.0, 5.0);
  ep.reset();
  planner.reset();
  ASSERT_TRUE(wait_event("m3", K::COMPONENT_LOST, e, 5s)) << "no COMPONENT_LOST";
  EXPECT_NE(e.source().find("arm/equilibrium_point"), std::string::npos) << e.source();
  EXPECT_TRUE(e.final());
}

}  // namespace
