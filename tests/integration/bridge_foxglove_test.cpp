// `ajar bridge` with a real Foxglove client (issue 17). data/bridge_live.pbtxt runs the F/T driver on
// the shipped door trace's raw F/T (ft/wrench at 1 kHz), a replay of that run's task/event and
// door/observation, and the bridge as a deployment component. The client
// (bridge_npm/client.cjs, @foxglove/ws-protocol + @foxglove/omgidl-serialization, installed with
// npm ci from the pinned lock file) lists the channels, decodes /ft/wrench and /task/event,
// sends bad input, tries to advertise and publish /arm/equilibrium_point, publishes a task/goal, and
// decodes the views (/camera/image and /camera/cloud of this test's camera frames, /door/markers of
// the replayed observations). This test, on the bus, asserts that the goal arrived decoded as sent, that nothing
// was written on arm/equilibrium_point (a reader that matches any writer saw none, and discovery
// saw no writer of it), and that the bridge is still running after all that.
// Also: the real planner takes a goal published from the client (data/bridge_planner.pbtxt: its
// task/status names the task), and a publish list naming a robot command is refused at start.
// Domains kBridgeLive, kBridgePlanner, kBridgeRefusal; waits on samples and process ends, never on time alone.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <iostream>

#include <atomic>
#include <chrono>
#include <cmath>
#include <memory>
#include <string>
#include <thread>

#include "../support/child_process.hpp"
#include "../support/domains.hpp"
#include "../support/participant.hpp"
#include "../support/process.hpp"
#include "ajar/CameraFramePubSubTypes.h"
#include "ajar/EquilibriumPointPubSubTypes.h"
#include "ajar/TaskGoalPubSubTypes.h"
#include "ajar/TaskStatusPubSubTypes.h"
#include "ajar/runtime/graph.hpp"
#include "e2e_support.hpp"

namespace {

using namespace std::chrono_literals;

constexpr int kPort = 18765;         // bridge_live.pbtxt
constexpr int kPlannerPort = 18766;  // bridge_planner.pbtxt
constexpr char kTaskId[] = "bridge_test_goal";

// True once something accepts TCP connections on 127.0.0.1:port (the bridge binds before it joins
// the bus, so this also bounds how long discovery has to find it).
bool wait_for_port(int port, std::chrono::milliseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < end) {
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<uint16_t>(port));
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    const bool ok = ::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
    ::close(fd);
    if (ok) return true;
    // A port that is not open yet answers at once (connection refused): retry at a human pace.
    std::this_thread::sleep_for(50ms);
  }
  return false;
}

// A 64 x 48 frame, every pixel at 1.5 m, the camera 1.2 m above the world's origin: what the
// client checks the image and point cloud views against.
std::unique_ptr<ajar::msg::CameraFrame> test_frame() {
  auto f = std::make_unique<ajar::msg::CameraFrame>();
  f->stamp().sec(1);
  f->width(64);
  f->height(48);
  f->fx(60);
  f->fy(60);
  f->cx(32);
  f->cy(24);
  f->X_WC().position().z(1.2);
  f->X_WC().orientation().w(1);
  for (size_t i = 0; i < 64 * 48; ++i) {
    f->depth_mm()[i] = 1500;
    f->rgb()[3 * i] = static_cast<uint8_t>(i % 64 * 4);
  }
  return f;
}

struct Seen {
  size_t goals = 0;
  ajar::msg::TaskGoal goal;
  size_t equilibrium_points = 0;
};

TEST(BridgeFoxglove, AFoxgloveClientWatchesTheRunAndPublishesAGoalButNoArmCommand) {
  ajar::test::domain::Claim claim(ajar::test::domain::kBridgeLive);
  ASSERT_TRUE(claim.ok()) << claim.error();
  auto participant = ajar::test::test_participant(ajar::test::domain::kBridgeLive, "bridge_test");
  ajar::test::Box box;
  Seen seen;
  // The planner's reading of task/goal (profile `event`): also what makes the bridge advertise it.
  auto goals = participant->make_reader<ajar::msg::TaskGoalPubSubType>(
      "task/goal", "event", [&](const ajar::msg::TaskGoal& g) {
        box.update([&] {
          ++seen.goals;
          seen.goal = g;
        });
      });
  // Default QoS (best effort, volatile, no deadline): it matches any writer, so a bridge that wrote
  // arm/equilibrium_point whatever its QoS would be seen here.
  auto eps = participant->make_reader<ajar::msg::EquilibriumPointPubSubType>(
      "arm/equilibrium_point", "", [&](const ajar::msg::EquilibriumPoint&) { box.update([&] { ++seen.equilibrium_points; }); });
  ajar::runtime::GraphMonitor graph(ajar::test::domain::kBridgeLive, "bridge_test_graph");
  // The camera's frames for the image and cloud views, 10 Hz while the client runs (best effort:
  // the bridge reads what arrives).
  auto frames = participant->make_writer<ajar::msg::CameraFramePubSubType>("camera/frame", "camera_frame");
  std::atomic<bool> camera_on{true};
  std::thread camera([&] {
    const auto frame = test_frame();
    while (camera_on.load()) {
      frames->publish(*frame);
      std::this_thread::sleep_for(100ms);  // the publisher's pace, not a synchronisation
    }
  });
  struct StopCamera {
    std::atomic<bool>& on;
    std::thread& t;
    ~StopCamera() {
      on = false;
      if (t.joinable()) t.join();
    }
  } stop_camera{camera_on, camera};

  ajar::test::ChildProcess launch({ajar::test::bin("ajar"), "launch",
                                   ajar::test::source_dir() + "/tests/integration/data/bridge_live.pbtxt"});
  ASSERT_TRUE(launch.started());
  ASSERT_TRUE(wait_for_port(kPort, 60s)) << "the bridge did not listen on 127.0.0.1:" << kPort << " within 60 s";

  ajar::test::ChildProcess client({"/bin/bash", ajar::test::source_dir() + "/tests/integration/bridge_npm/run.sh",
                                   "ws://127.0.0.1:" + std::to_string(kPort), kTaskId, "90", "--views"});
  ASSERT_TRUE(client.started());
  int client_code = -1;
  ASSERT_TRUE(client.wait_for_exit(240s, client_code)) << "the Foxglove client did not end within 240 s";
  EXPECT_EQ(client_code, 0) << "the Foxglove client's checks failed (its RESULT line and FAILED lines above)";

  ASSERT_TRUE(box.wait([&] { return seen.goals >= 1; }, 10s)) << "no task/goal reached the bus";
  box.read([&] {
    EXPECT_EQ(seen.goals, 1u);
    EXPECT_EQ(seen.goal.task_id(), kTaskId);
    EXPECT_DOUBLE_EQ(seen.goal.designated_point_W().x(), 1.25);
    EXPECT_DOUBLE_EQ(seen.goal.designated_point_W().y(), -0.5);
    EXPECT_DOUBLE_EQ(seen.goal.designated_point_W().z(), 0.95);
    EXPECT_EQ(seen.goal.strategy(), "fused");
    EXPECT_EQ(seen.goal.direction(), "auto");
    EXPECT_EQ(seen.goal.max_attempts(), 2u);
    EXPECT_EQ(seen.equilibrium_points, 0u) << "an equilibrium point reached the bus";
    return 0;
  });
  // The client's refused publish came before its goal, and the goal has arrived: a writer the bridge
  // had made for the refused channel would have been discovered by now.
  EXPECT_EQ(eps->matched(), 0u) << "a writer of arm/equilibrium_point matched";
  for (const auto& e : graph.endpoints()) {
    EXPECT_FALSE(e.is_writer && e.topic == "rt/arm/equilibrium_point") << "a writer of arm/equilibrium_point: " << e.participant;
  }
  int launch_code = -1;
  EXPECT_FALSE(launch.wait_for_exit(0ms, launch_code)) << "the launch (bridge) ended with " << launch_code;
  EXPECT_EQ(launch.stop(), 0);
}

TEST(BridgeFoxglove, ThePlannerTakesAGoalPublishedFromFoxglove) {
  ajar::test::domain::Claim claim(ajar::test::domain::kBridgePlanner);
  ASSERT_TRUE(claim.ok()) << claim.error();
  auto participant = ajar::test::test_participant(ajar::test::domain::kBridgePlanner, "bridge_planner_test");
  ajar::test::Box box;
  std::string phase_of_task;  // the planner's phase name for the client's task, once it reports it
  auto status = participant->make_reader<ajar::msg::TaskStatusPubSubType>(
      "task/status", "state", [&](const ajar::msg::TaskStatus& s) {
        if (s.task_id() == kTaskId) box.update([&] { phase_of_task = s.phase_name(); });
      });
  ajar::test::ChildProcess launch({ajar::test::bin("ajar"), "launch",
                                   ajar::test::source_dir() + "/tests/integration/data/bridge_planner.pbtxt"});
  ASSERT_TRUE(launch.started());
  ASSERT_TRUE(wait_for_port(kPlannerPort, 60s)) << "the bridge did not listen on 127.0.0.1:" << kPlannerPort;
  ajar::test::ChildProcess client({"/bin/bash", ajar::test::source_dir() + "/tests/integration/bridge_npm/run.sh",
                                   "ws://127.0.0.1:" + std::to_string(kPlannerPort), kTaskId, "60", "--goal-only"});
  ASSERT_TRUE(client.started());
  int client_code = -1;
  ASSERT_TRUE(client.wait_for_exit(180s, client_code)) << "the Foxglove client did not end within 180 s";
  EXPECT_EQ(client_code, 0);
  EXPECT_TRUE(box.wait([&] { return !phase_of_task.empty(); }, 20s))
      << "the planner reported no status of task '" << kTaskId << "'";
  box.read([&] {
    std::cout << "planner: task '" << kTaskId << "' in phase " << phase_of_task << "\n";
    return 0;
  });
  EXPECT_EQ(launch.stop(), 0);
}

TEST(BridgeFoxglove, APublishListNamingARobotCommandIsRefusedAtStart) {
  ajar::test::domain::Claim claim(ajar::test::domain::kBridgeRefusal);
  ASSERT_TRUE(claim.ok()) << claim.error();
  ajar::test::ChildProcess bridge({ajar::test::bin("ajar"), "bridge", "--port", "0", "--domain",
                                   std::to_string(ajar::test::domain::kBridgeRefusal), "--publish", "task/goal",
                                   "arm/equilibrium_point"});
  ASSERT_TRUE(bridge.started());
  int code = -1;
  ASSERT_TRUE(bridge.wait_for_exit(30s, code));
  EXPECT_EQ(code, 2);
}

}  // namespace
