// The emulated world as a separate process (build/bin/ajar_sim, lockstep, domain kSimLockstep): this test
// plays the arm driver, answering each hw/arm/state with a gravity-compensating torque command of
// the same step. Checks that every device topic is published at its rate in sim time, that the
// clock advances one step per answer, and that the world does not advance without an answer.

#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <map>
#include <mutex>

#include <gtest/gtest.h>

#include "../support/child_process.hpp"
#include "../support/domains.hpp"
#include "../support/participant.hpp"
#include "../support/process.hpp"
#include "ajar/SimTruthPubSubTypes.h"
#include "ajar/runtime/participant.hpp"
#include "ajar/runtime/time.hpp"
#include "ajar/sim/world.hpp"
#include "device/ArmStatePubSubTypes.h"
#include "device/ArmTorqueCommandPubSubTypes.h"
#include "device/GripperCommandPubSubTypes.h"
#include "device/GripperStatePubSubTypes.h"
#include "device/KinectFramePubSubTypes.h"
#include "device/RawWrenchPubSubTypes.h"
#include "device/TactileRawPubSubTypes.h"
#include "rosgraph_msgs/ClockPubSubTypes.h"

namespace {

using namespace std::chrono_literals;
using ajar::test::bin;
using ajar::test::ChildProcess;
using ajar::test::source_dir;

constexpr int kDomain = ajar::test::domain::kSimLockstep;

class SimLockstepTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(claim_.ok()) << claim_.error();
    // The answerer's model: the same world file, for gravity compensation at the received q.
    model_ = ajar::sim::World::load(source_dir() + "/hw_emulators/worlds/default.pbtxt", {});
    p_ = ajar::test::test_participant(kDomain, "sim_lockstep_test");
    cmd_ = p_->make_writer<device::msg::ArmTorqueCommandPubSubType>("hw/arm/torque_cmd", "control");
    gripper_cmd_ = p_->make_writer<device::msg::GripperCommandPubSubType>("hw/gripper/cmd", "command");
    readers_.push_back(p_->make_reader<device::msg::ArmStatePubSubType>(
        "hw/arm/state", "control", [this](const device::msg::ArmState& s) { on_state(s); }));
    clock_reader_ = p_->make_reader<rosgraph_msgs::msg::ClockPubSubType>(
        "clock", "clock", [this](const rosgraph_msgs::msg::Clock& c) {
          std::lock_guard<std::mutex> lock(mutex_);
          const int64_t ns = ajar::runtime::from_msg(c.clock()).time_since_epoch().count();
          // The world publishes the clock at the steps where a component is due, increasing (a
          // clock it re-sends while it waits: the same time). This reader once saw step k + 1 before k now and then: data
          // sharing lent it the writer's slot of step k - 1 after the writer had reused it for
          // k + 1. The runtime's Reader now drops reused slots (is_sample_valid), so no sample
          // may arrive out of order.
          if (ns < last_clock_ns_) {
            ++clock_backwards_;
            max_back_ns_ = std::max(max_back_ns_, last_clock_ns_ - ns);
          }
          last_clock_ns_ = std::max(last_clock_ns_, ns);
          count("clock");
        });
    readers_.push_back(clock_reader_);
    readers_.push_back(p_->make_reader<device::msg::RawWrenchPubSubType>(
        "hw/ft/raw", "sensor_1khz", [this](const device::msg::RawWrench& w) {
          std::lock_guard<std::mutex> lock(mutex_);
          ft_y_ = w.force_S()[1];
          count("hw/ft/raw");
        }));
    readers_.push_back(p_->make_reader<device::msg::TactileRawPubSubType>(
        "hw/tactile/raw", "sensor", [this](const device::msg::TactileRaw&) { counted("hw/tactile/raw"); }));
    readers_.push_back(p_->make_reader<device::msg::GripperStatePubSubType>(
        "hw/gripper/state", "sensor", [this](const device::msg::GripperState& g) {
          std::lock_guard<std::mutex> lock(mutex_);
          width_ = g.width();
          count("hw/gripper/state");
        }));
    readers_.push_back(p_->make_reader<ajar::msg::SimTruthPubSubType>(
        "sim/truth", "sensor", [this](const ajar::msg::SimTruth& t) {
          std::lock_guard<std::mutex> lock(mutex_);
          latched_ = t.latched();
          count("sim/truth");
        }));
    readers_.push_back(p_->make_reader<device::msg::KinectFramePubSubType>(
        "hw/kinect/frame", "camera_frame", [this](const device::msg::KinectFrame& f) {
          std::lock_guard<std::mutex> lock(mutex_);
          size_t valid = 0;
          for (uint16_t d : f.depth()) valid += d != 0;
          kinect_valid_ = valid;
          count("hw/kinect/frame");
        }));
    sim_ = std::make_unique<ChildProcess>(std::vector<std::string>{
        bin("ajar_sim"), "--deployment", source_dir() + "/tests/integration/data/sim_lockstep.pbtxt", "--component",
        "world", "--domain", std::to_string(kDomain)});
    ASSERT_TRUE(sim_->started());
  }

  // Callbacks run on DDS threads and write into the members below: stop the world, then drop the
  // readers and the participant while mutex_, cv_ and the counters still exist (the members'
  // own destruction order would destroy those first).
  void TearDown() override {
    sim_.reset();
    readers_.clear();
    clock_reader_.reset();
    cmd_.reset();
    gripper_cmd_.reset();
    p_.reset();
  }

  void count(const std::string& topic) {
    ++counts_[topic];
    cv_.notify_all();
  }
  void counted(const std::string& topic) {
    std::lock_guard<std::mutex> lock(mutex_);
    count(topic);
  }

  void on_state(const device::msg::ArmState& s) {
    std::array<double, 7> q;
    for (int i = 0; i < 7; ++i) q[i] = s.q()[i];
    bool answer;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (s.step() != last_step_ && s.step() != last_step_ + 1 && last_step_ != UINT64_MAX) skipped_ = true;
      last_step_ = s.step();
      if (s.step() == 400) states_at_400_.push_back(q);
      count("hw/arm/state");
      answer = s.step() < answer_until_;
    }
    if (!answer) return;
    model_->set_arm_state(q);
    const auto g = model_->gravity_compensation();
    device::msg::ArmTorqueCommand c;
    c.step(s.step());
    for (int i = 0; i < 7; ++i) c.tau()[i] = g[i];
    cmd_->publish(c);
  }

  bool wait(std::chrono::milliseconds timeout, const std::function<bool()>& done) {
    std::unique_lock<std::mutex> lock(mutex_);
    return cv_.wait_for(lock, timeout, done);
  }

  ajar::test::domain::Claim claim_{kDomain};  // first: held until everything below is gone
  std::unique_ptr<ajar::sim::World> model_;
  std::unique_ptr<ajar::runtime::Participant> p_;
  std::shared_ptr<ajar::runtime::Writer<device::msg::ArmTorqueCommandPubSubType>> cmd_;
  std::shared_ptr<ajar::runtime::Writer<device::msg::GripperCommandPubSubType>> gripper_cmd_;
  std::vector<std::shared_ptr<ajar::runtime::ReaderBase>> readers_;
  std::shared_ptr<ajar::runtime::Reader<rosgraph_msgs::msg::ClockPubSubType>> clock_reader_;
  std::unique_ptr<ChildProcess> sim_;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::map<std::string, size_t> counts_;
  uint64_t last_step_ = UINT64_MAX;
  uint64_t answer_until_ = 400;
  int64_t last_clock_ns_ = -1;
  int clock_backwards_ = 0;
  int64_t max_back_ns_ = 0;
  std::vector<std::array<double, 7>> states_at_400_;  // every copy of step 400's state received
  bool skipped_ = false, latched_ = false;
  double ft_y_ = 0, width_ = 0;
  size_t kinect_valid_ = 0;
};

TEST_F(SimLockstepTest, PublishesEveryDeviceTopicAndAdvancesOnlyWhenAnswered) {
  // 400 answered steps = 0.4 s of sim time.
  ASSERT_TRUE(wait(60s, [&] { return last_step_ == 400; })) << "reached step " << last_step_;
  EXPECT_FALSE(skipped_) << "steps come in order, one at a time";
  // Nothing in this run is due on sim time (no periodic component, clock_every_steps 0): the
  // world sent the clock at its start only. While it waits at step 400 it re-sends that clock
  // (resend_after_ms) and never the time of the step it waits at: a slow machine would otherwise
  // show its components a time a fast one does not (issue 10).
  EXPECT_TRUE(wait(10s, [&] { return counts_["clock"] >= 2; })) << "no clock re-sent while the world waits";
  EXPECT_EQ(last_clock_ns_, 0) << "a re-sent clock moved the time";
  // Rates in sim time (best-effort topics may lose a few samples).
  ASSERT_TRUE(wait(10s, [&] {
    return counts_["hw/ft/raw"] >= 360 && counts_["hw/tactile/raw"] >= 36 && counts_["hw/gripper/state"] >= 36 &&
           counts_["sim/truth"] >= 36 && counts_["hw/kinect/frame"] >= 10;
  })) << "ft " << counts_["hw/ft/raw"] << " tactile " << counts_["hw/tactile/raw"] << " gripper "
      << counts_["hw/gripper/state"] << " truth " << counts_["sim/truth"] << " kinect " << counts_["hw/kinect/frame"];
  EXPECT_LE(counts_["hw/tactile/raw"], 41u) << "100 Hz in sim time, not faster";
  EXPECT_LE(counts_["hw/kinect/frame"], 13u) << "30 Hz in sim time";
  EXPECT_GE(counts_["hw/arm/state"], 401u);
  // Readings make sense: the gripper's weight along -y of S (S's y is up in the ready pose), the
  // gripper open, the door latched, the Kinect sees the scene.
  EXPECT_NEAR(ft_y_, -0.9 * 9.81 - 0.5, 0.5);
  EXPECT_NEAR(width_, 0.10, 0.002);
  EXPECT_TRUE(latched_);
  EXPECT_GT(kinect_valid_, 640u * 480u / 2);
  // Unanswered, the world stands still at step 400 (it may publish step 400 again).
  EXPECT_FALSE(wait(500ms, [&] { return last_step_ > 400; }));
  // What it publishes again is the very sample of step 400: a new reading would carry new encoder
  // noise, and its draws would shift the world's noise stream by as many resends as the wall
  // clock caused (two runs of one seed parted so under load, 2026-12-21).
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ASSERT_GE(states_at_400_.size(), 2u) << "step 400's state was not sent again while unanswered";
    for (const auto& q : states_at_400_) EXPECT_EQ(q, states_at_400_.front()) << "a resent state differs from the first";
  }
  // Answering again resumes it; a gripper command is applied in sim time.
  device::msg::GripperCommand g;
  g.mode(device::msg::GripperCommand_Constants::POSITION);
  g.width(0.04);
  g.speed(0.2);
  ASSERT_TRUE(gripper_cmd_->wait_for_matched(1, 10s));
  gripper_cmd_->publish(g);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    answer_until_ = 1200;
  }
  // Resends of step 400 are answered by on_state; nudge it once in case the resend was missed.
  ASSERT_TRUE(wait(60s, [&] { return last_step_ >= 1200; }));
  EXPECT_TRUE(wait(5s, [&] { return std::abs(width_ - 0.04) < 0.003; })) << "width " << width_;
  EXPECT_EQ(clock_backwards_, 0) << "clock samples out of order, by up to " << max_back_ns_ << " ns";
  std::fprintf(stderr, "note: %zu clock samples dropped by the runtime (data-sharing slot reused before delivery)\n",
               clock_reader_->overwritten_count());
}

}  // namespace
