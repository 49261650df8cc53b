// Faults (issue 15): `kill -9` of one component in the middle of a task, through `ajar launch`
// of the emulated door opening (README "Faults"). The world is lever_pull.pbtxt with perception
// played by this test from the world's geometry (the Kinect off, no camera or perception: the
// opening alone, for time); every component but the world has
// `restart { mode: ON_FAILURE max_restarts: 2 backoff_seconds: 1 }`.
// The planner pulls (direction: pull; seed 001's push first would add 20 s of sim time). Each case
// waits until the planner's task/status says OPEN (the lever grasped and turned, the pull going on)
// and 0.1 s of sim time more, then SIGKILLs the component and asserts:
//   - hold: the planner's commanded pose (arm/equilibrium_point) stops changing within 50 ms of
//     sim time of the kill (it may go on to HOLD at the same point; a dead planner sends nothing);
//   - hold: the arm's equilibrium (arm/gripper_pose X_WG_eq) settles within 100 ms of sim time of
//     the kill (no step above 0.5 mm per 10 ms after that; HOLD's ramp of q_eq to the measured q);
// The kill's sim time is the stamp of the latest arm/gripper_pose (100 Hz) when the signal is sent:
// the world may take up to one more step of the dead component's input rate before it pauses, so
// the times measured from it are upper bounds (by at most 10 ms).
//   - no jump: after the kill, the largest step of the commanded pose (between EPs, 20 ms apart) and
//     of the measured TCP pose (arm/gripper_pose X_WG, 10 ms apart) is at most 5 mm;
//   - the launch restarted it (a new process of that component, a child of the launch) and the
//     world went on (sim time past the kill);
//   - the monitor's COMPONENT_LOST names it (its source holds "(<component>)");
//   - the end: the task FAILED (COMPONENT_LOST), the launch exits 3 (the planner's code for a failed
//     task), at most 45 N on ft/wrench_world.
// The test joins as the deployment's external "observer" (lockstep_observer.hpp). Domains 52-58
// (tests/support/domains.hpp); CTest label "e2e;faults", resource lock ajar_e2e.
#include <signal.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>

#include <gtest/gtest.h>

#include "../support/domains.hpp"
#include "../support/proc_children.hpp"
#include "../support/process.hpp"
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

constexpr double kHoldWithin = 0.05;     // [s] sim: the commanded pose stops changing this soon after the kill
// [s] sim: and the arm's equilibrium this soon: the hold then ramps q_eq to the measured q at the
// joint step limit (arm_controller.hpp), which takes 20-30 ms more.
constexpr double kSettleWithin = 0.1;
constexpr double kSettledStep = 0.0005;  // [m] per 10 ms sample: below this the equilibrium holds
constexpr double kMaxStep = 0.005;       // [m] per 10 ms sample: larger is a jump
constexpr double kForceLimit = 45.0;     // [N] seed 001

struct KillCase {
  std::string component;
  int domain;
  bool camera = false;  // the robot's own eyes (Kinect rendered, camera, perception) instead of the test's
};
void PrintTo(const KillCase& c, std::ostream* os) { *os << c.component; }

// lever_pull.pbtxt as the e2e test knows it (e2e_door_test.cpp): robot at (-0.8, -0.25), hinge left.
ajar::sim::DoorGeometry lever_pull_door() {
  ajar::sim::DoorGeometry g;
  g.robot_y = -0.25;
  g.hinge_right = false;
  return g;
}

std::string write_deployment(const KillCase& c) {
  const std::string src = source_dir();
  const auto door = lever_pull_door();
  const std::string path = testing::TempDir() + "ajar_fault_kill_" + c.component + ".pbtxt";
  const std::string restart = " restart { mode: ON_FAILURE max_restarts: 2 backoff_seconds: 1 }";
  std::ofstream f(path);
  f << "name: \"fault_kill_" << c.component << "\"\n"
    << "domain_id: " << c.domain << "\n"
    << "qos_file: \"" << src << "/deployments/qos/ajar_qos.xml\"\n"
    << "clock: CLOCK_SIM\n"
    << "components { name: \"sim\" kind: \"sim\" sim { world: \"" << src
    << "/hw_emulators/worlds/lever_pull.pbtxt\" lockstep: true seed: 1 overrides { "
    << (c.camera ? "kinect_downsample: 2" : "kinect_rate_hz: -1") << " } } }\n"
    << "components { name: \"arm\" kind: \"arm\"" << restart << " arm { robot: \"" << src
    << "/deployments/robots/iiwa14.pbtxt\" } }\n"
    << "components { name: \"tactile\" kind: \"tactile\" source: SOURCE_BUS" << restart << " tactile { } }\n"
    << "components { name: \"ft_sensor\" kind: \"ft_sensor\" source: SOURCE_BUS" << restart
    << " ft_sensor { tare_on_start: true } }\n"
    << "components { name: \"planner\" kind: \"planner\"" << restart << " planner { designated_point_W: ["
    << -door.robot_x - door.standoff << ", " << -door.robot_y << ", " << door.height
    << "] default_strategy: \"fused\" direction: \"pull\" exit_when_done: true perceive_timeout: 20 reach: 1.0 } }\n"
    << "components { name: \"monitor\" kind: \"monitor\"" << restart << " monitor { sensor_deadline: 2.0 } }\n"
    << "components { name: \"" << ajar::test::kObserverName << "\" kind: \"observer\" external: true }\n"
    << "until_exit_of: \"planner\"\n";
  if (c.camera) {
    f << "components { name: \"camera\" kind: \"camera\" source: SOURCE_BUS" << restart << " camera { robot: \"" << src
      << "/deployments/robots/iiwa14.pbtxt\" scan_height: 0.9 } }\n"
      << "components { name: \"perception\" kind: \"perception\"" << restart << " perception { strategy: \"geometric\" } }\n";
  }
  return path;
}

struct EqSample {
  double t;  // sim [s]
  geometry_msgs::msg::Pose X_WG_eq, X_WG;  // equilibrium and measured TCP pose
};

struct EpSample {
  double t;  // sim [s]
  bool hold;
  geometry_msgs::msg::Pose X_WG;
};

class FaultKillTest : public ::testing::TestWithParam<KillCase> {};

TEST_P(FaultKillTest, HoldsReportsRestartsAndEnds) {
  const KillCase c = GetParam();
  ajar::test::domain::Claim claim(c.domain);
  ASSERT_TRUE(claim.ok()) << claim.error();
  const std::string deployment = write_deployment(c);
  ajar::test::Observer observer(deployment, c.domain);

  // The arm's equilibrium, every sample (the observer is in the lockstep: none is missed).
  ajar::test::Box eq_box;
  std::vector<EqSample> eq;
  auto eq_reader = observer.context().make_reader<msg::GripperPosePubSubType>(
      "arm/gripper_pose", "state", [&](const msg::GripperPose& p) {
        eq_box.update([&] { eq.push_back({ajar::test::seconds(p.header().stamp()), p.X_WG_eq(), p.X_WG()}); });
      });
  // The planner's commands (50 Hz): what it asks of the arm.
  std::vector<EpSample> ep;
  auto ep_reader = observer.context().make_reader<msg::EquilibriumPointPubSubType>(
      "arm/equilibrium_point", "command", [&](const msg::EquilibriumPoint& p) {
        eq_box.update([&] {
          ep.push_back({ajar::test::seconds(p.header().stamp()), p.mode() == msg::EquilibriumPoint_Constants::HOLD, p.X_WG()});
        });
      });
  // Perception's answers from the world's geometry: to the goal, and while the planner perceives.
  std::shared_ptr<ajar::runtime::Writer<msg::DoorObservationPubSubType>> obs_writer;
  if (!c.camera) obs_writer = observer.context().make_writer<msg::DoorObservationPubSubType>("door/observation", "state");
  const auto door = lever_pull_door();
  auto last_answer = std::make_shared<double>(-1.0);
  observer.start(
      [&](const msg::TaskGoal& g) {
        if (!c.camera) obs_writer->publish(ajar::sim::observed_door(door, g.task_id(), "fault test (world geometry)"));
      },
      [&, last_answer](const msg::TaskStatus& s, double) {
        if (c.camera) return;
        const double sim_now = ajar::test::seconds(s.header().stamp());
        if (s.phase() != S::PERCEIVE || sim_now <= *last_answer + 0.1) return;
        *last_answer = sim_now;
        auto o = ajar::sim::observed_door(door, s.task_id(), "fault test (world geometry)");
        o.header().stamp(s.header().stamp());
        obs_writer->publish(o);
      });

  const auto t0 = std::chrono::steady_clock::now();
  ChildProcess launch({bin("ajar"), "launch", deployment, "--domain", std::to_string(c.domain)});
  ASSERT_TRUE(launch.started());
  auto latest_eq_t = [&] { return eq_box.read([&] { return eq.empty() ? -1.0 : eq.back().t; }); };

  // Mid-task: 0.1 s of sim time into the pull (OPEN: the lever grasped and turned).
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
  if (!opening || open_at < 0 || observer.wait([](const ajar::test::RunRecord& r) { return r.phases.back().value != S::OPEN; }, 0ms)) {
    launch.stop();
    std::string phases;
    for (const auto& p : observer.finish().phases) phases += " " + std::to_string(p.value) + "@" + std::to_string(p.t);
    FAIL() << "the task never reached OPEN (phases:" << phases << ")";
  }
  const pid_t victim = ajar::test::component_child(launch.pid(), c.component);
  ASSERT_GT(victim, 0) << "no child of the launch runs " << c.component;
  ASSERT_EQ(kill(victim, SIGKILL), 0);
  const auto killed_at = std::chrono::steady_clock::now();
  const double t_kill = latest_eq_t();
  const double open_s = std::chrono::duration<double>(killed_at - t0).count();

  // The restart: a new process of the component, child of the launch. Nothing on the bus says
  // so while the world waits, so /proc is looked at every 20 ms (as ChildProcess::wait_for_exit
  // looks at waitpid), up to 60 s.
  pid_t reborn = -1;
  const auto restart_deadline = killed_at + 60s;
  while (std::chrono::steady_clock::now() < restart_deadline) {
    if (eq_box.wait([&] {
          reborn = ajar::test::component_child(launch.pid(), c.component);
          return reborn > 0 && reborn != victim;
        }, 20ms)) {
      break;
    }
    reborn = -1;
  }
  ASSERT_GT(reborn, 0) << c.component << " was not restarted within 60 s";
  const double restart_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - killed_at).count();
  // The world goes on: an equilibrium sample after the kill's sim time.
  ASSERT_TRUE(eq_box.wait([&] { return !eq.empty() && eq.back().t > t_kill + 0.005; }, 120s))
      << "the world did not go on after " << c.component << " was restarted";
  const double resume_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - killed_at).count();

  int code = -1;
  const bool ended = launch.wait_for_exit(300s, code);
  if (!ended) launch.stop();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_TRUE(ended) << "the launch did not end within 300 s of the restart";
  const bool have_final = observer.wait_for_final(10s);
  const ajar::test::RunRecord fig = observer.finish();
  eq_reader.reset();
  ep_reader.reset();

  // Hold: the last step above kSettledStep after the kill, and the largest step after it.
  // The equilibrium may move in a hold (HOLD ramps it to where the arm is, at the joint step
  // limit), so a jump is judged on the measured pose: the arm itself.
  double settled_at = t_kill, eq_after = 0, arm_after = 0, arm_before = 0;
  eq_box.read([&] {
    for (size_t i = 1; i < eq.size(); ++i) {
      const double step = ajar::test::distance(eq[i].X_WG_eq, eq[i - 1].X_WG_eq);
      const double moved = ajar::test::distance(eq[i].X_WG, eq[i - 1].X_WG);
      if (eq[i].t <= t_kill) {
        arm_before = std::max(arm_before, moved);
        continue;
      }
      eq_after = std::max(eq_after, step);
      arm_after = std::max(arm_after, moved);
      if (step > kSettledStep) settled_at = eq[i].t;
    }
    return 0;
  });
  // The commanded pose: the last change (above 0.1 mm) after the kill, and the first HOLD.
  double command_moved = t_kill, first_hold = -1, command_after = 0, command_before = 0;
  eq_box.read([&] {
    for (size_t i = 1; i < ep.size(); ++i) {
      const double step = ajar::test::distance(ep[i].X_WG, ep[i - 1].X_WG);
      if (ep[i].t <= t_kill) {
        command_before = std::max(command_before, step);
        continue;
      }
      command_after = std::max(command_after, step);
      if (ep[i].hold && first_hold < 0) first_hold = ep[i].t;
      if (step > 1e-4) command_moved = ep[i].t;
    }
    return 0;
  });
  const msg::SemanticEvent* lost = nullptr;
  std::string kinds;
  for (const auto& e : fig.event_samples) {
    kinds += (kinds.empty() ? "" : ", ") + e.kind_name() + " from " + e.source();
    if (e.kind() == K::COMPONENT_LOST && lost == nullptr) lost = &e;
  }
  const double lost_after = lost ? ajar::test::seconds(lost->header().stamp()) - t_kill : -1;
  const int last_phase = fig.status_changes.empty() ? -1 : fig.status_changes.back().phase();
  std::printf("FAULT kill=%s open_at=%.3fs killed_at_sim=%.3fs killed_at_wall=%.1fs command_held_sim=+%.3fs "
              "first_hold_ep_sim=%+.3fs eq_settled_sim=+%.3fs largest_step_mm(command before/after=%.2f/%.2f "
              "arm before/after=%.2f/%.2f equilibrium after=%.2f) restarted_wall=%.2fs world_resumed_wall=%.2fs "
              "component_lost_sim=+%.3fs exit=%d last_phase=%d outcome=%s max_force=%.1fN wall=%.1fs events=[%s]\n",
              c.component.c_str(), open_at, t_kill, open_s, command_moved - t_kill,
              first_hold < 0 ? -1.0 : first_hold - t_kill, settled_at - t_kill, command_before * 1e3,
              command_after * 1e3, arm_before * 1e3, arm_after * 1e3, eq_after * 1e3, restart_s, resume_s,
              lost_after, code, last_phase, fig.outcome.c_str(), fig.max_force, wall, kinds.c_str());

  EXPECT_LE(command_moved - t_kill, kHoldWithin) << "the commanded pose still moved " << command_moved - t_kill
                                                 << " s (sim) after " << c.component << " was killed";
  EXPECT_LE(settled_at - t_kill, kSettleWithin) << "the arm's equilibrium still moved " << settled_at - t_kill
                                              << " s (sim) after " << c.component << " was killed";
  EXPECT_LE(arm_after, kMaxStep) << "the arm jumped after the kill";
  EXPECT_LE(command_after, kMaxStep) << "the commanded pose jumped after the kill";
  ASSERT_TRUE(have_final) << "no final event; events: " << kinds;
  ASSERT_NE(lost, nullptr) << "no COMPONENT_LOST; events: " << kinds;
  EXPECT_NE(lost->source().find("(" + c.component + ")"), std::string::npos)
      << "COMPONENT_LOST does not name " << c.component << ": " << lost->source();
  EXPECT_EQ(last_phase, S::FAILED) << "the task did not end FAILED";
  EXPECT_EQ(code, 3) << "the launch should end with the planner's code for a failed task";
  EXPECT_LE(fig.max_force, kForceLimit);
}

// CTest runs ft_sensor and planner (tests/integration/CMakeLists.txt); the others are for the
// README's table: `build/tests/fault_kill_test --gtest_filter='*/arm'` and so on.
INSTANTIATE_TEST_SUITE_P(Kill, FaultKillTest,
                         ::testing::Values(KillCase{"ft_sensor", ajar::test::domain::kFaultKillFirst},
                                           KillCase{"planner", ajar::test::domain::kFaultKillFirst + 1},
                                           KillCase{"tactile", ajar::test::domain::kFaultKillFirst + 2},
                                           KillCase{"monitor", ajar::test::domain::kFaultKillFirst + 3},
                                           KillCase{"arm", ajar::test::domain::kFaultKillFirst + 4},
                                           KillCase{"camera", ajar::test::domain::kFaultKillFirst + 5, true},
                                           KillCase{"perception", ajar::test::domain::kFaultKillFirst + 6, true}),
                         [](const auto& info) { return info.param.component; });

}  // namespace
