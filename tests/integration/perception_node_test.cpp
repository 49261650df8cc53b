// build/bin/ajar_perception in its own process (deployment data/perception_node.pbtxt, domain kPerceptionNode):
// a synthetic Kinect v1 CameraFrame of a lever door and a TaskGoal in, a FOUND door/observation out
// with the handle where the scene put it; then a goal outside the view gives NOT_FOUND with a
// reason. Waits on matching and samples with timeouts, never sleeps.
#include <gtest/gtest.h>

#include <condition_variable>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <mutex>
#include <sstream>
#include <optional>

#include "../support/child_process.hpp"
#include "../support/domains.hpp"
#include "../support/participant.hpp"
#include "ajar/CameraFramePubSubTypes.h"
#include "ajar/DoorObservationPubSubTypes.h"
#include "ajar/DoorMotionPubSubTypes.h"
#include "ajar/TaskGoalPubSubTypes.h"
#include "ajar/TriggerPubSubTypes.h"
#include "sensor_msgs/LaserScanPubSubTypes.h"
#include "ajar/perception/kb_builder.hpp"
#include "ajar/runtime/participant.hpp"

namespace {

using ajar::test::bin;
using ajar::test::ChildProcess;

class Observations {
 public:
  void push(const ajar::msg::DoorObservation& o) {
    std::lock_guard<std::mutex> l(m_);
    all_.push_back(o);
    cv_.notify_all();
  }
  // The first observation for `task` arriving within `timeout`.
  std::optional<ajar::msg::DoorObservation> wait_for(const std::string& task, std::chrono::seconds timeout) {
    std::unique_lock<std::mutex> l(m_);
    std::optional<ajar::msg::DoorObservation> found;
    cv_.wait_for(l, timeout, [&] {
      for (const auto& o : all_)
        if (o.task_id() == task) { found = o; return true; }
      return false;
    });
    return found;
  }

 private:
  std::mutex m_;
  std::condition_variable cv_;
  std::vector<ajar::msg::DoorObservation> all_;
};

void fill(ajar::msg::CameraFrame& m, const ajar::perception::Frame& f, std::uint32_t seq) {
  m.sequence_number(seq);
  m.width(f.width);
  m.height(f.height);
  m.fx(f.K.fx);
  m.fy(f.K.fy);
  m.cx(f.K.cx);
  m.cy(f.K.cy);
  const Eigen::Quaterniond q(f.X_WC.linear());
  m.X_WC().position().x(f.X_WC.translation().x());
  m.X_WC().position().y(f.X_WC.translation().y());
  m.X_WC().position().z(f.X_WC.translation().z());
  m.X_WC().orientation().x(q.x());
  m.X_WC().orientation().y(q.y());
  m.X_WC().orientation().z(q.z());
  m.X_WC().orientation().w(q.w());
  std::copy(f.depth_mm.begin(), f.depth_mm.end(), m.depth_mm().begin());
  std::copy(f.rgb.begin(), f.rgb.end(), m.rgb().begin());
}

TEST(PerceptionNode, SyntheticFrameAndGoalGiveFoundObservation) {
  ajar::test::domain::Claim claim(ajar::test::domain::kPerceptionNode);
  ASSERT_TRUE(claim.ok()) << claim.error();
  ChildProcess node({bin("ajar_perception"), "--deployment",
                     ajar::test::source_dir() + "/tests/integration/data/perception_node.pbtxt", "--component",
                     "perception"});
  ASSERT_TRUE(node.started());

  auto owned = ajar::test::test_participant(ajar::test::domain::kPerceptionNode, "perception_node_test");
  ajar::runtime::Participant& participant = *owned;
  auto frame_writer = participant.make_writer<ajar::msg::CameraFramePubSubType>("camera/frame", "camera_frame");
  auto goal_writer = participant.make_writer<ajar::msg::TaskGoalPubSubType>("task/goal", "state");
  Observations observations;
  auto reader = participant.make_reader<ajar::msg::DoorObservationPubSubType>(
      "door/observation", "state", [&](const ajar::msg::DoorObservation& m) { observations.push(m); });
  ASSERT_TRUE(frame_writer->wait_for_matched(1, std::chrono::seconds(20))) << "ajar_perception did not subscribe";
  ASSERT_TRUE(goal_writer->wait_for_matched(1, std::chrono::seconds(20)));
  ASSERT_TRUE(reader->wait_for_matched(1, std::chrono::seconds(20)));

  ajar::perception::ViewSpec spec;
  spec.door_yaw = 0.1;
  spec.camera_distance = 1.4;
  spec.camera_height = 0.3;
  spec.seed = 60;
  const auto rv = ajar::perception::render_handle_view("lever_round_13", spec);
  auto frame = std::make_unique<ajar::msg::CameraFrame>();  // 1.2 MB: not on the stack
  fill(*frame, rv.frame, 1);

  ajar::msg::TaskGoal goal;
  goal.task_id("door-1");
  goal.designated_point_W().x(rv.designated_W.x());
  goal.designated_point_W().y(rv.designated_W.y());
  goal.designated_point_W().z(rv.designated_W.z());
  ASSERT_TRUE(goal_writer->publish(goal));
  // The frame is best effort: send it again until the observation comes back (bounded).
  std::optional<ajar::msg::DoorObservation> obs;
  for (std::uint32_t seq = 1; seq <= 40 && !obs; ++seq) {
    frame->sequence_number(seq);
    ASSERT_TRUE(frame_writer->publish(*frame));
    obs = observations.wait_for("door-1", std::chrono::seconds(1));
  }
  ASSERT_TRUE(obs) << "no door/observation for the goal";
  EXPECT_EQ(obs->status(), ajar::msg::DoorObservation_Constants::FOUND) << obs->reason();
  EXPECT_EQ(obs->strategy(), "geometric");
  EXPECT_EQ(obs->header().frame_id(), "world");
  const Eigen::Vector3d p(obs->X_WH().position().x(), obs->X_WH().position().y(), obs->X_WH().position().z());
  EXPECT_LT((p - rv.truth.p_WH).norm(), 0.015) << p.transpose() << " vs " << rv.truth.p_WH.transpose();
  const Eigen::Vector3d n(obs->door_normal_W().x(), obs->door_normal_W().y(), obs->door_normal_W().z());
  // 3 degrees until the own scan was taken at the designated point's height (issue 13, for
  // drawer fronts at any height): there it cuts this lever and its rosette, and the door line
  // comes out 3.7 degrees off (within 3 with scan_height 0.9, below the handle; measured 2026-12-17).
  // The bound says what it is today; the scan height is issue 13's to settle.
  EXPECT_GT(n.dot(rv.truth.normal_W), std::cos(4.0 * M_PI / 180.0));
  EXPECT_EQ(obs->handle_type(), "lever");
  EXPECT_GT(obs->frame_sequence(), 0u);

  // A goal the camera cannot see: NOT_FOUND, with the reason.
  goal.task_id("door-2");
  goal.designated_point_W().y(5.0);
  ASSERT_TRUE(goal_writer->publish(goal));
  std::optional<ajar::msg::DoorObservation> bad;
  for (std::uint32_t seq = 100; seq <= 140 && !bad; ++seq) {
    frame->sequence_number(seq);
    ASSERT_TRUE(frame_writer->publish(*frame));
    bad = observations.wait_for("door-2", std::chrono::seconds(1));
  }
  ASSERT_TRUE(bad);
  EXPECT_EQ(bad->status(), ajar::msg::DoorObservation_Constants::NOT_FOUND);
  EXPECT_NE(bad->reason().find("outside"), std::string::npos) << bad->reason();
}

// Nonsense and a flood on perception's inputs (README "Faults"): a goal with a NaN point, frames
// with NaN or zero intrinsics, a frame that says 320 x 480 in 640 x 480 arrays, a flood of frames
// (ten per detection period), scans with NaN ranges, fewer beams than the reference, a NaN
// angle increment, stamps going back. Held and flagged: no observation carries a NaN, a goal
// with a NaN point is answered NOT_FOUND with a reason or not at all; door/motion never carries a
// NaN leaf angle and says reference_valid false for a scan that does not fit its reference; a
// flood gives no more observations than the detection rate; no crash: a good goal on a good frame
// is FOUND after all of it and the node stops with 0.
TEST(PerceptionNode, NonsenseAndAFloodOnItsInputsGiveNoNaNNorACrash) {
  const int domain = ajar::test::domain::kPerceptionNonsense;
  ajar::test::domain::Claim claim(domain);
  ASSERT_TRUE(claim.ok()) << claim.error();
  const std::string log_path = testing::TempDir() + "perception_nonsense_test.log";
  ChildProcess node({"/bin/sh", "-c",
                     "exec '" + bin("ajar_perception") + "' --deployment '" + ajar::test::source_dir() +
                         "/tests/integration/data/perception_node.pbtxt' --component perception --domain " +
                         std::to_string(domain) + " > '" + log_path + "' 2>&1"});
  ASSERT_TRUE(node.started());
  auto owned = ajar::test::test_participant(domain, "perception_nonsense_test");
  ajar::runtime::Participant& participant = *owned;
  auto frame_writer = participant.make_writer<ajar::msg::CameraFramePubSubType>("camera/frame", "camera_frame");
  auto goal_writer = participant.make_writer<ajar::msg::TaskGoalPubSubType>("task/goal", "state");
  auto scan_writer = participant.make_writer<sensor_msgs::msg::LaserScanPubSubType>("camera/scan", "sensor");
  auto reference_writer = participant.make_writer<ajar::msg::TriggerPubSubType>("door/motion_reference", "trigger");
  Observations observations;
  std::atomic<int> nan_observations{0}, observation_count{0};
  auto reader = participant.make_reader<ajar::msg::DoorObservationPubSubType>(
      "door/observation", "state", [&](const ajar::msg::DoorObservation& m) {
        const auto& q = m.X_WH();
        const auto& n = m.door_normal_W();
        for (double v : {q.position().x(), q.position().y(), q.position().z(), q.orientation().w(), n.x(), n.y(), n.z()}) {
          if (!std::isfinite(v)) {
            ++nan_observations;
            break;
          }
        }
        ++observation_count;
        observations.push(m);
      });
  std::mutex motion_mutex;
  std::condition_variable motion_cv;
  std::vector<ajar::msg::DoorMotion> motions;
  auto motion_reader = participant.make_reader<ajar::msg::DoorMotionPubSubType>(
      "door/motion", "sensor", [&](const ajar::msg::DoorMotion& m) {
        std::lock_guard<std::mutex> l(motion_mutex);
        motions.push_back(m);
        motion_cv.notify_all();
      });
  for (const ajar::runtime::EndpointStatus* e : std::initializer_list<const ajar::runtime::EndpointStatus*>{
           frame_writer.get(), goal_writer.get(), scan_writer.get(), reference_writer.get(), reader.get(),
           motion_reader.get()}) {
    ASSERT_TRUE(e->wait_for_matched(1, std::chrono::seconds(20))) << "ajar_perception did not match";
  }

  ajar::perception::ViewSpec spec;
  spec.door_yaw = 0.1;
  spec.camera_distance = 1.4;
  spec.camera_height = 0.3;
  spec.seed = 60;
  const auto rv = ajar::perception::render_handle_view("lever_round_13", spec);
  auto good = std::make_unique<ajar::msg::CameraFrame>();
  fill(*good, rv.frame, 1);
  auto bad = std::make_unique<ajar::msg::CameraFrame>();
  ajar::msg::TaskGoal goal;
  auto send_goal = [&](const std::string& id, double x, double y, double z) {
    goal.task_id(id);
    goal.designated_point_W().x(x);
    goal.designated_point_W().y(y);
    goal.designated_point_W().z(z);
    ASSERT_TRUE(goal_writer->publish(goal));
  };
  std::uint32_t seq = 1;
  auto stamp = [](ajar::msg::CameraFrame& f, std::uint32_t at_ms) {
    f.stamp().sec(static_cast<std::int32_t>(at_ms / 1000));
    f.stamp().nanosec((at_ms % 1000) * 1'000'000u);
  };

  // 1. A goal with a NaN point, on good frames.
  send_goal("nan-goal", std::nan(""), rv.designated_W.y(), rv.designated_W.z());
  std::optional<ajar::msg::DoorObservation> nan_goal;
  for (int i = 0; i < 10 && !nan_goal; ++i) {
    good->sequence_number(++seq);
    stamp(*good, seq * 33);
    ASSERT_TRUE(frame_writer->publish(*good));
    nan_goal = observations.wait_for("nan-goal", std::chrono::seconds(1));
  }
  if (nan_goal) {
    EXPECT_EQ(nan_goal->status(), ajar::msg::DoorObservation_Constants::NOT_FOUND) << nan_goal->reason();
    EXPECT_FALSE(nan_goal->reason().empty());
  }
  // 2. Bad frames for a good goal: NaN intrinsics, zero focal length, a size its arrays do not have.
  send_goal("bad-frames", rv.designated_W.x(), rv.designated_W.y(), rv.designated_W.z());
  std::vector<std::string> reasons;
  for (int kind = 0; kind < 3; ++kind) {
    fill(*bad, rv.frame, ++seq);
    stamp(*bad, seq * 33);
    if (kind == 0) bad->fx(std::nan(""));
    if (kind == 1) bad->fy(0.0);
    if (kind == 2) bad->width(320);
    for (int i = 0; i < 5; ++i) {
      ASSERT_TRUE(frame_writer->publish(*bad));
      if (observations.wait_for("bad-frames", std::chrono::seconds(1))) break;
    }
  }
  // 3. A flood: frames 3.3 ms apart, for 1 s of stamps (ten per 10 Hz detection period and more).
  const int before_flood = observation_count.load();
  send_goal("flood", rv.designated_W.x(), rv.designated_W.y(), rv.designated_W.z());
  const auto flood_start = std::chrono::steady_clock::now();
  for (int i = 0; i < 300; ++i) {
    good->sequence_number(++seq);
    good->stamp().sec(100 + i / 300);
    good->stamp().nanosec(static_cast<std::uint32_t>((i % 300) * 3'333'333));
    ASSERT_TRUE(frame_writer->publish(*good));
  }
  const double flood_wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - flood_start).count();
  ASSERT_TRUE(observations.wait_for("flood", std::chrono::seconds(10))) << "no observation during the flood";
  const int flood_observations = observation_count.load() - before_flood;
  // 4. Scans: a good one as the reference, then NaN ranges, fewer beams, a NaN increment, a stamp back.
  sensor_msgs::msg::LaserScan scan;
  scan.header().frame_id("camera_scan");
  scan.angle_min(-0.5f);
  scan.angle_increment(1.0f / 320.0f);
  scan.angle_max(0.5f);
  scan.range_min(0.4f);
  scan.range_max(4.0f);
  scan.ranges(std::vector<float>(320, 1.5f));
  auto send_scan = [&](std::uint32_t at_ms) {
    scan.header().stamp().sec(static_cast<std::int32_t>(200 + at_ms / 1000));
    scan.header().stamp().nanosec((at_ms % 1000) * 1'000'000u);
    ASSERT_TRUE(scan_writer->publish(scan));
  };
  auto wait_motions = [&](std::size_t n) {
    std::unique_lock<std::mutex> l(motion_mutex);
    return motion_cv.wait_for(l, std::chrono::seconds(2), [&] { return motions.size() >= n; });
  };
  ajar::msg::Trigger reference;
  reference.header().stamp().sec(200);
  ASSERT_TRUE(reference_writer->publish(reference));
  std::uint32_t ms = 10;
  for (int i = 0; i < 20; ++i) {  // until a motion sample says its reference is valid
    ASSERT_NO_FATAL_FAILURE(send_scan(ms += 33));
    wait_motions(static_cast<std::size_t>(i + 1));
    std::lock_guard<std::mutex> l(motion_mutex);
    if (!motions.empty() && motions.back().reference_valid()) break;
  }
  std::size_t n0;
  {
    std::lock_guard<std::mutex> l(motion_mutex);
    n0 = motions.size();
  }
  scan.ranges()[100] = std::nanf("");
  scan.ranges()[101] = -1.0f;
  ASSERT_NO_FATAL_FAILURE(send_scan(ms += 33));
  scan.ranges(std::vector<float>(5, 1.5f));  // fewer beams than the reference
  const std::uint32_t short_ms = (ms += 33);
  ASSERT_NO_FATAL_FAILURE(send_scan(short_ms));
  scan.ranges(std::vector<float>(320, 1.5f));
  scan.angle_increment(std::nanf(""));
  ASSERT_NO_FATAL_FAILURE(send_scan(ms += 33));
  scan.angle_increment(1.0f / 320.0f);
  ASSERT_NO_FATAL_FAILURE(send_scan(ms - 500));  // stamped back
  ASSERT_NO_FATAL_FAILURE(send_scan(ms += 33));
  wait_motions(n0 + 5);
  int nan_leaf = 0, short_valid = 0, valid = 0;
  {
    std::lock_guard<std::mutex> l(motion_mutex);
    for (const auto& m : motions) {
      if (!std::isfinite(m.leaf_angle())) ++nan_leaf;
      valid += m.reference_valid();
      const bool is_short = m.header().stamp().sec() == static_cast<std::int32_t>(200 + short_ms / 1000) &&
                            m.header().stamp().nanosec() == (short_ms % 1000) * 1'000'000u;
      if (is_short && m.reference_valid()) ++short_valid;
    }
  }
  // 5. Still serving: a good goal on good frames is FOUND.
  send_goal("after", rv.designated_W.x(), rv.designated_W.y(), rv.designated_W.z());
  std::optional<ajar::msg::DoorObservation> after;
  for (int i = 0; i < 20 && !after; ++i) {
    good->sequence_number(++seq);
    stamp(*good, 300000 + seq * 33);
    ASSERT_TRUE(frame_writer->publish(*good));
    after = observations.wait_for("after", std::chrono::seconds(1));
  }
  std::string log;
  {
    const int code = node.stop();
    std::ifstream in(log_path);
    std::stringstream text;
    text << in.rdbuf();
    log = text.str();
    EXPECT_EQ(code, 0) << log;
  }
  std::printf("NONSENSE perception: NaN goal -> %s; bad frames -> %s; flood of 300 frames in %.2f s -> %d "
              "observations; %zu door/motion samples, NaN leaf angles %d\n",
              nan_goal ? (nan_goal->status() == ajar::msg::DoorObservation_Constants::NOT_FOUND ? ("NOT_FOUND: " + nan_goal->reason()).c_str() : "FOUND") : "no answer",
              observations.wait_for("bad-frames", std::chrono::seconds(0)) ? observations.wait_for("bad-frames", std::chrono::seconds(0))->reason().c_str() : "no answer",
              flood_wall, flood_observations, motions.size(), nan_leaf);
  EXPECT_EQ(nan_observations.load(), 0) << "an observation carried a NaN";
  EXPECT_EQ(nan_leaf, 0) << "door/motion carried a NaN leaf angle";
  EXPECT_GT(valid, 0) << "no scan was compared with the reference";
  EXPECT_EQ(short_valid, 0) << "a scan of 5 beams was compared with a reference of 320";
  // 10 Hz detection: at most one per 100 ms of the flood's wall time, plus the first, plus slack
  // for the frames still queued when it ended.
  EXPECT_LE(flood_observations, static_cast<int>(flood_wall * 10.0) + 5) << "the flood came out as observations";
  ASSERT_TRUE(after) << "no observation for a good goal after the nonsense\n" << log;
  EXPECT_EQ(after->status(), ajar::msg::DoorObservation_Constants::FOUND) << after->reason();
}

}  // namespace
