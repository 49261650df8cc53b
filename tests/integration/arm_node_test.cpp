// The arm driver as a separate process (build/bin/ajar_arm): this test plays the arm device and
// the planner over DDS (domain kArmNode, tests/support/domains.hpp). Checks the lockstep protocol (every ArmState answered with a
// torque command of the same step), that an equilibrium point moves q_eq (seen in
// arm/gripper_pose's X_WG_eq), that stopping the EPs makes the driver hold (X_WG_eq returns to
// the measured X_WG), and that joint states carry the model's joint names.

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <sstream>

#include <gtest/gtest.h>

#include "../support/child_process.hpp"
#include "../support/domains.hpp"
#include "../support/participant.hpp"
#include "../support/process.hpp"
#include "ajar/EquilibriumPointPubSubTypes.h"
#include "ajar/GripperPosePubSubTypes.h"
#include "ajar/runtime/participant.hpp"
#include "device/ArmStatePubSubTypes.h"
#include "device/ArmTorqueCommandPubSubTypes.h"
#include "sensor_msgs/JointStatePubSubTypes.h"

namespace {

using namespace std::chrono_literals;
using ajar::test::bin;
using ajar::test::ChildProcess;
using ajar::test::source_dir;

struct Pose {
  double x = 0, y = 0, z = 0;
};

// The fixture on a domain of its own per test (CTest may run two tests of this file at once).
template <int kDomain>
class ArmNodeFixture : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(claim_.ok()) << claim_.error();
    participant_ = ajar::test::test_participant(kDomain, "arm_node_test");
    state_writer_ = participant_->make_writer<device::msg::ArmStatePubSubType>("hw/arm/state", "control");
    ep_writer_ = participant_->make_writer<ajar::msg::EquilibriumPointPubSubType>("arm/equilibrium_point", "command");
    torque_reader_ = participant_->make_reader<device::msg::ArmTorqueCommandPubSubType>(
        "hw/arm/torque_cmd", "control", [this](const device::msg::ArmTorqueCommand& c) {
          std::lock_guard<std::mutex> lock(mutex_);
          last_answer_ = c.step();
          tau_ = c.tau();
          cv_.notify_all();
        });
    pose_reader_ = participant_->make_reader<ajar::msg::GripperPosePubSubType>(
        "arm/gripper_pose", "state", [this](const ajar::msg::GripperPose& p) {
          std::lock_guard<std::mutex> lock(mutex_);
          X_WG_ = {p.X_WG().position().x(), p.X_WG().position().y(), p.X_WG().position().z()};
          X_WG_eq_ = {p.X_WG_eq().position().x(), p.X_WG_eq().position().y(), p.X_WG_eq().position().z()};
          ++poses_;
        });
    joints_reader_ = participant_->make_reader<sensor_msgs::msg::JointStatePubSubType>(
        "arm/joint_states", "state", [this](const sensor_msgs::msg::JointState& j) {
          std::lock_guard<std::mutex> lock(mutex_);
          joint_names_ = j.name();
        });
    // Its output to a file: the flood case reads what the driver logged.
    arm_ = std::make_unique<ChildProcess>(std::vector<std::string>{
        "/bin/sh", "-c",
        "exec '" + bin("ajar_arm") + "' --deployment '" + source_dir() + "/tests/integration/data/arm_node.pbtxt'" +
            " --component arm --domain " + std::to_string(kDomain) + " > '" + log_path_ + "' 2>&1"});
    ASSERT_TRUE(arm_->started());
    ASSERT_TRUE(state_writer_->wait_for_matched(1, 30s)) << "ajar_arm did not subscribe hw/arm/state";
    ASSERT_TRUE(torque_reader_->wait_for_matched(1, 30s)) << "ajar_arm did not offer hw/arm/torque_cmd";
    ASSERT_TRUE(ep_writer_->wait_for_matched(1, 30s));
    ASSERT_TRUE(pose_reader_->wait_for_matched(1, 30s));
  }
  // Callbacks write into mutex_/cv_ and the fields below them: stop the arm and drop the DDS
  // entities before the members' own (reverse) destruction destroys those first.
  void TearDown() override {
    arm_.reset();
    torque_reader_.reset();
    pose_reader_.reset();
    joints_reader_.reset();
    state_writer_.reset();
    ep_writer_.reset();
    participant_.reset();
  }

  /// Publishes the state of `step` (stamp = step ms, or `stamp_ns`; the arm standing at the ready
  /// pose) and waits for its answer. The driver may still be activating: the first state is
  /// re-sent until answered.
  bool lockstep(uint64_t step, uint64_t stamp_ns = 0) {
    device::msg::ArmState s;
    s.step(step);
    if (stamp_ns == 0) stamp_ns = step * 1'000'000ull;
    s.stamp().sec(static_cast<int32_t>(stamp_ns / 1'000'000'000ull));
    s.stamp().nanosec(static_cast<uint32_t>(stamp_ns % 1'000'000'000ull));
    s.q() = {0.0, 0.7, 0.0, -1.6, 0.0, -0.8, 0.0};  // ready pose in front of the robot
    for (int attempt = 0; attempt < 50; ++attempt) {
      state_writer_->publish(s);
      std::unique_lock<std::mutex> lock(mutex_);
      if (cv_.wait_for(lock, 200ms, [&] { return last_answer_ == step; })) return true;
    }
    return false;
  }

  void send_ep(const Pose& p, uint8_t mode = ajar::msg::EquilibriumPoint_Constants::TRACK) {
    ajar::msg::EquilibriumPoint ep;
    ep.header().frame_id("world");
    ep.mode(mode);
    // Gripper pointing +x: a rotation of 90 deg about y.
    ep.X_WG().orientation().y(std::sqrt(0.5));
    ep.X_WG().orientation().w(std::sqrt(0.5));
    ep.X_WG().position().x(p.x);
    ep.X_WG().position().y(p.y);
    ep.X_WG().position().z(p.z);
    ep.stiffness_scale(1.0);
    ep_writer_->publish(ep);
  }

  Pose measured() { std::lock_guard<std::mutex> l(mutex_); return X_WG_; }
  Pose equilibrium() { std::lock_guard<std::mutex> l(mutex_); return X_WG_eq_; }
  static double dist(const Pose& a, const Pose& b) {
    return std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) + (a.z - b.z) * (a.z - b.z));
  }

  ajar::test::domain::Claim claim_{kDomain};  // first: held until everything below is gone
  std::unique_ptr<ajar::runtime::Participant> participant_;
  std::shared_ptr<ajar::runtime::Writer<device::msg::ArmStatePubSubType>> state_writer_;
  std::shared_ptr<ajar::runtime::Writer<ajar::msg::EquilibriumPointPubSubType>> ep_writer_;
  std::shared_ptr<ajar::runtime::ReaderBase> torque_reader_, pose_reader_, joints_reader_;
  std::unique_ptr<ChildProcess> arm_;
  std::mutex mutex_;
  std::condition_variable cv_;
  uint64_t last_answer_ = ~0ull;
  std::array<double, 7> tau_{};
  Pose X_WG_, X_WG_eq_;
  int poses_ = 0;
  std::vector<std::string> joint_names_;
  std::array<double, 7> tau() { std::lock_guard<std::mutex> l(mutex_); return tau_; }
  std::string arm_log() const {
    std::ifstream in(log_path_);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }
  const std::string log_path_ = testing::TempDir() + "arm_node_test_" + std::to_string(kDomain) + ".log";
};
using ArmNodeTest = ArmNodeFixture<ajar::test::domain::kArmNode>;
using ArmNodeFloodTest = ArmNodeFixture<ajar::test::domain::kArmNodeFlood>;

TEST_F(ArmNodeTest, AnswersEveryStateTracksAnEquilibriumPointAndHoldsWhenTheyStop) {
  uint64_t step = 1;
  // Lockstep: every state gets the torque command of its own step.
  for (; step <= 100; ++step) ASSERT_TRUE(lockstep(step)) << "no answer to step " << step;
  {
    std::lock_guard<std::mutex> l(mutex_);
    EXPECT_GT(std::abs(tau_[1]), 5.0) << "joint 2 carries the arm out front: gravity compensation expected";
    ASSERT_GT(poses_, 0);
    EXPECT_EQ(joint_names_.size(), 7u);
    if (!joint_names_.empty()) {
      EXPECT_EQ(joint_names_[0], "joint_1");
    }
  }
  const Pose start = measured();
  EXPECT_LT(dist(start, equilibrium()), 1e-6) << "at start the driver holds the measured pose";

  // Equilibrium points 3 cm to the left, at 50 Hz of device time, for 0.6 s.
  const Pose goal{start.x, start.y + 0.03, start.z};
  for (; step <= 700; ++step) {
    if (step % 20 == 0) send_ep(goal);
    ASSERT_TRUE(lockstep(step));
  }
  EXPECT_LT(dist(equilibrium(), goal), 0.002) << "q_eq should have reached the IK solution of the EP";
  EXPECT_LT(dist(measured(), start), 1e-6);  // the test's arm does not move: only q_eq does

  // EPs stop: after command_timeout (0.5 s of device time) the driver holds where the arm is.
  bool held = false;
  for (; step <= 2500 && !held; ++step) {
    ASSERT_TRUE(lockstep(step));
    held = dist(equilibrium(), measured()) < 1e-4;
  }
  EXPECT_TRUE(held) << "X_WG_eq did not return to the measured pose after the EPs stopped";
  // Held only after the EPs stopped (at step 700): by command_timeout in device time, or earlier
  // by the EP topic's 500 ms DDS deadline in wall time when this machine runs the loop slowly.
  EXPECT_GT(step, 701u);
}

// A flood (README "Faults"): states at 10 kHz of device time, ten times the control rate, while
// q_eq ramps towards an equilibrium point 20 cm away (max_joint_step per control step: a flood
// stepped whole would ramp ten times too fast). Every state is answered with its own step (the
// lockstep protocol holds), but the torque changes at most 4/3 times per millisecond of stamps
// (the controller steps on states at least 0.75 ms apart, the others get the last torque); the
// log says so.
TEST_F(ArmNodeFloodTest, AFloodOfStatesIsAnsweredButStepsTheControllerAtItsRate) {
  uint64_t step = 1;
  for (; step <= 100; ++step) ASSERT_TRUE(lockstep(step)) << "no answer to step " << step;
  const Pose start = measured();
  send_ep({start.x, start.y + 0.2, start.z});
  // 1 kHz until the ramp is under way (the EP arrives, IK runs: q_eq moves, so the torque does).
  uint64_t ns = step * 1'000'000ull;
  int changes = 0;
  auto last = tau();
  for (; step <= 300 && changes < 3; ++step, ns += 1'000'000ull) {
    ASSERT_TRUE(lockstep(step, ns));
    if (tau() != last) ++changes;
    last = tau();
  }
  ASSERT_GE(changes, 3) << "the ramp towards the equilibrium point did not start";
  // 100 ms of stamps at 10 kHz.
  constexpr int kFloodStates = 1000;
  changes = 0;
  for (int i = 0; i < kFloodStates; ++i, ++step, ns += 100'000ull) {
    ASSERT_TRUE(lockstep(step, ns)) << "no answer to flooded step " << step;
    if (tau() != last) ++changes;
    last = tau();
  }
  std::printf("FLOOD arm: %d states in %d ms of stamps, the torque changed %d times\n", kFloodStates,
              kFloodStates / 10, changes);
  EXPECT_LE(changes, kFloodStates / 10 * 4 / 3 + 1) << "the controller stepped on the flood, not at about 1 kHz";
  EXPECT_GE(changes, kFloodStates / 20) << "the ramp stalled under the flood";
  const std::string log = arm_log();
  EXPECT_NE(log.find("hw/arm/state comes faster than 1000 Hz"), std::string::npos) << log;
}

}  // namespace
