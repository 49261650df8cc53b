// The default door opened with DDS-Security on (issue 16): `ajar launch
// deployments/sim_secure.pbtxt` with keys made by deployments/secure/make_keys.sh in a temporary
// folder (AJAR_KEYS_DIR), on domain 209. Every component authenticates, is granted exactly its
// topics, and its samples go encrypted; a missing grant would refuse a writer or a reader and the
// launch would fail. Asserts the launch's exit 0 (the planner's success) and the monitor's
// SUCCESS verdict in the planner's OUTCOME line, as the e2e cases do; prints wall time (label e2e,
// alone on the machine: resource lock ajar_e2e). A start that stalls in Fast DDS's secure
// matching (see below) is launched again.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <regex>
#include <string>

#include "../support/domains.hpp"
#include "../support/process.hpp"

namespace {

constexpr int kSecureDoor = ajar::test::domain::kSecurityDoor;  // this part's domains are 200-209 (security_test.cpp)

// Named KnownIssues: `tests/run.sh` (CI) leaves it out (`ctest -L e2e -E KnownIssues`) while Fast
// DDS 2.9.1 stalls a third of the secure starts (below; three launches still fail about 1 in 40).
// By hand: ctest --test-dir build -R KnownIssues.SecureDefaultDoor -V
TEST(KnownIssues, SecureDefaultDoorOpens) {
  ajar::test::domain::Claim claim(kSecureDoor);
  ASSERT_TRUE(claim.ok()) << claim.error();
  const auto keys = std::filesystem::temp_directory_path() / ("ajar_secure_door_" + std::to_string(::getpid()));
  std::filesystem::remove_all(keys);
  const std::string src = ajar::test::source_dir();
  const auto made = ajar::test::run_command(src + "/deployments/secure/make_keys.sh " + src +
                                            "/deployments/sim_secure.pbtxt " + keys.string(), 120);
  ASSERT_EQ(made.exit_code, 0) << made.output;

  // Fast DDS 2.9.1 with security: now and then a pair of the eight participants never matches
  // (some) endpoints after they started (10 of 36 starts of sim_secure.pbtxt on the loaded 2-core
  // machine, 2026-12-24, also with the components started 0.3-0.7 s apart; 0 of 7 of sim.pbtxt;
  // no error logged, e.g. "monitor's reader of arm/gripper_pose and arm's writer are not matched
  // yet"); the world then waits at sim time 0 and gives up after lockstep_timeout (60 s). That
  // start, and only that, is launched again (at most kLaunches in all), and said.
  const std::string kStartStall = "no progress for 60 s (wall) at sim time 0.000 s, step 0";
  ajar::test::CommandResult run;
  double wall = 0;
  int attempts = 0;
  constexpr int kLaunches = 3;
  for (attempts = 1; attempts <= kLaunches; ++attempts) {
    const auto start = std::chrono::steady_clock::now();
    run = ajar::test::run_command("env AJAR_KEYS_DIR=" + keys.string() + " " + ajar::test::bin("ajar") + " launch " +
                                      src + "/deployments/sim_secure.pbtxt --domain " + std::to_string(kSecureDoor),
                                  600);
    wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (run.exit_code == 0 || run.output.find(kStartStall) == std::string::npos || attempts == kLaunches) break;
    const size_t at = run.output.find("waiting for:", run.output.find(kStartStall));
    const std::string why = at == std::string::npos ? std::string() : run.output.substr(at, 300);
    std::printf("KNOWN secure_default_door: the start stalled (Fast DDS 2.9.1 secure matching): %s; launching again\n",
                why.c_str());
  }
  std::filesystem::remove_all(keys);
  // The planner's last words: "OUTCOME task '...': planner DONE success; monitor SUCCESS (...)"
  std::smatch outcome;
  const bool said = std::regex_search(run.output, outcome, std::regex("OUTCOME task [^\\n]*"));
  std::smatch finished;
  std::regex_search(run.output, finished, std::regex("task '[^']*' [A-Z_]+: outcome [^\\n]*"));
  std::printf("E2E secure_default_door: exit %d, %.0f s wall (launch %d); %s; %s\n", run.exit_code, wall, attempts,
              said ? outcome.str().c_str() : "no OUTCOME line", finished.size() ? finished.str().c_str() : "");
  ASSERT_EQ(run.exit_code, 0) << run.output.substr(run.output.size() > 20000 ? run.output.size() - 20000 : 0);
  ASSERT_TRUE(said) << "no OUTCOME line from the planner";
  EXPECT_NE(outcome.str().find("monitor SUCCESS"), std::string::npos) << outcome.str();
  // No component was refused by access control on the way (a missing grant in topics.txt).
  EXPECT_EQ(run.output.find("cannot create a writer"), std::string::npos);
  EXPECT_EQ(run.output.find("cannot create a reader"), std::string::npos);
}

}  // namespace
