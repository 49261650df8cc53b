// End to end in the emulated world (issue 7, "must show"): `ajar launch` of a deployment with the
// MuJoCo world in lockstep, the arm, tactile and F/T drivers, the planner (task from its
// parameters, exit_when_done) and the monitor, every one a separate process. This test plays
// perception: on the planner's task/goal it publishes the door/observation computed from the
// world's geometry (so the test checks opening, not detection; the Kinect is off, which keeps the
// wall time small). It asserts the outcome from task/event, the door angle or drawer travel from
// sim/truth, and the largest contact force on ft/wrench_world against the 45 N limit.
// Each world runs in its own domain (72-81, the strategy runs included) and
// the CTest resource lock "ajar_e2e" keeps every e2e run alone on the machine.
#include <chrono>
#include <cstdio>
#include <fstream>
#include <set>

#include <gtest/gtest.h>

#include "../support/participant.hpp"
#include "../support/process.hpp"
#include "ajar/DoorObservationPubSubTypes.h"
#include "ajar/SemanticEventPubSubTypes.h"
#include "ajar/SimTruthPubSubTypes.h"
#include "ajar/TaskGoalPubSubTypes.h"
#include "ajar/TaskStatusPubSubTypes.h"
#include "ajar/runtime/participant.hpp"
#include "ajar/sim/observed_door.hpp"
#include "e2e_support.hpp"
#include "geometry_msgs/WrenchStampedPubSubTypes.h"

namespace {

using namespace std::chrono_literals;
using ajar::test::bin;
using ajar::test::Box;
using ajar::test::ChildProcess;
using ajar::test::source_dir;
namespace msg = ajar::msg;
namespace K = ajar::msg::SemanticEvent_Constants;

constexpr double kForceLimit = 45.0;

// What the test knows of a world file (hw_emulators/worlds/*.pbtxt), enough to play perception.
// World frame of the file: door face at x = 0, handle mount at y = 0; the robot stands at
// (robot_x, robot_y) with yaw 0, so W (the robot base) is the world shifted by -robot.
struct WorldCase {
  std::string name;       // test name and world file stem
  std::string world;      // file under hw_emulators/worlds/
  int domain;
  std::string strategy = "fused";
  ajar::sim::DoorGeometry door;  // what the test's perception reports (observed_door.hpp)
  std::string robot = "deployments/robots/iiwa14.pbtxt";  // for the arm driver (the world names its own)
  std::set<uint8_t> expected;  // acceptable final verdicts / exceptions
  uint8_t must_see = 255;      // an event that must be raised on the way (e.g. SLIP), 255 none
  double min_open = 0.0;       // sim/truth door angle [rad] or drawer travel [m] at least
  double max_open = 1e9;       // and at most
  int timeout_s = 300;
  // Set for a case whose assertions fail for a reason outside the planner and monitor: the run
  // still happens and prints its figures, then the test is skipped with this reason.
  std::string known_issue;
};

// gtest prints a parameter by its bytes otherwise, and CTest shows that in every test name.
void PrintTo(const WorldCase& c, std::ostream* os) { *os << c.world << " (" << c.strategy << ")"; }

msg::DoorObservation observation(const WorldCase& c, const std::string& task_id) {
  return ajar::sim::observed_door(c.door, task_id, "e2e test (world geometry)");
}

// The deployment of e2e_default.pbtxt for another world and strategy, written to a temporary file
// with absolute paths (the test generates it; nothing absolute is committed).
std::string write_deployment(const WorldCase& c) {
  const std::string src = source_dir();
  const std::string path = testing::TempDir() + "ajar_e2e_" + c.name + ".pbtxt";
  const double gx = -c.door.robot_x - c.door.standoff, gy = -c.door.robot_y, gz = c.door.height;
  std::ofstream f(path);
  f << "name: \"e2e_" << c.name << "\"\n"
    << "domain_id: " << c.domain << "\n"
    << "qos_file: \"" << src << "/deployments/qos/ajar_qos.xml\"\n"
    << "clock: CLOCK_SIM\n"
    << "components { name: \"sim\" kind: \"sim\" sim { world: \"" << src << "/hw_emulators/worlds/" << c.world
    << "\" lockstep: true seed: 1 overrides { kinect_rate_hz: -1 } } }\n"
    << "components { name: \"arm\" kind: \"arm\" arm { robot: \"" << src << "/" << c.robot << "\" } }\n"
    << "components { name: \"tactile\" kind: \"tactile\" source: SOURCE_BUS tactile { } }\n"
    << "components { name: \"ft_sensor\" kind: \"ft_sensor\" source: SOURCE_BUS ft_sensor { tare_on_start: true } }\n"
    << "components { name: \"planner\" kind: \"planner\" planner { designated_point_W: [" << gx << ", " << gy << ", "
    << gz << "] default_strategy: \"" << c.strategy << "\" exit_when_done: true perceive_timeout: 20 reach: 1.0 } }\n"
    << "components { name: \"monitor\" kind: \"monitor\" monitor { sensor_deadline: 2.0 } }\n"
    << "until_exit_of: \"planner\"\n";
  return path;
}

struct Figures {
  std::vector<msg::SemanticEvent> events;
  double max_angle = 0.0, max_travel = 0.0, last_angle = 0.0, last_travel = 0.0;
  double max_force = 0.0;       // |F| on ft/wrench_world [N]
  double status_max_force = 0;  // the planner's own figure
  std::string outcome;
};

class E2eTest : public ::testing::TestWithParam<WorldCase> {};

TEST_P(E2eTest, OpensOrReportsWithinTheForceLimit) {
  const WorldCase c = GetParam();
  auto p = ajar::test::test_participant(static_cast<uint32_t>(c.domain), "e2e_" + c.name);
  Box box;
  Figures fig;
  auto obs_writer = p->make_writer<msg::DoorObservationPubSubType>("door/observation", "state");
  // Perception's answers: to each goal, and again while the planner perceives (after a base
  // approach it waits for an observation newer than its move), stamped with the world's time.
  builtin_interfaces::msg::Time sim_now;
  double last_answer = -1.0;
  auto goals = p->make_reader<msg::TaskGoalPubSubType>("task/goal", "event", [&](const msg::TaskGoal& g) {
    obs_writer->publish(observation(c, g.task_id()));
  });
  auto events = p->make_reader<msg::SemanticEventPubSubType>("task/event", "event", [&](const msg::SemanticEvent& e) {
    box.update([&] { fig.events.push_back(e); });
  });
  auto truth = p->make_reader<msg::SimTruthPubSubType>("sim/truth", "sensor", [&](const msg::SimTruth& t) {
    box.update([&] {
      fig.max_angle = std::max(fig.max_angle, t.door_angle());
      fig.max_travel = std::max(fig.max_travel, t.drawer_travel());
      fig.last_angle = t.door_angle();
      fig.last_travel = t.drawer_travel();
      sim_now = t.header().stamp();
    });
  });
  auto wrench = p->make_reader<geometry_msgs::msg::WrenchStampedPubSubType>(
      "ft/wrench_world", "sensor_1khz", [&](const geometry_msgs::msg::WrenchStamped& w) {
        const auto& f = w.wrench().force();
        const double n = std::sqrt(f.x() * f.x() + f.y() * f.y() + f.z() * f.z());
        box.update([&] { fig.max_force = std::max(fig.max_force, n); });
      });
  auto status = p->make_reader<msg::TaskStatusPubSubType>("task/status", "state", [&](const msg::TaskStatus& s) {
    bool answer = false;
    msg::DoorObservation o;
    box.update([&] {
      fig.status_max_force = std::max(fig.status_max_force, s.max_force());
      if (!s.outcome().empty()) fig.outcome = s.outcome();
      const double now = sim_now.sec() + 1e-9 * sim_now.nanosec();
      if (s.phase() == msg::TaskStatus_Constants::PERCEIVE && now > last_answer + 0.1) {
        last_answer = now;
        o = observation(c, s.task_id());
        o.header().stamp(sim_now);
        answer = true;
      }
    });
    if (answer) obs_writer->publish(o);
  });

  const std::string deployment = write_deployment(c);
  const auto t0 = std::chrono::steady_clock::now();
  ChildProcess launch({bin("ajar"), "launch", deployment, "--domain", std::to_string(c.domain)});
  ASSERT_TRUE(launch.started());
  int code = -1;
  const bool ended = launch.wait_for_exit(std::chrono::seconds(c.timeout_s), code);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!ended) launch.stop();
  ASSERT_TRUE(ended) << c.name << ": the launch did not end within " << c.timeout_s << " s";
  // The verdict comes with the planner's end; wait for it to be delivered here too.
  const bool have_final = box.wait([&] {
    for (const auto& e : fig.events) if (e.final()) return true;
    return false;
  }, 10s);
  goals.reset(); events.reset(); truth.reset(); wrench.reset(); status.reset();

  std::string kinds;
  const msg::SemanticEvent* final_event = nullptr;
  bool seen = c.must_see == 255;
  for (const auto& e : fig.events) {
    kinds += (kinds.empty() ? "" : ", ") + e.kind_name();
    if (e.final() && final_event == nullptr) final_event = &e;
    if (e.kind() == c.must_see) seen = true;
  }
  const double opened = c.door.type == "bar" ? fig.max_travel : fig.max_angle;
  std::printf("E2E %s world=%s strategy=%s exit=%d outcome=%s events=[%s] max_open=%.3f final_open=%.3f "
              "max_force=%.1fN planner_max_force=%.1fN wall=%.1fs\n",
              c.name.c_str(), c.world.c_str(), c.strategy.c_str(), code, fig.outcome.c_str(), kinds.c_str(),
              opened, c.door.type == "bar" ? fig.last_travel : fig.last_angle, fig.max_force, fig.status_max_force, wall);
  RecordProperty("outcome", fig.outcome);
  RecordProperty("max_force", std::to_string(fig.max_force));
  RecordProperty("wall_s", std::to_string(wall));
  if (!c.known_issue.empty()) GTEST_SKIP() << c.known_issue << " (figures above)";
  ASSERT_TRUE(have_final && final_event != nullptr) << "no final event on task/event; events: " << kinds;
  EXPECT_TRUE(c.expected.count(final_event->kind())) << "final event " << final_event->kind_name() << ": "
                                                     << final_event->evidence();
  EXPECT_TRUE(seen) << "expected event kind " << int(c.must_see) << " on the way; events: " << kinds;
  EXPECT_GE(opened, c.min_open);
  EXPECT_LE(opened, c.max_open);
  // The limit itself (seed 001's 45 N), on the filtered wrench the planner acts on and as the
  // test measured it on ft/wrench_world.
  EXPECT_LE(fig.status_max_force, kForceLimit) << "the planner saw more than the force limit";
  EXPECT_LE(fig.max_force, kForceLimit) << "ft/wrench_world exceeded the force limit";
}

const std::set<uint8_t> kAny = {K::SUCCESS, K::FAIL, K::PARTIAL, K::LOCKED, K::BLOCKED, K::SENSOR_LOST,
                                K::COMPONENT_LOST};

WorldCase make_case(const std::string& name, const std::string& world, int domain) {
  WorldCase c;
  c.name = name;
  c.world = world;
  c.domain = domain;
  return c;
}

std::vector<WorldCase> cases() {
  std::vector<WorldCase> v;
  WorldCase pull = make_case("lever_pull", "lever_pull.pbtxt", 74);
  pull.door.robot_y = -0.25; pull.door.hinge_right = false;
  pull.expected = {K::SUCCESS}; pull.min_open = 0.5;
  v.push_back(pull);
  // Seed 001's start about 1.5 m away: the planner drives the base to within reach first.
  WorldCase far = pull;
  far.name = "lever_pull_far";
  far.world = "lever_pull_far.pbtxt";
  far.robot = "hw_emulators/worlds/robots/iiwa14_mobile.pbtxt";
  far.domain = 72;
  far.door.robot_x = -1.55;
  v.push_back(far);
  WorldCase push = make_case("lever_push", "lever_push.pbtxt", 73);
  push.door.robot_x = -0.75; push.door.robot_y = 0.15; push.door.length = 0.13;
  push.expected = {K::SUCCESS}; push.min_open = 0.2;
  v.push_back(push);
  WorldCase knob = make_case("knob_pull", "knob_pull.pbtxt", 75);
  knob.door.type = "knob"; knob.door.height = 0.98; knob.door.standoff = 0.065; knob.door.length = 0.03;
  // A round knob's door opens less than the lever's (0.33-0.39 rad seen): the grasp turns about
  // the knob, and the pull ends at the planner's 35 degrees of the handle's path.
  knob.expected = {K::SUCCESS}; knob.min_open = 0.3;
  v.push_back(knob);
  WorldCase drawer = make_case("drawer", "drawer.pbtxt", 76);
  drawer.door.type = "bar"; drawer.door.robot_x = -0.92; drawer.door.robot_y = 0.3; drawer.door.height = 0.8; drawer.door.length = 0.14;
  drawer.expected = {K::SUCCESS}; drawer.min_open = 0.2;
  v.push_back(drawer);
  WorldCase locked = make_case("locked", "locked.pbtxt", 77);
  locked.expected = {K::LOCKED}; locked.max_open = 0.02;
  v.push_back(locked);
  WorldCase slip = make_case("slippery", "slippery.pbtxt", 78);
  // The closer shuts the door once the robot lets go: max_open, not the final angle, is checked.
  slip.expected = {K::SUCCESS}; slip.must_see = K::SLIP; slip.min_open = 0.5;
  v.push_back(slip);
  WorldCase blocked = make_case("blocked", "blocked.pbtxt", 79);
  blocked.expected = {K::BLOCKED}; blocked.min_open = 0.1; blocked.max_open = 0.27;
  v.push_back(blocked);
  // Seed 000's comparison: each strategy runs the pull door to an outcome within the limits.
  // Each its own domain (80, 81): a run that follows another on the same domain was seen to
  // crash a driver (SEGFAULT in ft_sensor) while the previous run's processes went away.
  int strategy_domain = 80;
  for (const char* s : {"ft_only", "tactile_only"}) {
    WorldCase st = pull;
    st.name = std::string("lever_pull_") + s;
    st.domain = strategy_domain++;
    st.strategy = s;
    st.expected = kAny;
    st.min_open = 0.0;
    v.push_back(st);
  }
  return v;
}

INSTANTIATE_TEST_SUITE_P(Worlds, E2eTest, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<WorldCase>& i) { return i.param.name; });

}  // namespace
