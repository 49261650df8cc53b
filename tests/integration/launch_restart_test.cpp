// `ajar launch`'s restart policy (components/cli/launcher.hpp, README "Faults"), without the
// world: a talker that is the run's until_exit_of component, with
// `restart { mode: ON_FAILURE max_restarts: 1 backoff_seconds: 0.2 }`, is killed with SIGKILL:
// the launch starts it again after the backoff with AJAR_RESTARTS=1 (the new process says so in
// its log); killed a second time, its restarts are used up, so the run ends with it (exit 1, a
// signal), and the launch says why. Domain kLaunchRestart.
#include <signal.h>

#include <chrono>
#include <fstream>

#include <gtest/gtest.h>

#include "../support/domains.hpp"
#include "../support/proc_children.hpp"
#include "../support/process.hpp"
#include "tactile_ft_sensor_child.hpp"

namespace {

using namespace std::chrono_literals;

// Waits up to `timeout` for a child of the launch running `component` other than `not_this`,
// looking at /proc each time the launch has not exited within 20 ms (nothing on a bus says so).
pid_t wait_for_component(ajar::test::ChildProcess& launch, const std::string& component, pid_t not_this,
                         std::chrono::milliseconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < until) {
    const pid_t pid = ajar::test::component_child(launch.pid(), component);
    if (pid > 0 && pid != not_this) return pid;
    if (launch.wait_for_exit(20ms)) return -1;
  }
  return -1;
}

TEST(LaunchRestart, AKilledComponentComesBackWithItsCountUntilItsRestartsAreUsedUp) {
  const int domain = ajar::test::domain::kLaunchRestart;
  ajar::test::domain::Claim claim(domain);
  ASSERT_TRUE(claim.ok()) << claim.error();
  const std::string file = ajar::test::build_dir() + "/launch_restart.pbtxt";
  std::ofstream(file) << "name: \"restart\"\ndomain_id: " << domain << "\nqos_file: \"" << ajar::test::source_dir()
                      << "/deployments/qos/ajar_qos.xml\"\n"
                      << "components { name: \"talker\" kind: \"talker\" restart { mode: ON_FAILURE max_restarts: 1 "
                         "backoff_seconds: 0.2 } }\nuntil_exit_of: \"talker\"\n";
  ajar::test::ChildProcess launch({ajar::test::bin("ajar"), "launch", file}, ajar::test::build_dir() + "/launch_restart.log");
  ASSERT_TRUE(launch.started());
  const pid_t first = wait_for_component(launch, "talker", -1, 30s);
  ASSERT_GT(first, 0) << launch.log();
  ASSERT_EQ(kill(first, SIGKILL), 0);
  const auto killed = std::chrono::steady_clock::now();
  const pid_t second = wait_for_component(launch, "talker", first, 30s);
  ASSERT_GT(second, 0) << "not restarted\n" << launch.log();
  const double after = std::chrono::duration<double>(std::chrono::steady_clock::now() - killed).count();
  EXPECT_GE(after, 0.2) << "restarted before its backoff";
  // The new process knows it is a restart (NodeContext::restarts()): wait for its line.
  for (int i = 0; i < 500 && launch.log().find("restarted by the launch (restart 1)") == std::string::npos; ++i) {
    launch.wait_for_exit(20ms);
  }
  const std::string before_second_kill = launch.log();
  EXPECT_NE(before_second_kill.find("[launch] talker: restart 1 of 1 in 0.2 s"), std::string::npos) << before_second_kill;
  EXPECT_NE(before_second_kill.find("restarted by the launch (restart 1)"), std::string::npos) << before_second_kill;
  ASSERT_EQ(kill(second, SIGKILL), 0);
  ASSERT_TRUE(launch.wait_for_exit(30s)) << "the launch did not end once the restarts were used up\n" << launch.log();
  EXPECT_EQ(launch.exit_code(), 1) << launch.log();
  EXPECT_NE(launch.log().find("[launch] talker: its 1 restart(s) are used up"), std::string::npos) << launch.log();
  EXPECT_EQ(ajar::test::component_child(launch.pid(), "talker"), -1);
  std::printf("RESTART talker back %.2f s after SIGKILL (backoff 0.2 s)\n", after);
}

}  // namespace
