// A network cut between hosts in the middle of a task (issue 15, README "Faults: ... a network
// cut"). Three hosts made as network namespaces (netns_hosts.sh), as distributed_door_test does:
//   sensor_pc    the world (lockstep), tactile and F/T drivers
//   arm_pc       the arm driver
//   planning_pc  planner, monitor and this test (the external "observer", which plays perception
//                from the world's geometry: the Kinect is off, so a run takes about a minute)
// lever_pull.pbtxt, the planner pulling, simple discovery (multicast), UDPv4 only between hosts.
// 0.1 s of sim time into the pull (OPEN: the lever grasped and turned) arm_pc's cable is pulled
// (its bridge port down: no frame in or out, the host's own configuration untouched) for
// kCutFor of wall time, longer than the 1 s liveliness lease of arm/equilibrium_point and shorter
// than Fast DDS's 20 s participant lease (so no participant is dropped), then plugged in again.
// Asserts:
//   - the cut is real: arm_pc receives (almost) nothing over its link while it lasts;
//   - the arm holds: the lockstep world waits for the arm's torque command of the step it is at,
//     so sim time stands still (at most kFrozenSim more) and the arm with it, as on its brakes; the
//     measured TCP pose (arm/gripper_pose X_WG) and the commanded pose never step above 5 mm;
//   - reported: the world logs whom it waits for (the arm's hw/arm/torque_cmd, by name) and the arm
//     driver logs that the planner's liveliness lapsed (on sim time it does not act on that: the
//     world stands still); the test prints the monitor's log lines of the cut;
//   - recovery: after the restore the world goes on within kRecoverWithin of wall time;
//   - the task resumes: the monitor's SUCCESS with the door at least 30 degrees in sim/truth, at
//     most 45 N, every host's launch exits 0.
// Needs root (CI and this machine have it); without namespaces it fails and says why.
// Domain kNetworkCut (tests/support/domains.hpp); CTest labels "e2e;distributed;faults",
// resource lock ajar_e2e.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "../support/child_process.hpp"
#include "../support/domains.hpp"
#include "../support/process.hpp"
#include "ajar/sim/observed_door.hpp"
#include "lockstep_observer.hpp"
#include "netns_hosts.hpp"

namespace {

using namespace std::chrono_literals;
using ajar::test::bin;
using ajar::test::ChildProcess;
using ajar::test::NetnsHosts;
using ajar::test::source_dir;
namespace msg = ajar::msg;
namespace K = ajar::msg::SemanticEvent_Constants;
namespace S = ajar::msg::TaskStatus_Constants;

constexpr auto kCutFor = 5s;            // wall: beyond the 1 s command liveliness lease, within the 20 s participant lease
constexpr double kFrozenSim = 0.02;     // [s] sim time may pass during the cut (the step under way, one 100 Hz pose)
constexpr auto kRecoverWithin = 30s;    // wall, after the restore: rediscovery is not needed, repairs are
constexpr double kMaxStep = 0.005;      // [m] per sample: larger is a jump
constexpr double kJumpWindow = 0.5;     // [s] sim, after the cut's end: where the arm is checked for jumps
constexpr double kForceLimit = 45.0;    // [N] seed 001
constexpr double kSuccessOpen = 0.524;  // [rad] seed 001's 35 degrees less 5, as e2e_door_test
const std::vector<std::string> kHosts = {"sensor_pc", "arm_pc", "planning_pc"};
constexpr char kSubnet[] = "10.76.0";  // 10.77-10.79 are distributed_door_test's
constexpr char kCutHost[] = "arm_pc";

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// lever_pull.pbtxt as the e2e test knows it (e2e_door_test.cpp): robot at (-0.8, -0.25), hinge left.
ajar::sim::DoorGeometry lever_pull_door() {
  ajar::sim::DoorGeometry g;
  g.robot_y = -0.25;
  g.hinge_right = false;
  return g;
}

// Every sample that crosses arm_pc's link must survive the cut: the lockstep world waits until
// each reader took each sample, and a best-effort sample lost is never sent again (the first run
// of this test stalled for good so: "arm has not taken 1 sample(s) of hw/gripper/state"). The rest
// is reliable (arm/*, hw/gripper/cmd, sim/lockstep) or sent again by the world while it waits
// (hw/arm/state, clock); hw/gripper/state (100 Hz, QoS "sensor") is bound to "sensor_network",
// as in deployments/multi_host.pbtxt, for the world that writes it and the arm that reads it.
constexpr char kGripperStateAcross[] = " topics { name: \"hw/gripper/state\" qos_profile: \"sensor_network\" }";

std::string write_deployment(int domain) {
  const std::string src = source_dir();
  const auto door = lever_pull_door();
  const std::string path = testing::TempDir() + "ajar_network_cut.pbtxt";
  std::ofstream f(path);
  f << "name: \"network_cut\"\n"
    << "domain_id: " << domain << "\n"
    << "qos_file: \"" << src << "/deployments/qos/ajar_qos.xml\"\n"
    << "clock: CLOCK_SIM\n";
  for (size_t i = 0; i < kHosts.size(); ++i) {
    f << "hosts { name: \"" << kHosts[i] << "\" address: \"" << kSubnet << "." << i + 1 << "\" }\n";
  }
  f << "components { name: \"sim\" kind: \"sim\" host: \"sensor_pc\" sim { world: \"" << src
    << "/hw_emulators/worlds/lever_pull.pbtxt\" lockstep: true seed: 1 overrides { kinect_rate_hz: -1 } }"
    << kGripperStateAcross << " }\n"
    << "components { name: \"tactile\" kind: \"tactile\" host: \"sensor_pc\" source: SOURCE_BUS tactile { } }\n"
    << "components { name: \"ft_sensor\" kind: \"ft_sensor\" host: \"sensor_pc\" source: SOURCE_BUS"
    << " ft_sensor { tare_on_start: true } }\n"
    << "components { name: \"arm\" kind: \"arm\" host: \"arm_pc\"" << kGripperStateAcross << " arm { robot: \"" << src
    << "/deployments/robots/iiwa14.pbtxt\" } }\n"
    << "components { name: \"planner\" kind: \"planner\" host: \"planning_pc\" planner { designated_point_W: ["
    << -door.robot_x - door.standoff << ", " << -door.robot_y << ", " << door.height
    << "] default_strategy: \"fused\" direction: \"pull\" exit_when_done: true perceive_timeout: 20 reach: 1.0 } }\n"
    << "components { name: \"monitor\" kind: \"monitor\" host: \"planning_pc\" monitor { sensor_deadline: 2.0 } }\n"
    << "components { name: \"" << ajar::test::kObserverName << "\" kind: \"observer\" host: \"planning_pc\" external: true }\n"
    << "until_exit_of: \"planner\"\n";
  return path;
}

struct PoseSample {
  double t;  // sim [s]
  geometry_msgs::msg::Pose X_WG;
};

// The lines of `text` that contain `what`, at most `max` of them.
std::string lines_with(const std::string& text, const std::string& what, int max = 8) {
  std::istringstream in(text);
  std::string line, out;
  for (int n = 0; std::getline(in, line) && n < max;) {
    if (line.find(what) != std::string::npos) {
      out += "    " + line + "\n";
      ++n;
    }
  }
  return out;
}

TEST(NetworkCut, TheArmPcCutMidPullHoldsAndTheTaskResumesWhenTheLinkReturns) {
  const int domain = ajar::test::domain::kNetworkCut;
  ajar::test::domain::Claim claim(domain);
  ASSERT_TRUE(claim.ok()) << claim.error();
  NetnsHosts net("ajc_", kSubnet, kHosts, /*multicast=*/true);
  ASSERT_TRUE(net.ok()) << net.error() << "\nThis test needs root and network namespaces (see netns_hosts.sh check).";
  ASSERT_EQ(net.enter("planning_pc"), "") << "the test cannot join host planning_pc";

  const std::string deployment = write_deployment(domain);
  ajar::test::Observer observer(deployment, domain);
  ajar::test::Box box;
  std::vector<PoseSample> measured, commanded;
  auto pose_reader = observer.context().make_reader<msg::GripperPosePubSubType>(
      "arm/gripper_pose", "state", [&](const msg::GripperPose& p) {
        box.update([&] { measured.push_back({ajar::test::seconds(p.header().stamp()), p.X_WG()}); });
      });
  auto ep_reader = observer.context().make_reader<msg::EquilibriumPointPubSubType>(
      "arm/equilibrium_point", "command", [&](const msg::EquilibriumPoint& p) {
        box.update([&] { commanded.push_back({ajar::test::seconds(p.header().stamp()), p.X_WG()}); });
      });
  // Perception from the world's geometry: to the goal, and while the planner perceives.
  auto obs_writer = observer.context().make_writer<msg::DoorObservationPubSubType>("door/observation", "state");
  const auto door = lever_pull_door();
  auto last_answer = std::make_shared<double>(-1.0);
  observer.start(
      [&](const msg::TaskGoal& g) { obs_writer->publish(ajar::sim::observed_door(door, g.task_id(), "network cut test")); },
      [&, last_answer](const msg::TaskStatus& s, double) {
        const double sim_now = ajar::test::seconds(s.header().stamp());
        if (s.phase() != S::PERCEIVE || sim_now <= *last_answer + 0.1) return;
        *last_answer = sim_now;
        auto o = ajar::sim::observed_door(door, s.task_id(), "network cut test");
        o.header().stamp(s.header().stamp());
        obs_writer->publish(o);
      });

  const std::string dir = testing::TempDir();
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<std::unique_ptr<ChildProcess>> launches;
  std::vector<std::string> logs;
  for (const auto& host : kHosts) {
    logs.push_back(dir + "ajar_network_cut_" + host + ".log");
    launches.push_back(std::make_unique<ChildProcess>(net.exec_on(
        host, {bin("ajar"), "launch", deployment, "--host", host, "--domain", std::to_string(domain)}, logs.back())));
    ASSERT_TRUE(launches.back()->started()) << "cannot start the launch on " << host;
  }
  auto stop_all = [&] {
    for (auto& l : launches) l->stop();
  };
  auto tails = [&] {
    std::string s;
    for (size_t i = 0; i < kHosts.size(); ++i) {
      const std::string t = read_file(logs[i]);
      s += "--- " + kHosts[i] + " (" + logs[i] + "), last lines:\n" + t.substr(t.size() > 3000 ? t.size() - 3000 : 0) + "\n";
    }
    return s;
  };

  // Mid-task: 0.1 s of sim time into the pull.
  double open_at = -1;
  const bool opening = observer.wait(
      [&](const ajar::test::RunRecord& r) {
        if (r.phases.empty()) return false;
        const auto& last = r.phases.back();
        if (last.value == S::DONE || last.value == S::FAILED) return true;
        if (last.value != S::OPEN) return false;
        open_at = last.t;
        return r.sim_now >= open_at + 0.1;
      },
      400s);
  if (!opening || open_at < 0) {
    stop_all();
    FAIL() << "the task never reached OPEN\n" << tails();
  }

  // The cut.
  const double sim_before_cut = observer.sim_now();
  const std::string cut_error = net.cut(kCutHost);
  const auto cut_at = std::chrono::steady_clock::now();
  // From here on the link is down (the script took some 30 ms, in which the world went on).
  const auto before = net.link_bytes(kCutHost);
  const double sim_at_cut = observer.sim_now();
  if (!cut_error.empty()) {
    stop_all();
    FAIL() << cut_error;
  }
  // The cut lasts kCutFor: the test waits that long for the world to go on, which it must not.
  const bool moved_while_cut = observer.wait(
      [&](const ajar::test::RunRecord& r) { return r.sim_now > sim_at_cut + kFrozenSim; },
      std::chrono::duration_cast<std::chrono::milliseconds>(kCutFor));
  const double sim_at_restore = observer.sim_now();
  const auto during = net.link_bytes(kCutHost);
  const std::string restore_error = net.restore(kCutHost);
  const auto restored_at = std::chrono::steady_clock::now();
  ASSERT_EQ(restore_error, "");
  // Recovery: the world goes on.
  const bool recovered = observer.wait(
      [&](const ajar::test::RunRecord& r) { return r.sim_now > sim_at_restore + 0.05; },
      std::chrono::duration_cast<std::chrono::milliseconds>(kRecoverWithin));
  const double recover_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - restored_at).count();
  const double cut_s = std::chrono::duration<double>(restored_at - cut_at).count();

  int planning_code = -1;
  const bool ended = recovered && launches[2]->wait_for_exit(400s, planning_code);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const bool have_final = ended && observer.wait_for_final(10s);
  const ajar::test::RunRecord fig = observer.finish();
  pose_reader.reset();
  ep_reader.reset();
  int sensor_code = -1, arm_code = -1;
  const bool sensor_ended = ended && launches[0]->wait_for_exit(60s, sensor_code);
  const bool arm_ended = ended && launches[1]->wait_for_exit(60s, arm_code);
  stop_all();

  // Hold: the largest steps of the measured and the commanded pose from the cut until kJumpWindow
  // of sim time after it (where a jump on the link's return would be; after that the task goes on,
  // and the release and back-off move the commanded pose 17 mm per 20 ms by design).
  double arm_step = 0, arm_before = 0, command_step = 0;
  box.read([&] {
    for (size_t i = 1; i < measured.size(); ++i) {
      const double d = ajar::test::distance(measured[i].X_WG, measured[i - 1].X_WG);
      if (measured[i].t <= sim_before_cut) {
        arm_before = std::max(arm_before, d);
      } else if (measured[i].t <= sim_at_restore + kJumpWindow) {
        arm_step = std::max(arm_step, d);
      }
    }
    for (size_t i = 1; i < commanded.size(); ++i) {
      if (commanded[i].t > sim_before_cut && commanded[i].t <= sim_at_restore + kJumpWindow) {
        command_step = std::max(command_step, ajar::test::distance(commanded[i].X_WG, commanded[i - 1].X_WG));
      }
    }
    return 0;
  });
  const auto* final_event = fig.final_event();
  const double final_t = final_event ? ajar::test::seconds(final_event->header().stamp()) : -1;
  const auto* truth = final_event ? fig.truth_at(final_t) : nullptr;
  const double angle = truth ? truth->door_angle() : -1;
  std::string kinds;
  for (const auto& e : fig.event_samples) kinds += (kinds.empty() ? "" : ", ") + e.kind_name() + " from " + e.source();
  const std::string sensor_log = read_file(logs[0]), arm_log = read_file(logs[1]), planning_log = read_file(logs[2]);
  const uint64_t rx_cut = during.rx - before.rx, tx_cut = during.tx - before.tx;
  std::printf("NETWORK_CUT host=%s open_at=%.3fs before_cut_sim=%.3fs cut_at_sim=%.3fs sim_during_cut=+%.3fs cut_wall=%.2fs "
              "arm_pc_bytes_during_cut rx=%llu tx=%llu recovered_wall=%.2fs largest_step_mm(arm before/after=%.2f/%.2f "
              "command after=%.2f) exit=%d/%d/%d final=%s at %.3fs door_then=%.3frad (%.1f deg) max_force=%.1fN "
              "wall=%.1fs events=[%s]\n",
              kCutHost, open_at, sim_before_cut, sim_at_cut, sim_at_restore - sim_at_cut, cut_s,
              static_cast<unsigned long long>(rx_cut), static_cast<unsigned long long>(tx_cut), recover_s,
              arm_before * 1e3, arm_step * 1e3, command_step * 1e3, sensor_code, arm_code, planning_code,
              final_event ? final_event->kind_name().c_str() : "none", final_t, angle, angle * 180 / M_PI,
              fig.max_force, wall, kinds.c_str());
  std::printf("what each host logged of the cut:\n--- sensor_pc (the world):\n%s--- arm_pc:\n%s--- planning_pc (monitor, planner):\n%s%s",
              lines_with(sensor_log, "lockstep: waiting").c_str(), lines_with(arm_log, "lapsed").c_str(),
              lines_with(planning_log, "monitor] ").c_str(), lines_with(planning_log, "lapsed").c_str());

  EXPECT_LT(rx_cut, 20000u) << "arm_pc received " << rx_cut << " bytes while its cable was out: was it cut?";
  EXPECT_FALSE(moved_while_cut) << "the world went on while the arm was cut off (sim time " << observer.sim_now() << ")";
  EXPECT_LE(sim_at_restore - sim_at_cut, kFrozenSim);
  ASSERT_TRUE(recovered) << "the world did not go on within " << kRecoverWithin.count() << " s of the link's return\n"
                         << tails();
  EXPECT_LE(arm_step, kMaxStep) << "the arm jumped after the cut";
  EXPECT_LE(command_step, kMaxStep) << "the commanded pose jumped after the cut";
  EXPECT_NE(sensor_log.find("lockstep: waiting at sim time"), std::string::npos)
      << "the world did not say whom it waited for during the cut\n" << tails();
  EXPECT_NE(lines_with(sensor_log, "lockstep: waiting at sim time").find("arm"), std::string::npos)
      << "the world's wait does not name the arm\n" << lines_with(sensor_log, "lockstep: waiting");
  EXPECT_NE(arm_log.find("liveliness on arm/equilibrium_point lapsed"), std::string::npos)
      << "the arm driver did not report the planner's lapsed liveliness during the cut\n" << tails();

  ASSERT_TRUE(ended) << "the planner's launch did not end within 400 s of the recovery\n" << tails();
  EXPECT_EQ(planning_code, 0) << tails();
  EXPECT_TRUE(sensor_ended && arm_ended) << tails();
  EXPECT_EQ(sensor_code, 0) << tails();
  EXPECT_EQ(arm_code, 0) << tails();
  ASSERT_TRUE(have_final && final_event != nullptr) << "no final event; events: " << kinds << "\n" << tails();
  EXPECT_EQ(final_event->kind(), K::SUCCESS) << final_event->kind_name() << ": " << final_event->evidence();
  EXPECT_GE(angle, kSuccessOpen) << "SUCCESS said at " << final_t << " s with the door open " << angle << " rad";
  EXPECT_LE(fig.max_force, kForceLimit);
}

}  // namespace
