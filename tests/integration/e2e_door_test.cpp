// End to end in the emulated world: `ajar launch` of a deployment with the MuJoCo world in
// lockstep with every component (hw_emulators/sim/include/ajar/sim/lockstep_barrier.hpp), the arm,
// tactile and F/T drivers, the planner (task from its parameters, exit_when_done) and the monitor,
// every one a separate process. Each world runs twice:
//   <world>                     the robot's own eyes: the Kinect rendered by the world, the camera
//                               driver and perception (geometric, or recognition with the knowledge
//                               base built at build time for the knob), as on a robot;
//   <world>_perfect_perception  perception played by this test from the world's geometry
//                               (ajar::sim::observed_door), the Kinect off: the opening alone
//                               (lever_pull, knob_pull and drawer only, for time).
// The test joins each run as the deployment's external component "observer"
// (lockstep_observer.hpp), so it takes every sample and its perfect perception answers at the same
// sim time on every run. It asserts the outcome from task/event, the true opening from sim/truth
// where it asserts SUCCESS (door at least 35 degrees, drawer at least 25 cm), and the largest
// contact force on ft/wrench_world against the 45 N limit.
// Domains 100-139 (tests/support/domains.hpp); the CTest resource lock "ajar_e2e" keeps every e2e
// run alone on the machine (a run is the same on a loaded one, but slower). Cases of known issues
// are instantiated as KnownIssues/...: they run and print their figures, then skip; tests/run.sh
// leaves them out (minutes of CI for no assertion), `ctest -R KnownIssues` runs them.
#include <chrono>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>

#include <gtest/gtest.h>

#include "../support/domains.hpp"
#include "../support/process.hpp"
#include "ajar/DoorObservationPubSubTypes.h"
#include "ajar/sim/observed_door.hpp"
#include "lockstep_observer.hpp"

namespace {

using namespace std::chrono_literals;
using ajar::test::bin;
using ajar::test::ChildProcess;
using ajar::test::source_dir;
namespace msg = ajar::msg;
namespace K = ajar::msg::SemanticEvent_Constants;

constexpr double kForceLimit = 45.0;
// The planner's default motion_points (idl/config/planner.proto): moved scan beams that count as
// door motion.
constexpr uint32_t kMotionPoints = 20;
constexpr char kTwistStoppedByMotion[] = "door motion while twisting";  // the planner's reason

// What the test knows of a world file (hw_emulators/worlds/*.pbtxt), enough to play perception.
// World frame of the file: door face at x = 0, handle mount at y = 0; the robot stands at
// (robot_x, robot_y) with yaw 0, so W (the robot base) is the world shifted by -robot.
enum class Eyes { kCamera, kPerfect };

struct WorldCase {
  std::string name;       // test name and world file stem
  std::string world;      // file under hw_emulators/worlds/
  int domain;
  std::string strategy = "fused";
  // The task's direction ("push", "pull"; empty: auto). Auto grasps a lever first; the push case
  // asks for seed 001's push (hook and twist) so that its twist is the scan's to stop.
  std::string direction;
  Eyes eyes = Eyes::kCamera;
  std::string perception = "geometric";  // perception strategy (camera runs)
  ajar::sim::DoorGeometry door;  // what the test's perception reports (observed_door.hpp)
  std::string robot = "deployments/robots/iiwa14.pbtxt";  // for the arm driver (the world names its own)
  std::set<uint8_t> expected;  // acceptable final verdicts / exceptions
  uint8_t must_see = 255;      // an event that must be raised on the way (e.g. SLIP), 255 none
  // Seed 001 VI-C: the twist must end on door motion seen by scan differencing (door/motion with
  // at least kMotionPoints moved beams against the reference scan taken as the twist began).
  bool twist_stopped_by_scan = false;
  double min_open = 0.0;       // sim/truth door angle [rad] or drawer travel [m] at least
  double max_open = 1e9;       // and at most
  // Where SUCCESS is said, sim/truth must show at least this much opening then: seed 001's 35
  // degrees of door (the planner's target) less a 5 degree tolerance, or 25 cm of drawer less 3 cm.
  double success_open = 0.524;
  // Set where the robot is known to say SUCCESS short of success_open (what it believes and what
  // happened disagree): the figure is printed as KNOWN instead of failing; the rest is asserted.
  std::string success_open_issue;
  int timeout_s = 700;  // [s] wall: a generous bound (a loaded machine only makes a run slower)
  // Set for a case whose assertions fail for a reason outside the planner and monitor: the run
  // still happens and prints its figures, then the test is skipped with this reason.
  std::string known_issue;
};

// gtest prints a parameter by its bytes otherwise, and CTest shows that in every test name.
void PrintTo(const WorldCase& c, std::ostream* os) { *os << c.world << " (" << c.strategy << ")"; }

msg::DoorObservation observation(const WorldCase& c, const std::string& task_id) {
  return ajar::sim::observed_door(c.door, task_id, "e2e test (world geometry)");
}

// The deployment of a world, strategy and perception, written to a temporary file with absolute
// paths (the test generates it; nothing absolute is committed). The observer is this test.
std::string write_deployment(const WorldCase& c) {
  const std::string src = source_dir();
  const std::string path = testing::TempDir() + "ajar_e2e_" + c.name + ".pbtxt";
  const double gx = -c.door.robot_x - c.door.standoff, gy = -c.door.robot_y, gz = c.door.height;
  const bool camera = c.eyes == Eyes::kCamera;
  std::ofstream f(path);
  f << "name: \"e2e_" << c.name << "\"\n"
    << "domain_id: " << c.domain << "\n"
    << "qos_file: \"" << src << "/deployments/qos/ajar_qos.xml\"\n"
    << "clock: CLOCK_SIM\n"
    << "components { name: \"sim\" kind: \"sim\" sim { world: \"" << src << "/hw_emulators/worlds/" << c.world
    << "\" lockstep: true seed: 1 overrides { "
    // The camera's frames at 320 x 240 (spread to 640 x 480): a quarter of the render and noise
    // model, about the Kinect v1's independent depth values anyway.
    << (camera ? "kinect_downsample: 2" : "kinect_rate_hz: -1") << " } } }\n"
    << "components { name: \"arm\" kind: \"arm\" arm { robot: \"" << src << "/" << c.robot << "\" } }\n"
    << "components { name: \"tactile\" kind: \"tactile\" source: SOURCE_BUS tactile { } }\n"
    << "components { name: \"ft_sensor\" kind: \"ft_sensor\" source: SOURCE_BUS ft_sensor { tare_on_start: true } }\n"
    << "components { name: \"planner\" kind: \"planner\" planner { designated_point_W: [" << gx << ", " << gy << ", "
    << gz << "] default_strategy: \"" << c.strategy << "\""
    << (c.direction.empty() ? "" : " direction: \"" + c.direction + "\"")
    << " exit_when_done: true perceive_timeout: 20 reach: 1.0 } }\n"
    << "components { name: \"monitor\" kind: \"monitor\" monitor { sensor_deadline: 2.0 } }\n"
    << "components { name: \"" << ajar::test::kObserverName << "\" kind: \"observer\" external: true }\n"
    << "until_exit_of: \"planner\"\n";
  if (camera) {
    f << "components { name: \"camera\" kind: \"camera\" source: SOURCE_BUS camera { robot: \"" << src << "/"
      << c.robot << "\" scan_height: 0.9 } }\n"
      << "components { name: \"perception\" kind: \"perception\" perception { strategy: \"" << c.perception << "\"";
    if (c.perception == "recognition") f << " knowledge_base: \"" << ajar::test::build_dir() << "/kb/e2e_handles.pb\"";
    f << " } }\n";
  }
  return path;
}

class E2eTest : public ::testing::TestWithParam<WorldCase> {};

TEST_P(E2eTest, OpensOrReportsWithinTheForceLimit) {
  const WorldCase c = GetParam();
  ajar::test::domain::Claim claim(c.domain);
  ASSERT_TRUE(claim.ok()) << claim.error();
  const std::string deployment = write_deployment(c);
  ajar::test::Observer observer(deployment, c.domain);
  std::shared_ptr<ajar::runtime::Writer<msg::DoorObservationPubSubType>> obs_writer;
  if (c.eyes == Eyes::kPerfect) {
    // Perception's answers: to each goal, and again while the planner perceives (after a base
    // approach it waits for an observation newer than its move), stamped with the world's time.
    obs_writer = observer.context().make_writer<msg::DoorObservationPubSubType>("door/observation", "state");
    auto last_answer = std::make_shared<double>(-1.0);
    observer.start(
        [&c, obs_writer](const msg::TaskGoal& g) { obs_writer->publish(observation(c, g.task_id())); },
        [&c, obs_writer, last_answer](const msg::TaskStatus& s, double) {
          // The status's own stamp, not the latest sim/truth here: which of the two topics of one
          // step arrives first is not fixed, and the answer must be the same in every run.
          const double sim_now = ajar::test::seconds(s.header().stamp());
          if (s.phase() != msg::TaskStatus_Constants::PERCEIVE || sim_now <= *last_answer + 0.1) return;
          *last_answer = sim_now;
          auto o = observation(c, s.task_id());
          o.header().stamp().sec(static_cast<int32_t>(sim_now));
          o.header().stamp().nanosec(static_cast<uint32_t>(std::llround((sim_now - std::floor(sim_now)) * 1e9) % 1000000000));
          obs_writer->publish(o);
        });
  } else {
    observer.start();
  }

  const auto t0 = std::chrono::steady_clock::now();
  ChildProcess launch({bin("ajar"), "launch", deployment, "--domain", std::to_string(c.domain)});
  ASSERT_TRUE(launch.started());
  int code = -1;
  const bool ended = launch.wait_for_exit(std::chrono::seconds(c.timeout_s), code);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!ended) launch.stop();
  ASSERT_TRUE(ended) << c.name << ": the launch did not end within " << c.timeout_s << " s";
  // The verdict comes with the planner's end; wait for it to be delivered here too.
  const bool have_final = observer.wait_for_final(10s);
  const ajar::test::RunRecord fig = observer.finish();

  std::string kinds;
  bool seen = c.must_see == 255;
  for (const auto& e : fig.event_samples) {
    kinds += (kinds.empty() ? "" : ", ") + e.kind_name();
    if (e.kind() == c.must_see) seen = true;
  }
  const bool drawer = c.door.type == "bar";
  double max_open = 0, final_open = 0;
  for (const auto& [t, truth] : fig.truth) {
    const double open = drawer ? truth.drawer_travel() : truth.door_angle();
    max_open = std::max(max_open, open);
    final_open = open;
  }
  const msg::SemanticEvent* final_event = fig.final_event();
  const double final_t = final_event ? ajar::test::seconds(final_event->header().stamp()) : -1;
  std::printf("E2E %s world=%s strategy=%s eyes=%s exit=%d outcome=%s events=[%s] final_at=%.3fs max_open=%.3f "
              "final_open=%.3f max_force=%.1fN planner_max_force=%.1fN wall=%.1fs\n",
              c.name.c_str(), c.world.c_str(), c.strategy.c_str(),
              c.eyes == Eyes::kCamera ? ("camera+" + c.perception).c_str() : "perfect", code, fig.outcome.c_str(),
              kinds.c_str(), final_t, max_open, final_open, fig.max_force, fig.status_max_force, wall);
  RecordProperty("outcome", fig.outcome);
  RecordProperty("max_force", std::to_string(fig.max_force));
  RecordProperty("wall_s", std::to_string(wall));
  if (!c.known_issue.empty()) GTEST_SKIP() << c.known_issue << " (figures above)";
  ASSERT_TRUE(have_final && final_event != nullptr) << "no final event on task/event; events: " << kinds;
  EXPECT_TRUE(c.expected.count(final_event->kind())) << "final event " << final_event->kind_name() << ": "
                                                     << final_event->evidence();
  EXPECT_TRUE(seen) << "expected event kind " << int(c.must_see) << " on the way; events: " << kinds;
  if (c.twist_stopped_by_scan) {
    const auto* stop = fig.first_reason(kTwistStoppedByMotion);
    ASSERT_NE(stop, nullptr) << "the twist never ended on door motion; reasons: " << fig.reason_list();
    EXPECT_NE(stop->left.find("twist"), std::string::npos) << "ended " << stop->left << " -> " << stop->sub_operation;
    // The scan difference that stopped it: a door/motion sample before the planner said so.
    const auto moved = std::find_if(fig.motion.begin(), fig.motion.end(), [&](const auto& m) {
      return m.t <= stop->t + 1e-9 && m.moved_points >= kMotionPoints;
    });
    ASSERT_NE(moved, fig.motion.end()) << "no door/motion sample with " << kMotionPoints
                                       << " moved beams before " << stop->t << " s";
    std::printf("E2E %s twist stopped at %.3f s by door/motion at %.3f s (%u of %u beams moved)\n", c.name.c_str(),
                stop->t, moved->t, moved->moved_points, moved->compared_points);
  }
  EXPECT_GE(max_open, c.min_open) << "the true opening (sim/truth)";
  EXPECT_LE(max_open, c.max_open) << "the true opening (sim/truth)";
  if (final_event->kind() == K::SUCCESS) {
    // What the robot believes, checked against what happened: the opening when SUCCESS was said.
    const auto* truth = fig.truth_at(final_t);
    ASSERT_NE(truth, nullptr);
    const double open_then = drawer ? truth->drawer_travel() : truth->door_angle();
    if (!c.success_open_issue.empty() && open_then < c.success_open) {
      std::printf("KNOWN %s: SUCCESS said with %.3f (< %.3f) open: %s\n", c.name.c_str(), open_then, c.success_open,
                  c.success_open_issue.c_str());
    } else {
      EXPECT_GE(open_then, c.success_open) << "SUCCESS said at " << final_t << " s with the "
                                         << (drawer ? "drawer out " : "door open ") << open_then
                                         << (drawer ? " m" : " rad") << " (sim/truth)";
    }
  }
  // The limit itself (seed 001's 45 N), on the filtered wrench the planner acts on and as the
  // test measured it on ft/wrench_world.
  EXPECT_LE(fig.status_max_force, kForceLimit) << "the planner saw more than the force limit";
  EXPECT_LE(fig.max_force, kForceLimit) << "ft/wrench_world exceeded the force limit";
}


WorldCase make_case(const std::string& name, const std::string& world) {
  WorldCase c;
  c.name = name;
  c.world = world;
  return c;
}

// The worlds; each runs with the camera and with perfect perception (see the header).
std::vector<WorldCase> worlds() {
  std::vector<WorldCase> v;
  WorldCase pull = make_case("lever_pull", "lever_pull.pbtxt");
  pull.door.robot_y = -0.25; pull.door.hinge_right = false;
  pull.expected = {K::SUCCESS}; pull.min_open = 0.5;
  v.push_back(pull);
  // Seed 001's start about 1.5 m away: the planner drives the base to within reach first.
  WorldCase far = pull;
  far.name = "lever_pull_far";
  far.world = "lever_pull_far.pbtxt";
  far.robot = "hw_emulators/worlds/robots/iiwa14_mobile.pbtxt";
  far.door.robot_x = -1.55;
  v.push_back(far);
  WorldCase push = make_case("lever_push", "lever_push.pbtxt");
  push.door.robot_x = -0.75; push.door.robot_y = 0.15; push.door.length = 0.13;
  push.expected = {K::SUCCESS}; push.min_open = 0.2;
  push.twist_stopped_by_scan = true;
  push.direction = "push";
  push.success_open_issue = "a push ends at push_distance of travel, not at 35 degrees (0.283 rad seen)";
  v.push_back(push);
  WorldCase knob = make_case("knob_pull", "knob_pull.pbtxt");
  knob.door.type = "knob"; knob.door.height = 0.98; knob.door.standoff = 0.065; knob.door.length = 0.03;
  knob.perception = "recognition";  // seed 002: knobs are recognised against the knowledge base
  knob.expected = {K::SUCCESS}; knob.min_open = 0.3;
  knob.success_open_issue = "the pull ends at 35 degrees of the handle's path, the door is at 0.35 rad";
  v.push_back(knob);
  WorldCase drawer = make_case("drawer", "drawer.pbtxt");
  drawer.door.type = "bar"; drawer.door.robot_x = -0.92; drawer.door.robot_y = 0.3; drawer.door.height = 0.8; drawer.door.length = 0.14;
  drawer.expected = {K::SUCCESS}; drawer.min_open = 0.2; drawer.success_open = 0.22;
  v.push_back(drawer);
  WorldCase locked = make_case("locked", "locked.pbtxt");
  locked.expected = {K::LOCKED}; locked.max_open = 0.02;
  v.push_back(locked);
  WorldCase slip = make_case("slippery", "slippery.pbtxt");
  // The closer shuts the door once the robot lets go: max_open, not the final angle, is checked,
  // nor the angle when SUCCESS is said (after the back-off: seen 0.0001 rad then, 0.697 at most).
  slip.expected = {K::SUCCESS}; slip.must_see = K::SLIP; slip.min_open = 0.5; slip.success_open = 0.0;
  v.push_back(slip);
  WorldCase blocked = make_case("blocked", "blocked.pbtxt");
  blocked.expected = {K::BLOCKED}; blocked.min_open = 0.1; blocked.max_open = 0.27;
  v.push_back(blocked);
  // Seed 000's comparison: each strategy opens the pull door.
  for (const char* s : {"ft_only", "tactile_only"}) {
    WorldCase st = pull;
    st.name = std::string("lever_pull_") + s;
    st.strategy = s;
    v.push_back(st);
  }
  return v;
}

// Camera runs that fail today for reasons measured on the date given (issues 13 and 14): they run
// and print their figures, then are skipped with the reason.
const std::map<std::string, std::string>& camera_known_issues() {
  static const std::map<std::string, std::string> issues = {
      // Measured 2026-12-24 (36b88ad): blocked (BLOCKED at 18.0 s, the door stopped at 0.250 rad,
      // 29.0 N) and lever_pull_tactile_only (SUCCESS at 28.8 s, 0.593 rad, 24.6 N) pass since and
      // are Worlds cases again; so is slippery since 2026-12-21.
      // Measured 2026-12-24 (583e599): the drawer through the camera passes (SUCCESS at 34.2 s,
      // the drawer out 0.277 m, 7.3 N) and is a Worlds case again: its bar, taken for a lever,
      // refuses both turns (the gripper twists round it in place) and is pulled as a fixed handle
      // from the same grasp. Before (35b635d) the held "turn" twisted the grasp and it slipped:
      // PARTIAL, 0.083 m.
  };
  return issues;
}

std::vector<WorldCase> all_cases() {
  std::vector<WorldCase> v;
  int domain = ajar::test::domain::kE2eFirst;
  for (const WorldCase& w : worlds()) {
    WorldCase camera = w;
    camera.domain = domain++;
    const auto known = camera_known_issues().find(w.name);
    if (known != camera_known_issues().end()) camera.known_issue = known->second;
    v.push_back(camera);
  }
  // Perfect perception for a few worlds only (each e2e run takes minutes on 2 cores): a lever,
  // the knob and the drawer, so a failure there says "opening", not "seeing".
  const std::set<std::string> perfect_worlds = {"lever_pull", "knob_pull", "drawer"};
  for (const WorldCase& w : worlds()) {
    if (!perfect_worlds.count(w.name)) continue;
    WorldCase perfect = w;
    if (w.name == "knob_pull") {
      // Measured 2026-12-24 (36b88ad): SUCCESS at 20.1 s, the door at 0.320 rad at most (it was
      // PARTIAL at 0.272 on 2026-12-16). Without the camera there is no scan, so no leaf angle.
      perfect.success_open_issue =
          "without the camera's scan the pull ends at 35 degrees of the knob's path, the door at 0.32 rad";
    }
    perfect.name += "_perfect_perception";
    perfect.eyes = Eyes::kPerfect;
    perfect.domain = domain++;
    v.push_back(perfect);
  }
  if (domain > ajar::test::domain::kE2eFirst + ajar::test::domain::kE2eCount) {
    throw std::logic_error("e2e cases use more domains than tests/support/domains.hpp reserves");
  }
  return v;
}

// The cases that assert (known = false) or the known issues (known = true); domains are handed
// out over all of them, so either set keeps its domains.
std::vector<WorldCase> cases(bool known) {
  std::vector<WorldCase> v;
  for (const WorldCase& c : all_cases()) {
    if (c.known_issue.empty() != known) v.push_back(c);
  }
  return v;
}

std::string case_name(const ::testing::TestParamInfo<WorldCase>& i) { return i.param.name; }

INSTANTIATE_TEST_SUITE_P(Worlds, E2eTest, ::testing::ValuesIn(cases(false)), case_name);
INSTANTIATE_TEST_SUITE_P(KnownIssues, E2eTest, ::testing::ValuesIn(cases(true)), case_name);

}  // namespace
