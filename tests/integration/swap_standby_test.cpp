// Swapping components and standby drivers (issue 15, README "Swapping components and standby
// drivers"), through `ajar launch` of the emulated door opening in lockstep (lever_pull.pbtxt,
// the planner pulling, as tests/integration/fault_kill_test.cpp runs it). Two door openings:
//
// Standby.TheFtSensorKilledMidPullItsStandbyTakesOverAndTheDoorOpens: `ft_sensor`
//   (ownership_strength 10) and `ft_sensor_standby` (5, standby_for: "ft_sensor") both run on
//   hw/ft/raw; perception is played by this test from the world's geometry, the Kinect off. 0.1 s
//   of sim time into the pull (OPEN) the test SIGKILLs ft_sensor. Asserted: the takeover, from the
//   last ft/wrench_world sample of the primary to the first of the standby that reach this
//   test's reader (EXCLUSIVE ownership, as the planner's and the monitor's), is at most 100 ms of
//   sim time and at most 100 ms of wall time; the standby announced TAKEOVER on launch/events; the
//   task goes on to SUCCESS with no COMPONENT_LOST, the launch exits 0, the door at least 30
//   degrees open in sim/truth when SUCCESS is said, at most 45 N.
// Swap.PerceptionSwappedMidTaskTheDoorStillOpens: the Kinect rendered (320 x 240), camera and
//   `perception` (geometric); the spare `perception_colour` (strategy colour, spare: true). 1 s of
//   sim time into GRASP (the handle found, the gripper on its way), the test runs
//   `ajar swap perception --with perception_colour`; asserted: the swap answered 0, a process
//   of perception_colour runs and none of perception, the world went on (sim time past the swap),
//   no COMPONENT_LOST, SUCCESS, the door at least 30 degrees, at most 45 N, the launch exits 0.
// Each test joins as the deployment's external "observer" (lockstep_observer.hpp). Domains 220 and
// 221 (claimed with tests/support/domains.hpp's lock files); CTest labels "e2e;swap", resource
// lock ajar_e2e (one door opening of 40-90 s of wall each).
#include <signal.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>

#include <gtest/gtest.h>

#include "../support/domains.hpp"
#include "../support/proc_children.hpp"
#include "../support/process.hpp"
#include "ajar/LaunchEventPubSubTypes.h"
#include "ajar/sim/observed_door.hpp"
#include "lockstep_observer.hpp"

namespace {

using namespace std::chrono_literals;
using ajar::test::bin;
using ajar::test::ChildProcess;
using ajar::test::source_dir;
namespace msg = ajar::msg;
namespace K = ajar::msg::SemanticEvent_Constants;
namespace S = ajar::msg::TaskStatus_Constants;
namespace L = ajar::msg::LaunchEvent_Constants;

constexpr int kStandbyDomain = ajar::test::domain::kSwapStandby;
constexpr int kSwapDomain = ajar::test::domain::kSwapPerception;
constexpr double kTakeoverWithin = 0.1;  // [s] sim and wall: the 100 ms
constexpr double kForceLimit = 45.0;     // [N] seed 001
constexpr double kMinOpen = 30.0 * M_PI / 180.0;  // [rad] in sim/truth when SUCCESS is said

ajar::sim::DoorGeometry lever_pull_door() {
  ajar::sim::DoorGeometry g;
  g.robot_y = -0.25;
  g.hinge_right = false;
  return g;
}

// lever_pull.pbtxt, the planner pulling; `camera`: the Kinect rendered at 320 x 240, camera and
// geometric perception, with the spare colour perception; else perception from the test.
std::string write_deployment(const std::string& name, int domain, bool camera, bool standby) {
  const std::string src = source_dir();
  const auto door = lever_pull_door();
  const std::string path = testing::TempDir() + "ajar_" + name + ".pbtxt";
  std::ofstream f(path);
  f << "name: \"" << name << "\"\n"
    << "domain_id: " << domain << "\n"
    << "qos_file: \"" << src << "/deployments/qos/ajar_qos.xml\"\n"
    << "clock: CLOCK_SIM\n"
    << "components { name: \"sim\" kind: \"sim\" sim { world: \"" << src
    << "/hw_emulators/worlds/lever_pull.pbtxt\" lockstep: true seed: 1 overrides { "
    << (camera ? "kinect_downsample: 2" : "kinect_rate_hz: -1") << " } } }\n"
    << "components { name: \"arm\" kind: \"arm\" arm { robot: \"" << src << "/deployments/robots/iiwa14.pbtxt\" } }\n"
    << "components { name: \"tactile\" kind: \"tactile\" source: SOURCE_BUS tactile { } }\n"
    << "components { name: \"ft_sensor\" kind: \"ft_sensor\" source: SOURCE_BUS ownership_strength: 10"
    << " ft_sensor { tare_on_start: true } }\n";
  if (standby) {
    f << "components { name: \"ft_sensor_standby\" kind: \"ft_sensor\" source: SOURCE_BUS ownership_strength: 5"
      << " standby_for: \"ft_sensor\" ft_sensor { tare_on_start: true } }\n";
  }
  f << "components { name: \"planner\" kind: \"planner\" planner { designated_point_W: [" << -door.robot_x - door.standoff
    << ", " << -door.robot_y << ", " << door.height
    << "] default_strategy: \"fused\" direction: \"pull\" exit_when_done: true perceive_timeout: 20 reach: 1.0 } }\n"
    << "components { name: \"monitor\" kind: \"monitor\" monitor { sensor_deadline: 2.0 } }\n"
    << "components { name: \"" << ajar::test::kObserverName << "\" kind: \"observer\" external: true }\n"
    << "until_exit_of: \"planner\"\n";
  if (camera) {
    f << "components { name: \"camera\" kind: \"camera\" source: SOURCE_BUS camera { robot: \"" << src
      << "/deployments/robots/iiwa14.pbtxt\" scan_height: 0.9 } }\n"
      << "components { name: \"perception\" kind: \"perception\" perception { strategy: \"geometric\" } }\n"
      << "components { name: \"perception_colour\" kind: \"perception\" spare: true perception { strategy: \"colour\" } }\n";
  }
  return path;
}

// The outcome every case asserts: SUCCESS, said with the door open in sim/truth, no COMPONENT_LOST.
void expect_the_door_opened(const ajar::test::RunRecord& fig, int code) {
  std::string kinds;
  for (const auto& e : fig.event_samples) {
    kinds += (kinds.empty() ? "" : ", ") + e.kind_name() + " from " + e.source();
    EXPECT_NE(e.kind(), K::COMPONENT_LOST) << "an announced change was taken for a loss: " << e.source();
  }
  const msg::SemanticEvent* final_event = fig.final_event();
  ASSERT_NE(final_event, nullptr) << "no final event; events: " << kinds;
  EXPECT_EQ(final_event->kind(), K::SUCCESS) << "events: " << kinds;
  const double said_at = ajar::test::seconds(final_event->header().stamp());
  double open_then = 0;
  for (const auto& [t, truth] : fig.truth) {
    if (t <= said_at) open_then = truth.door_angle();
  }
  std::printf("SWAP outcome=%s said_at=%.3fs door_then=%.3frad max_force=%.1fN exit=%d events=[%s]\n", fig.outcome.c_str(),
              said_at, open_then, fig.max_force, code, kinds.c_str());
  EXPECT_GE(open_then, kMinOpen) << "SUCCESS said with the door at " << open_then << " rad in sim/truth";
  EXPECT_LE(fig.max_force, kForceLimit);
  EXPECT_EQ(code, 0) << "the launch should end with the planner's code for a task done";
}

// Waits until the planner has entered `phase` and `after` s of sim time more have passed (or the
// task ended); `at`: when it entered it, -1 if it never did.
bool wait_for_phase(ajar::test::Observer& observer, int phase, double after, double& at) {
  return observer.wait(
      [&](const ajar::test::RunRecord& r) {
        for (const auto& p : r.phases) {
          if (p.value == phase && at < 0) at = p.t;
        }
        if (!r.phases.empty() && (r.phases.back().value == S::DONE || r.phases.back().value == S::FAILED)) return true;
        return at >= 0 && r.sim_now >= at + after;
      },
      400s);
}

TEST(Standby, TheFtSensorKilledMidPullItsStandbyTakesOverAndTheDoorOpens) {
  ajar::test::domain::Claim claim(kStandbyDomain);
  ASSERT_TRUE(claim.ok()) << claim.error();
  const std::string deployment = write_deployment("standby_ft_sensor", kStandbyDomain, false, true);
  ajar::test::Observer observer(deployment, kStandbyDomain);

  // Every ft/wrench_world sample this reader takes (EXCLUSIVE ownership: the owner's only), with
  // its stamp (sim), the wall time it arrived and which writer's it was: the runtime's reader
  // counts, per matched writer, the last sequence number taken, after the callback, so the writer
  // of sample i is the one whose count moved when sample i + 1 arrives.
  struct Sample {
    double t_sim;
    std::chrono::steady_clock::time_point wall;
    std::map<ajar::runtime::Guid, uint64_t> taken_before;
  };
  ajar::test::Box box;
  std::vector<Sample> wrenches;
  std::shared_ptr<ajar::runtime::ReaderBase> wrench_reader;
  wrench_reader = observer.context().make_reader<geometry_msgs::msg::WrenchStampedPubSubType>(
      "ft/wrench_world", "sensor_1khz_owned", [&](const geometry_msgs::msg::WrenchStamped& w) {
        Sample s{ajar::test::seconds(w.header().stamp()), std::chrono::steady_clock::now(), {}};
        for (const auto& [guid, taken] : wrench_reader->progress().matched_writers) s.taken_before[guid] = taken;
        box.update([&] { wrenches.push_back(std::move(s)); });
      });
  std::vector<msg::LaunchEvent> launch_events;
  auto events_reader = observer.context().make_reader<msg::LaunchEventPubSubType>(
      "launch/events", "event", [&](const msg::LaunchEvent& e) { box.update([&] { launch_events.push_back(e); }); });
  events_reader->set_lockstep_exempt();

  auto obs_writer = observer.context().make_writer<msg::DoorObservationPubSubType>("door/observation", "state");
  const auto door = lever_pull_door();
  auto last_answer = std::make_shared<double>(-1.0);
  observer.start([&](const msg::TaskGoal& g) { obs_writer->publish(ajar::sim::observed_door(door, g.task_id(), "standby test (world geometry)")); },
                 [&, last_answer](const msg::TaskStatus& s, double) {
                   const double sim_now = ajar::test::seconds(s.header().stamp());
                   if (s.phase() != S::PERCEIVE || sim_now <= *last_answer + 0.1) return;
                   *last_answer = sim_now;
                   auto o = ajar::sim::observed_door(door, s.task_id(), "standby test (world geometry)");
                   o.header().stamp(s.header().stamp());
                   obs_writer->publish(o);
                 });

  const auto t0 = std::chrono::steady_clock::now();
  ChildProcess launch({bin("ajar"), "launch", deployment, "--domain", std::to_string(kStandbyDomain)});
  ASSERT_TRUE(launch.started());
  double open_at = -1;
  ASSERT_TRUE(wait_for_phase(observer, S::OPEN, 0.1, open_at) && open_at >= 0) << "the task never reached OPEN";
  const pid_t primary = ajar::test::component_child(launch.pid(), "ft_sensor");
  ASSERT_GT(primary, 0) << "no child of the launch runs ft_sensor";
  ASSERT_GT(ajar::test::component_child(launch.pid(), "ft_sensor_standby"), 0) << "no child runs ft_sensor_standby";
  const size_t before_kill = box.read([&] { return wrenches.size(); });
  ASSERT_EQ(kill(primary, SIGKILL), 0);
  const auto killed_at = std::chrono::steady_clock::now();

  int code = -1;
  const bool ended = launch.wait_for_exit(300s, code);
  if (!ended) launch.stop();
  ASSERT_TRUE(ended) << "the launch did not end within 300 s of the kill";
  const bool have_final = observer.wait_for_final(10s);
  const ajar::test::RunRecord fig = observer.finish();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  // Who wrote each sample, then the primary's last and the standby's first after the kill.
  const auto samples = box.read([&] { return wrenches; });
  ASSERT_GT(samples.size(), before_kill + 2) << "no ft/wrench_world after the kill";
  std::vector<ajar::runtime::Guid> writer(samples.size());
  for (size_t i = 0; i + 1 < samples.size(); ++i) {
    for (const auto& [guid, taken] : samples[i + 1].taken_before) {
      const auto was = samples[i].taken_before.find(guid);
      if (was == samples[i].taken_before.end() || was->second != taken) writer[i] = guid;
    }
  }
  // The primary: the writer of most samples before the kill.
  std::map<ajar::runtime::Guid, size_t> before_counts;
  for (size_t i = 0; i < before_kill && i < writer.size(); ++i) ++before_counts[writer[i]];
  ajar::runtime::Guid primary_writer{};
  size_t most = 0;
  for (const auto& [g, n] : before_counts) {
    if (g != ajar::runtime::Guid{} && n > most) {
      most = n;
      primary_writer = g;
    }
  }
  long last_primary = -1, first_standby = -1;
  for (size_t i = 0; i + 1 < samples.size(); ++i) {
    if (writer[i] == primary_writer) last_primary = static_cast<long>(i);
  }
  for (size_t i = static_cast<size_t>(std::max(last_primary, 0L)); i + 1 < samples.size(); ++i) {
    if (writer[i] != primary_writer && writer[i] != ajar::runtime::Guid{}) {
      first_standby = static_cast<long>(i);
      break;
    }
  }
  ASSERT_GE(last_primary, 0);
  ASSERT_GE(first_standby, 0) << "no sample of another writer than the primary reached the reader after the kill";
  const auto& lp = samples[static_cast<size_t>(last_primary)];
  const auto& fs = samples[static_cast<size_t>(first_standby)];
  const double takeover_sim = fs.t_sim - lp.t_sim;
  const double takeover_wall = std::chrono::duration<double>(fs.wall - lp.wall).count();
  const double kill_to_standby_wall = std::chrono::duration<double>(fs.wall - killed_at).count();
  bool announced = false;
  for (const auto& e : box.read([&] { return launch_events; })) {
    announced |= e.kind() == L::TAKEOVER && e.name() == "ft_sensor_standby" && e.other() == "ft_sensor";
  }
  std::printf("STANDBY open_at=%.3fs primary_last=%.3fs standby_first=%.3fs takeover_sim=%.1fms takeover_wall=%.1fms "
              "kill_to_standby_wall=%.1fms wall=%.1fs\n",
              open_at, lp.t_sim, fs.t_sim, takeover_sim * 1e3, takeover_wall * 1e3, kill_to_standby_wall * 1e3, wall);
  EXPECT_TRUE(announced) << "no TAKEOVER of ft_sensor_standby from ft_sensor on launch/events";
  EXPECT_LE(takeover_sim, kTakeoverWithin) << "sim time from the primary's last sample to the standby's first";
  EXPECT_LE(takeover_wall, kTakeoverWithin) << "wall time from the primary's last sample to the standby's first";
  ASSERT_TRUE(have_final);
  expect_the_door_opened(fig, code);
}

TEST(Swap, PerceptionSwappedMidTaskTheDoorStillOpens) {
  ajar::test::domain::Claim claim(kSwapDomain);
  ASSERT_TRUE(claim.ok()) << claim.error();
  const std::string deployment = write_deployment("swap_perception", kSwapDomain, true, false);
  ajar::test::Observer observer(deployment, kSwapDomain);
  observer.start([](const msg::TaskGoal&) {}, [](const msg::TaskStatus&, double) {});
  const auto t0 = std::chrono::steady_clock::now();
  ChildProcess launch({bin("ajar"), "launch", deployment, "--domain", std::to_string(kSwapDomain)});
  ASSERT_TRUE(launch.started());
  // Mid-task: 1 s of sim time into GRASP (the handle found, the gripper on its way to it), so the
  // new strategy is the one that sees the pull (its reference scan, the leaf angle).
  double grasp_at = -1;
  ASSERT_TRUE(wait_for_phase(observer, S::GRASP, 1.0, grasp_at) && grasp_at >= 0 &&
              observer.wait([](const ajar::test::RunRecord& r) { return r.phases.back().value == S::GRASP; }, 0ms))
      << "the planner never reached GRASP, or left it within 1 s";
  const pid_t old_perception = ajar::test::component_child(launch.pid(), "perception");
  ASSERT_GT(old_perception, 0);
  double swapped_at_sim = -1;
  observer.wait([&](const ajar::test::RunRecord& r) { swapped_at_sim = r.sim_now; return true; }, 0ms);
  ChildProcess swap({bin("ajar"), "swap", "perception", "--with", "perception_colour", "--deployment", deployment, "--domain",
                     std::to_string(kSwapDomain)});
  ASSERT_TRUE(swap.started());
  int swap_code = -1;
  ASSERT_TRUE(swap.wait_for_exit(60s, swap_code)) << "ajar swap did not end within 60 s";
  EXPECT_EQ(swap_code, 0) << "ajar swap failed";
  // The new one runs, the old one is gone, and the world goes on past the swap.
  pid_t fresh = -1;
  EXPECT_TRUE(observer.wait([&](const ajar::test::RunRecord& r) {
    fresh = ajar::test::component_child(launch.pid(), "perception_colour");
    return fresh > 0 && r.sim_now > swapped_at_sim + 0.5;
  }, 120s)) << "perception_colour not running, or the world did not go on 0.5 s of sim time past the swap";
  EXPECT_LE(ajar::test::component_child(launch.pid(), "perception"), 0) << "the swapped-out perception still runs";

  int code = -1;
  const bool ended = launch.wait_for_exit(400s, code);
  if (!ended) launch.stop();
  ASSERT_TRUE(ended) << "the launch did not end within 400 s of the swap";
  ASSERT_TRUE(observer.wait_for_final(10s));
  const ajar::test::RunRecord fig = observer.finish();
  std::printf("SWAP swapped_at_sim=%.3fs (GRASP at %.3fs) wall=%.1fs\n", swapped_at_sim, grasp_at,
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  expect_the_door_opened(fig, code);
}

}  // namespace
