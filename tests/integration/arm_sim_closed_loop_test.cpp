// Closed loop with the MuJoCo world in lockstep (build/bin/ajar_sim + build/bin/ajar_arm, two
// processes, domain kArmSimClosedLoop; the test plays the planner on sim time read from arm/gripper_pose):
//  1. the arm holds still under gravity for 1 s of sim time;
//  2. it tracks seed 001's equilibrium point line, 0.5 cm every 100 ms for 10 cm (in the door
//     plane, 20 deg from vertical, up and to the left, away from the handle), and the tracking
//     error is printed.

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <mutex>

#include <gtest/gtest.h>

#include "../support/child_process.hpp"
#include "../support/domains.hpp"
#include "../support/participant.hpp"
#include "../support/process.hpp"
#include "ajar/EquilibriumPointPubSubTypes.h"
#include "ajar/GripperPosePubSubTypes.h"
#include "ajar/runtime/participant.hpp"

namespace {

using namespace std::chrono_literals;
using ajar::test::bin;
using ajar::test::ChildProcess;
using ajar::test::source_dir;

constexpr int kDomain = ajar::test::domain::kArmSimClosedLoop;

struct Sample {
  double t = -1;                 // [s] sim time
  double p[3] = {0, 0, 0};       // X_WG position
  double peq[3] = {0, 0, 0};     // X_WG_eq position
  double quat[4] = {0, 0, 0, 1}; // X_WG orientation x y z w
};

double dist(const double* a, const double* b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

class ArmSimClosedLoop : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(claim_.ok()) << claim_.error();
    participant_ = ajar::test::test_participant(kDomain, "arm_sim_closed_loop_test");
    ep_writer_ = participant_->make_writer<ajar::msg::EquilibriumPointPubSubType>("arm/equilibrium_point", "command");
    pose_reader_ = participant_->make_reader<ajar::msg::GripperPosePubSubType>(
        "arm/gripper_pose", "state", [this](const ajar::msg::GripperPose& g) {
          Sample s;
          s.t = g.header().stamp().sec() + 1e-9 * g.header().stamp().nanosec();
          s.p[0] = g.X_WG().position().x(); s.p[1] = g.X_WG().position().y(); s.p[2] = g.X_WG().position().z();
          s.peq[0] = g.X_WG_eq().position().x(); s.peq[1] = g.X_WG_eq().position().y();
          s.peq[2] = g.X_WG_eq().position().z();
          s.quat[0] = g.X_WG().orientation().x(); s.quat[1] = g.X_WG().orientation().y();
          s.quat[2] = g.X_WG().orientation().z(); s.quat[3] = g.X_WG().orientation().w();
          std::lock_guard<std::mutex> lock(mutex_);
          latest_ = s;
          cv_.notify_all();
        });
    const std::string deployment = source_dir() + "/tests/integration/data/arm_sim_closed_loop.pbtxt";
    const std::string domain = std::to_string(kDomain);
    arm_ = std::make_unique<ChildProcess>(std::vector<std::string>{
        bin("ajar_arm"), "--deployment", deployment, "--component", "arm", "--domain", domain});
    sim_ = std::make_unique<ChildProcess>(std::vector<std::string>{
        bin("ajar_sim"), "--deployment", deployment, "--component", "sim", "--domain", domain});
    ASSERT_TRUE(arm_->started() && sim_->started());
    ASSERT_TRUE(pose_reader_->wait_for_matched(1, 30s));
    ASSERT_TRUE(ep_writer_->wait_for_matched(1, 30s));
  }
  // Callbacks write into mutex_/cv_/latest_: stop the processes and drop the DDS entities before
  // the members' own (reverse) destruction destroys those first.
  void TearDown() override {
    arm_.reset();
    sim_.reset();
    pose_reader_.reset();
    ep_writer_.reset();
    participant_.reset();
  }

  /// The first gripper pose at or after sim time t (waits in wall time up to `timeout`).
  bool wait_until(double t, Sample& out, std::chrono::seconds timeout = 60s) {
    std::unique_lock<std::mutex> lock(mutex_);
    if (!cv_.wait_for(lock, timeout, [&] { return latest_.t >= t; })) return false;
    out = latest_;
    return true;
  }

  void send_ep(const double* p, const double* quat) {
    ajar::msg::EquilibriumPoint ep;
    ep.header().frame_id("world");
    ep.mode(ajar::msg::EquilibriumPoint_Constants::TRACK);
    ep.X_WG().position().x(p[0]);
    ep.X_WG().position().y(p[1]);
    ep.X_WG().position().z(p[2]);
    ep.X_WG().orientation().x(quat[0]);
    ep.X_WG().orientation().y(quat[1]);
    ep.X_WG().orientation().z(quat[2]);
    ep.X_WG().orientation().w(quat[3]);
    ep.stiffness_scale(1.0);
    ep_writer_->publish(ep);
  }

  ajar::test::domain::Claim claim_{kDomain};  // first: held until everything below is gone
  std::unique_ptr<ajar::runtime::Participant> participant_;
  std::shared_ptr<ajar::runtime::Writer<ajar::msg::EquilibriumPointPubSubType>> ep_writer_;
  std::shared_ptr<ajar::runtime::ReaderBase> pose_reader_;
  std::unique_ptr<ChildProcess> arm_, sim_;
  std::mutex mutex_;
  std::condition_variable cv_;
  Sample latest_;
};

TEST_F(ArmSimClosedLoop, HoldsUnderGravityAndTracksAnEquilibriumPointLine) {
  Sample s0, s1;
  ASSERT_TRUE(wait_until(0.2, s0)) << "no arm/gripper_pose on sim time: is the world stepping?";
  const auto wall0 = std::chrono::steady_clock::now();
  ASSERT_TRUE(wait_until(1.2, s1));
  const double wall_hold = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  const double drift = dist(s0.p, s1.p);
  std::printf("[arm+sim] hold 1 s of sim time under gravity: TCP drift %.5f m, TCP %.3f %.3f %.3f; "
              "lockstep real-time factor %.2f\n", drift, s1.p[0], s1.p[1], s1.p[2], (s1.t - s0.t) / wall_hold);
  EXPECT_LT(drift, 0.002);

  // The line: 20 EPs of 0.5 cm at 10 Hz of sim time, keeping the start orientation.
  const double a = 20.0 * M_PI / 180.0;
  const double dir[3] = {0.0, std::sin(a), std::cos(a)};
  double ep[3];
  double sum_sq = 0, max_err = 0, sum_sq_eq = 0;
  int n = 0;
  const double t0 = s1.t;
  for (int k = 1; k <= 20; ++k) {
    for (int i = 0; i < 3; ++i) ep[i] = s1.p[i] + dir[i] * 0.005 * k;
    send_ep(ep, s1.quat);
    // Sample the error every 10 ms of sim time until the next EP.
    for (int j = 1; j <= 10; ++j) {
      Sample s;
      ASSERT_TRUE(wait_until(t0 + 0.1 * (k - 1) + 0.01 * j, s));
      const double e = dist(s.p, ep);
      sum_sq += e * e;
      sum_sq_eq += dist(s.p, s.peq) * dist(s.p, s.peq);
      max_err = std::max(max_err, e);
      ++n;
    }
  }
  Sample end;
  ASSERT_TRUE(wait_until(t0 + 2.0 + 0.4, end));  // settled, before command_timeout holds
  const double final_err = dist(end.p, ep);
  std::printf("[arm+sim] EP line 0.5 cm / 100 ms, 10 cm, lockstep: TCP to latest EP RMS %.4f m, max %.4f m; "
              "TCP to X_WG_eq RMS %.4f m; 0.4 s after the last EP %.4f m\n",
              std::sqrt(sum_sq / n), max_err, std::sqrt(sum_sq_eq / n), final_err);
  EXPECT_LT(std::sqrt(sum_sq / n), 0.015);
  EXPECT_LT(final_err, 0.005);
}

}  // namespace
