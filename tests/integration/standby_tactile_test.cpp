// A hot standby of the tactile driver (issue 15, README "Swapping components and standby
// drivers"): the F/T driver's standby (swap_standby_test.cpp) for the tactile driver, whose
// outputs share the profile "sensor" with other topics and so take ownership from the deployment:
// tactile/frame and tactile/features are bound to "sensor_owned" (ajar_qos.xml: sensor with
// EXCLUSIVE ownership) on `tactile` (ownership_strength 10), on `tactile_standby` (5,
// standby_for: "tactile") and on every reader of them (planner, monitor, this test).
// lever_pull.pbtxt in lockstep, the planner pulling, perception played by this test from the
// world's geometry, the Kinect off. 0.1 s of sim time into the pull (OPEN) the test SIGKILLs
// `tactile`. Asserted: the standby announced TAKEOVER on launch/events; tactile/features goes on
// at this test's exclusive reader with no gap of more than 100 ms of sim time (the issue's
// takeover) and samples of another writer than the primary's; no COMPONENT_LOST; SUCCESS with the
// door at least 30 degrees open in sim/truth when it is said, at most 45 N, the launch exits 0.
// Joins as the deployment's external "observer". Domain kStandbyTactile; CTest labels "e2e;swap",
// resource lock ajar_e2e.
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
#include "ajar/TactileFeaturesPubSubTypes.h"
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

constexpr double kTakeoverWithin = 0.1;           // [s] sim: the 100 ms
constexpr double kForceLimit = 45.0;              // [N] seed 001
constexpr double kMinOpen = 30.0 * M_PI / 180.0;  // [rad] in sim/truth when SUCCESS is said

ajar::sim::DoorGeometry lever_pull_door() {
  ajar::sim::DoorGeometry g;
  g.robot_y = -0.25;
  g.hinge_right = false;
  return g;
}

// The bindings that give the tactile outputs EXCLUSIVE ownership, for writers and readers alike.
const std::string kOwnedFeatures = " topics { name: \"tactile/features\" qos_profile: \"sensor_owned\" }";
const std::string kOwnedTactile = kOwnedFeatures + " topics { name: \"tactile/frame\" qos_profile: \"sensor_owned\" }";

std::string write_deployment(int domain) {
  const std::string src = source_dir();
  const auto door = lever_pull_door();
  const std::string path = testing::TempDir() + "ajar_standby_tactile.pbtxt";
  std::ofstream f(path);
  f << "name: \"standby_tactile\"\n"
    << "domain_id: " << domain << "\n"
    << "qos_file: \"" << src << "/deployments/qos/ajar_qos.xml\"\n"
    << "clock: CLOCK_SIM\n"
    << "components { name: \"sim\" kind: \"sim\" sim { world: \"" << src
    << "/hw_emulators/worlds/lever_pull.pbtxt\" lockstep: true seed: 1 overrides { kinect_rate_hz: -1 } } }\n"
    << "components { name: \"arm\" kind: \"arm\" arm { robot: \"" << src << "/deployments/robots/iiwa14.pbtxt\" } }\n"
    << "components { name: \"tactile\" kind: \"tactile\" source: SOURCE_BUS ownership_strength: 10" << kOwnedTactile
    << " tactile { } }\n"
    << "components { name: \"tactile_standby\" kind: \"tactile\" source: SOURCE_BUS ownership_strength: 5"
    << " standby_for: \"tactile\"" << kOwnedTactile << " tactile { } }\n"
    << "components { name: \"ft_sensor\" kind: \"ft_sensor\" source: SOURCE_BUS ft_sensor { tare_on_start: true } }\n"
    << "components { name: \"planner\" kind: \"planner\"" << kOwnedFeatures << " planner { designated_point_W: ["
    << -door.robot_x - door.standoff << ", " << -door.robot_y << ", " << door.height
    << "] default_strategy: \"fused\" direction: \"pull\" exit_when_done: true perceive_timeout: 20 reach: 1.0 } }\n"
    << "components { name: \"monitor\" kind: \"monitor\"" << kOwnedFeatures << " monitor { sensor_deadline: 2.0 } }\n"
    << "components { name: \"" << ajar::test::kObserverName << "\" kind: \"observer\" external: true }\n"
    << "until_exit_of: \"planner\"\n";
  return path;
}

TEST(Standby, TheTactileDriverKilledMidPullItsStandbyTakesOverAndTheDoorOpens) {
  const int domain = ajar::test::domain::kStandbyTactile;
  ajar::test::domain::Claim claim(domain);
  ASSERT_TRUE(claim.ok()) << claim.error();
  const std::string deployment = write_deployment(domain);
  ajar::test::Observer observer(deployment, domain);

  // Every tactile/features sample this exclusive reader takes: its stamp and, from the reader's
  // per-writer counts (moved after the callback), which writer the previous sample was from.
  struct Sample {
    double t_sim;
    std::map<ajar::runtime::Guid, uint64_t> taken_before;
  };
  ajar::test::Box box;
  std::vector<Sample> features;
  std::shared_ptr<ajar::runtime::ReaderBase> reader;
  reader = observer.context().make_reader<msg::TactileFeaturesPubSubType>(
      "tactile/features", "sensor_owned", [&](const msg::TactileFeatures& f) {
        Sample s{ajar::test::seconds(f.header().stamp()), {}};
        for (const auto& [guid, taken] : reader->progress().matched_writers) s.taken_before[guid] = taken;
        box.update([&] { features.push_back(std::move(s)); });
      });
  std::vector<msg::LaunchEvent> launch_events;
  auto events_reader = observer.context().make_reader<msg::LaunchEventPubSubType>(
      "launch/events", "event", [&](const msg::LaunchEvent& e) { box.update([&] { launch_events.push_back(e); }); });
  events_reader->set_lockstep_exempt();

  auto obs_writer = observer.context().make_writer<msg::DoorObservationPubSubType>("door/observation", "state");
  const auto door = lever_pull_door();
  auto last_answer = std::make_shared<double>(-1.0);
  observer.start([&](const msg::TaskGoal& g) { obs_writer->publish(ajar::sim::observed_door(door, g.task_id(), "tactile standby test")); },
                 [&, last_answer](const msg::TaskStatus& s, double) {
                   const double sim_now = ajar::test::seconds(s.header().stamp());
                   if (s.phase() != S::PERCEIVE || sim_now <= *last_answer + 0.1) return;
                   *last_answer = sim_now;
                   auto o = ajar::sim::observed_door(door, s.task_id(), "tactile standby test");
                   o.header().stamp(s.header().stamp());
                   obs_writer->publish(o);
                 });

  const auto t0 = std::chrono::steady_clock::now();
  ChildProcess launch({bin("ajar"), "launch", deployment, "--domain", std::to_string(domain)});
  ASSERT_TRUE(launch.started());
  double open_at = -1;
  const bool opening = observer.wait(
      [&](const ajar::test::RunRecord& r) {
        for (const auto& p : r.phases) {
          if (p.value == S::OPEN && open_at < 0) open_at = p.t;
        }
        if (!r.phases.empty() && (r.phases.back().value == S::DONE || r.phases.back().value == S::FAILED)) return true;
        return open_at >= 0 && r.sim_now >= open_at + 0.1;
      },
      400s);
  ASSERT_TRUE(opening && open_at >= 0) << "the task never reached OPEN";
  const pid_t primary = ajar::test::component_child(launch.pid(), "tactile");
  ASSERT_GT(primary, 0) << "no child of the launch runs tactile";
  ASSERT_GT(ajar::test::component_child(launch.pid(), "tactile_standby"), 0) << "no child runs tactile_standby";
  const size_t before_kill = box.read([&] { return features.size(); });
  ASSERT_EQ(kill(primary, SIGKILL), 0);

  int code = -1;
  const bool ended = launch.wait_for_exit(300s, code);
  if (!ended) launch.stop();
  ASSERT_TRUE(ended) << "the launch did not end within 300 s of the kill";
  const bool have_final = observer.wait_for_final(10s);
  const ajar::test::RunRecord fig = observer.finish();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  reader.reset();

  const auto samples = box.read([&] { return features; });
  ASSERT_GT(samples.size(), before_kill + 10) << "tactile/features stopped after the kill";
  // The writer of sample i: the one whose count moved by sample i + 1.
  std::vector<ajar::runtime::Guid> writer(samples.size());
  for (size_t i = 0; i + 1 < samples.size(); ++i) {
    for (const auto& [guid, taken] : samples[i + 1].taken_before) {
      const auto was = samples[i].taken_before.find(guid);
      if (was == samples[i].taken_before.end() || was->second != taken) writer[i] = guid;
    }
  }
  const ajar::runtime::Guid primary_writer = before_kill >= 2 ? writer[before_kill - 2] : ajar::runtime::Guid{};
  double largest_gap = 0;
  size_t by_others = 0;
  for (size_t i = std::max<size_t>(before_kill, 1); i < samples.size(); ++i) {
    largest_gap = std::max(largest_gap, samples[i].t_sim - samples[i - 1].t_sim);
    if (i + 1 < samples.size() && writer[i] != primary_writer && writer[i] != ajar::runtime::Guid{}) ++by_others;
  }
  bool announced = false;
  for (const auto& e : box.read([&] { return launch_events; })) {
    announced |= e.kind() == L::TAKEOVER && e.name() == "tactile_standby" && e.other() == "tactile";
  }
  std::string kinds;
  for (const auto& e : fig.event_samples) {
    kinds += (kinds.empty() ? "" : ", ") + e.kind_name() + " from " + e.source();
    EXPECT_NE(e.kind(), K::COMPONENT_LOST) << "the announced takeover was taken for a loss: " << e.source();
  }
  const msg::SemanticEvent* final_event = fig.final_event();
  const double said_at = final_event ? ajar::test::seconds(final_event->header().stamp()) : -1;
  double open_then = 0;
  for (const auto& [t, truth] : fig.truth) {
    if (t <= said_at) open_then = truth.door_angle();
  }
  std::printf("STANDBY tactile open_at=%.3fs killed_after_sample=%.3fs largest_gap_after_kill=%.1fms "
              "samples_after_kill=%zu of_another_writer=%zu outcome=%s said_at=%.3fs door_then=%.3frad "
              "max_force=%.1fN exit=%d wall=%.1fs events=[%s]\n",
              open_at, before_kill > 0 ? samples[before_kill - 1].t_sim : -1.0, largest_gap * 1e3,
              samples.size() - before_kill, by_others, fig.outcome.c_str(), said_at, open_then, fig.max_force, code,
              wall, kinds.c_str());
  EXPECT_TRUE(announced) << "no TAKEOVER of tactile_standby from tactile on launch/events";
  EXPECT_LE(largest_gap, kTakeoverWithin) << "tactile/features paused longer than the takeover may (sim)";
  EXPECT_GT(by_others, 10u) << "the samples after the kill are not the standby's";
  ASSERT_TRUE(have_final && final_event != nullptr) << "no final event; events: " << kinds;
  EXPECT_EQ(final_event->kind(), K::SUCCESS) << "events: " << kinds;
  EXPECT_GE(open_then, kMinOpen);
  EXPECT_LE(fig.max_force, kForceLimit);
  EXPECT_EQ(code, 0);
}

}  // namespace
