// The default door opened by deployments/multi_host.pbtxt across three machines (issue 15), made
// as network namespaces on this one (netns_hosts.sh: a veth link per host to a bridge in a
// namespace of its own): `ajar launch deployments/multi_host.pbtxt --host NAME` in each of
// sensor_pc (world, tactile, F/T, camera), arm_pc (arm) and planning_pc (perception, planner,
// monitor), the world's lockstep spanning them.
//   SimpleDiscovery                 Fast DDS simple discovery (multicast on the bridge)
//   DiscoveryServerWithoutMulticast the bridge forwards no multicast; every participant is a client
//                                   of the Discovery Server `ajar launch --host planning_pc` starts
// Namespaces share /dev/shm, so the deployment's participants run UDPv4 only with data sharing
// confined to each host (components/runtime/include/ajar/runtime/network.hpp); the test checks
// the samples went over the veth links (bytes counted on each host's eth0: the camera frames to
// perception, the 1 kHz arm loop between world and arm).
// This test joins as the deployment's external component "observer" from inside planning_pc (the
// process enters that namespace before making its participant) and asserts what the e2e tests
// assert: the monitor's SUCCESS, the door's true angle from sim/truth when it was said (at least
// 30 degrees), at most 45 N on ft/wrench_world. It needs root (CI and this machine have it):
// without namespaces it fails and says why. Domains kDistributedSimple, kDistributedServer.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "../support/child_process.hpp"
#include "../support/domains.hpp"
#include "../support/process.hpp"
#include "lockstep_observer.hpp"
#include "netns_hosts.hpp"

namespace {

using namespace std::chrono_literals;
using ajar::test::ChildProcess;
using ajar::test::NetnsHosts;
namespace K = ajar::msg::SemanticEvent_Constants;

constexpr double kForceLimit = 45.0;
constexpr double kSuccessOpen = 0.524;  // [rad] seed 001's 35 degrees less 5, as e2e_door_test
const std::vector<std::string> kHosts = {"sensor_pc", "arm_pc", "planning_pc"};  // as in multi_host.pbtxt
constexpr char kSubnet[] = "10.77.0";  // the hosts' addresses in multi_host.pbtxt: 10.77.0.1-3

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Case {
  std::string name;
  int domain;
  bool discovery_server;
};

void run_case(const Case& c) {
  ajar::test::domain::Claim claim(c.domain);
  ASSERT_TRUE(claim.ok()) << claim.error();
  // Each case its own namespaces (ajd_<case>_<host>), so the two may run at once.
  NetnsHosts net("ajd_" + c.name + "_", kSubnet, kHosts, /*multicast=*/!c.discovery_server);
  ASSERT_TRUE(net.ok()) << net.error() << "\nThis test needs root and network namespaces (see netns_hosts.sh check).";
  const std::string enter_error = net.enter("planning_pc");
  ASSERT_EQ(enter_error, "") << "the test cannot join host planning_pc";

  const std::string dir = testing::TempDir();
  const std::string deployment = dir + "ajar_distributed_" + c.name + ".pbtxt";
  ajar::test::write_runnable_deployment(
      ajar::test::source_dir() + "/deployments/multi_host.pbtxt", deployment, c.domain,
      [&](ajar::config::Deployment& d) {
        for (auto& comp : *d.mutable_components()) {
          if (comp.name() == ajar::test::kObserverName) comp.set_host("planning_pc");
          // The Kinect rendered at 320 x 240 (spread to 640 x 480), as the e2e tests and `ajar
          // eval` do: a quarter of the world's render, the same frame size on the wire.
          if (comp.has_sim()) comp.mutable_sim()->mutable_overrides()->set_kinect_downsample(2);
        }
        if (c.discovery_server) {
          d.mutable_discovery()->set_mode(ajar::config::Discovery::SERVER);
          d.mutable_discovery()->set_server_host("planning_pc");
        }
      });
  ajar::test::Observer observer(deployment, c.domain);
  observer.start();

  const auto t0 = std::chrono::steady_clock::now();
  std::vector<std::unique_ptr<ChildProcess>> launches;
  std::vector<std::string> logs;
  for (const auto& host : kHosts) {
    logs.push_back(dir + "ajar_distributed_" + c.name + "_" + host + ".log");
    launches.push_back(std::make_unique<ChildProcess>(net.exec_on(
        host, {ajar::test::bin("ajar"), "launch", deployment, "--host", host, "--domain", std::to_string(c.domain)},
        logs.back())));
    ASSERT_TRUE(launches.back()->started()) << "cannot start the launch on " << host;
  }
  // The planner (on planning_pc) ends the run: its launch exits with the planner's code, and the
  // other hosts' launches see its participant leave (until_exit_of, remote_end.hpp) and stop.
  int planning_code = -1;
  const bool ended = launches[2]->wait_for_exit(500s, planning_code);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const bool have_final = observer.wait_for_final(10s);
  const ajar::test::RunRecord fig = observer.finish();
  int sensor_code = -1, arm_code = -1;
  const bool sensor_ended = ended && launches[0]->wait_for_exit(60s, sensor_code);
  const bool arm_ended = ended && launches[1]->wait_for_exit(60s, arm_code);
  if (!sensor_ended) launches[0]->stop();
  if (!arm_ended) launches[1]->stop();
  if (!ended) launches[2]->stop();
  std::vector<NetnsHosts::LinkBytes> bytes;
  std::vector<uint64_t> multicast;
  for (const auto& host : kHosts) {
    bytes.push_back(net.link_bytes(host));
    multicast.push_back(net.multicast_received(host));
  }

  const auto* final_event = fig.final_event();
  const double final_t = final_event ? ajar::test::seconds(final_event->header().stamp()) : -1;
  const auto* truth = final_event ? fig.truth_at(final_t) : nullptr;
  const double angle = truth ? truth->door_angle() : -1;
  double max_open = 0;
  for (const auto& [t, s] : fig.truth) max_open = std::max(max_open, s.door_angle());
  std::printf("DISTRIBUTED %s exit=%d final=%s at %.3f s door_then=%.3f rad (%.1f deg) max_open=%.3f rad "
              "max_force=%.1f N wall=%.1f s eth0 MB rx/tx: sensor_pc %.1f/%.1f arm_pc %.1f/%.1f planning_pc %.1f/%.1f "
              "multicast packets in: %llu %llu %llu\n",
              c.name.c_str(), planning_code, final_event ? final_event->kind_name().c_str() : "none", final_t, angle,
              angle * 180 / M_PI, max_open, fig.max_force, wall, bytes[0].rx / 1e6, bytes[0].tx / 1e6,
              bytes[1].rx / 1e6, bytes[1].tx / 1e6, bytes[2].rx / 1e6, bytes[2].tx / 1e6,
              static_cast<unsigned long long>(multicast[0]), static_cast<unsigned long long>(multicast[1]),
              static_cast<unsigned long long>(multicast[2]));
  testing::Test::RecordProperty("wall_s", std::to_string(wall));
  std::vector<std::string> texts;
  for (size_t i = 0; i < kHosts.size(); ++i) texts.push_back(read_file(logs[i]));
  auto tails = [&] {
    std::string s;
    for (size_t i = 0; i < kHosts.size(); ++i) {
      const std::string& t = texts[i];
      s += "--- " + kHosts[i] + " (" + logs[i] + "), last lines:\n" + t.substr(t.size() > 3000 ? t.size() - 3000 : 0) + "\n";
    }
    return s;
  };

  ASSERT_TRUE(ended) << "the planner's launch did not end within 500 s\n" << tails();
  EXPECT_EQ(planning_code, 0) << "the planner's launch failed\n" << tails();
  EXPECT_TRUE(sensor_ended && arm_ended) << "the other hosts' launches did not end within 60 s of the planner's\n"
                                         << tails();
  EXPECT_EQ(sensor_code, 0) << "sensor_pc's launch did not stop cleanly\n" << tails();
  EXPECT_EQ(arm_code, 0) << "arm_pc's launch did not stop cleanly\n" << tails();
  for (size_t i = 0; i < 2; ++i) {
    EXPECT_NE(texts[i].find("[launch] planner on host planning_pc has ended (until_exit_of): stopping"), std::string::npos)
        << kHosts[i] << " did not end on the planner's end";
  }
  ASSERT_TRUE(have_final && final_event != nullptr) << "no final event on task/event\n" << tails();
  EXPECT_EQ(final_event->kind(), K::SUCCESS) << final_event->kind_name() << ": " << final_event->evidence();
  EXPECT_GE(angle, kSuccessOpen) << "SUCCESS said at " << final_t << " s with the door open " << angle << " rad (sim/truth)";
  EXPECT_LE(fig.max_force, kForceLimit) << "ft/wrench_world exceeded the force limit";
  EXPECT_LE(fig.status_max_force, kForceLimit) << "the planner saw more than the force limit";

  // Over the network, not shared memory: camera frames (1.5 MB each, 30 Hz of sim time) reach
  // perception on planning_pc, and the world and the arm exchange state and torques every 1 ms.
  EXPECT_GT(bytes[2].rx, 200e6) << "planning_pc received little over its link: did frames bypass the network?";
  EXPECT_GT(bytes[1].rx, 5e6) << "arm_pc received little over its link: did hw/arm/state bypass the network?";
  EXPECT_GT(bytes[1].tx, 5e6) << "arm_pc sent little over its link: did hw/arm/torque_cmd bypass the network?";
  // Every component configured for its host (network.hpp), as each logs at start.
  for (size_t i = 0; i < kHosts.size(); ++i) {
    EXPECT_NE(texts[i].find("on host '" + kHosts[i] + "': UDPv4 only"), std::string::npos) << kHosts[i] << "\n" << tails();
    if (c.discovery_server) {
      EXPECT_NE(texts[i].find("discovery server client of 10.77.0.3:11811"), std::string::npos) << kHosts[i];
    }
  }
  if (c.discovery_server) {
    EXPECT_NE(texts[2].find("[launch] started discovery_server"), std::string::npos) << "planning_pc started no server";
  }
  // Discovery used multicast where it may, and did without it where the bridge forwards none.
  for (size_t i = 0; i < kHosts.size(); ++i) {
    if (c.discovery_server) {
      EXPECT_LE(multicast[i], 50u) << kHosts[i] << " received multicast: the network was meant to have none";
    } else {
      EXPECT_GE(multicast[i], 100u) << kHosts[i] << " received almost no multicast: was simple discovery used?";
    }
  }
}

// The launch itself across two hosts, in seconds (label integration): the listener on b ends the
// run (until_exit_of), its launch exits 0, and a's launch ends by itself on the listener's
// departure (remote_end.hpp, stop_all); over a Discovery Server on b (no multicast on the
// bridge), the server relays it before it stops; over simple discovery, multicast carries it.
// Domains kDistributedTwoHosts, kDistributedTwoHostsSimple.
void run_two_hosts(const std::string& prefix, const std::string& subnet, int domain, bool discovery_server) {
  ajar::test::domain::Claim claim(domain);
  ASSERT_TRUE(claim.ok()) << claim.error();
  NetnsHosts net(prefix, subnet, {"a", "b"}, /*multicast=*/!discovery_server);
  ASSERT_TRUE(net.ok()) << net.error() << "\nThis test needs root and network namespaces (see netns_hosts.sh check).";
  const std::string dir = testing::TempDir();
  const std::string deployment = dir + prefix + "deployment.pbtxt";
  std::ofstream(deployment) << "name: \"two_hosts\"\ndomain_id: " << domain << "\n"
                            << "qos_file: \"" << ajar::test::source_dir() << "/deployments/qos/ajar_qos.xml\"\n"
                            << "hosts { name: \"a\" address: \"" << subnet << ".1\" }\n"
                            << "hosts { name: \"b\" address: \"" << subnet << ".2\" }\n"
                            << (discovery_server ? "discovery { mode: SERVER server_host: \"b\" }\n" : "")
                            << "components { name: \"talker\" kind: \"talker\" host: \"a\" demo { rate_hz: 50 count: 0 } }\n"
                            << "components { name: \"listener\" kind: \"listener\" host: \"b\" demo { count: 50 } }\n"
                            << "until_exit_of: \"listener\"\n";
  const std::string log_a = dir + prefix + "a.log", log_b = dir + prefix + "b.log";
  ChildProcess a(net.exec_on("a", {ajar::test::bin("ajar"), "launch", deployment, "--host", "a"}, log_a));
  ChildProcess b(net.exec_on("b", {ajar::test::bin("ajar"), "launch", deployment, "--host", "b"}, log_b));
  ASSERT_TRUE(a.started() && b.started());
  int code_a = -1, code_b = -1;
  const bool b_ended = b.wait_for_exit(60s, code_b);
  const bool a_ended = b_ended && a.wait_for_exit(30s, code_a);
  if (!a_ended) a.stop();
  if (!b_ended) b.stop();
  const std::string text_a = read_file(log_a), text_b = read_file(log_b);
  ASSERT_TRUE(b_ended) << "b's launch (the listener) did not end within 60 s\n" << text_b << "\n--- a:\n" << text_a;
  EXPECT_EQ(code_b, 0) << text_b;
  EXPECT_NE(text_b.find("received all 50 samples"), std::string::npos) << text_b;
  if (discovery_server) {
    EXPECT_NE(text_b.find("[launch] started discovery_server"), std::string::npos) << text_b;
  } else {
    EXPECT_EQ(text_b.find("discovery_server"), std::string::npos) << "simple discovery was asked for\n" << text_b;
    EXPECT_GE(net.multicast_received("b"), 1u) << "b received almost no multicast: was simple discovery used?";
  }
  ASSERT_TRUE(a_ended) << "a's launch did not end within 30 s of the listener's\n" << text_a;
  EXPECT_EQ(code_a, 0) << text_a;
  EXPECT_NE(text_a.find("[launch] listener on host b has ended (until_exit_of): stopping"), std::string::npos) << text_a;
}

TEST(Distributed, TwoHostsOverADiscoveryServerEndTogether) {
  run_two_hosts("ajd_two_", "10.78.0", ajar::test::domain::kDistributedTwoHosts, /*discovery_server=*/true);
}

TEST(Distributed, TwoHostsOverSimpleDiscoveryEndTogether) {
  run_two_hosts("ajd_tws_", "10.79.0", ajar::test::domain::kDistributedTwoHostsSimple, /*discovery_server=*/false);
}

TEST(Distributed, SimpleDiscovery) { run_case({"simple", ajar::test::domain::kDistributedSimple, false}); }

TEST(Distributed, DiscoveryServerWithoutMulticast) {
  run_case({"server", ajar::test::domain::kDistributedServer, true});
}

}  // namespace
