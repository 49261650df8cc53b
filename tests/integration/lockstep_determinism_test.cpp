// Same seed, same opening (issue 10): deployments/sim.pbtxt, the README's first command (Kinect,
// camera, geometric perception, every component a process in the world's lockstep), must open
// the default door (exit 0, the monitor's final SUCCESS, the door at least 30 degrees in sim/truth
// when it is said, 45 N at most on ft/wrench_world), and run twice,
// the second time with `stress-ng --cpu 2` loading both cores. Both runs must show the same
// planner phases and monitor events at the same sim times, the same largest force to 0.1 N and
// the same door angle (sim/truth at the final event) to 1e-6 rad. This test joins each run as
// an external component (lockstep_observer.hpp), so it takes every sample however slow it is.
// Domains 88 and 89 (tests/support/domains.hpp).
#include <gtest/gtest.h>

#include <cstdio>

#include "../support/child_process.hpp"
#include "../support/domains.hpp"
#include "../support/process.hpp"
#include "lockstep_observer.hpp"

namespace {

using namespace std::chrono_literals;
using ajar::test::ChildProcess;
using ajar::test::RunRecord;

struct LaunchRun {
  RunRecord record;
  int exit_code = -1;
  double wall_s = 0;
};

LaunchRun run_default_deployment(int domain, const std::string& label) {
  ajar::test::domain::Claim claim(domain);
  EXPECT_TRUE(claim.ok()) << claim.error();
  const std::string path = testing::TempDir() + "ajar_lockstep_" + label + ".pbtxt";
  ajar::test::write_runnable_deployment(ajar::test::source_dir() + "/deployments/sim.pbtxt", path, domain);
  ajar::test::Observer observer(path, domain);
  observer.record_trails();
  observer.start();
  LaunchRun run;
  const auto t0 = std::chrono::steady_clock::now();
  ChildProcess launch({ajar::test::bin("ajar"), "launch", path, "--domain", std::to_string(domain)});
  EXPECT_TRUE(launch.started());
  const bool ended = launch.wait_for_exit(std::chrono::seconds(600), run.exit_code);
  run.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!ended) launch.stop();
  EXPECT_TRUE(ended) << label << ": the launch did not end within 600 s";
  observer.wait_for_final(10s);
  run.record = observer.finish();
  const auto* fin = run.record.final_event();
  const auto* truth = fin ? run.record.truth_at(ajar::test::seconds(fin->header().stamp())) : nullptr;
  std::printf("LOCKSTEP %s exit=%d wall=%.1fs phases=%zu events=%zu final=%s at %.3f s door=%.9f rad "
              "max_force=%.3f N planner_max_force=%.3f N\n",
              label.c_str(), run.exit_code, run.wall_s, run.record.phases.size(), run.record.events.size(),
              fin ? fin->kind_name().c_str() : "none", fin ? ajar::test::seconds(fin->header().stamp()) : -1.0,
              truth ? truth->door_angle() : -1.0, run.record.max_force, run.record.status_max_force);
  return run;
}

std::string describe(const std::vector<RunRecord::Stamped>& v) {
  std::string s;
  for (const auto& x : v) s += "(" + std::to_string(x.t) + " s, " + std::to_string(x.value) + ") ";
  return s;
}

TEST(LockstepDeterminism, DefaultDeploymentTwiceOnceUnderLoadGivesTheSameRun) {
  const LaunchRun quiet = run_default_deployment(ajar::test::domain::kLockstepQuiet, "quiet");
  ASSERT_TRUE(quiet.record.final_event() != nullptr) << "the first run ended without a verdict";
  // `ajar launch` ends with the planner's exit code (exit_when_done): 0 for DONE, 3 for a task
  // that FAILED, anything else a crash or a launch that did not end. The README's first command
  // opens the default door.
  EXPECT_EQ(quiet.exit_code, 0) << "the default door was not opened";
  EXPECT_EQ(quiet.record.final_event()->kind(), ajar::msg::SemanticEvent_Constants::SUCCESS);
  {
    const auto* truth = quiet.record.truth_at(ajar::test::seconds(quiet.record.final_event()->header().stamp()));
    ASSERT_TRUE(truth != nullptr);
    EXPECT_GE(truth->door_angle(), 0.524) << "SUCCESS said with the door at " << truth->door_angle() << " rad";
  }
  EXPECT_LE(quiet.record.max_force, 45.0) << "ft/wrench_world above seed 001's 45 N";
  // Both cores busy with something else for the whole second run.
  ChildProcess stress({"/usr/bin/stress-ng", "--cpu", "2", "--timeout", "900", "--quiet"});
  ASSERT_TRUE(stress.started()) << "stress-ng not found (deployments/install-deps.sh installs it)";
  const LaunchRun loaded = run_default_deployment(ajar::test::domain::kLockstepLoaded, "loaded");
  stress.stop();
  // Every sample stamped up to half a second before the verdict: after it the processes stop on
  // the wall clock, and a sample stamped before the verdict may go out after it (a scan carries
  // the stamp of its Kinect frame, published a frame period later).
  const auto* verdict = quiet.record.final_event();
  const double compared_until = verdict ? ajar::test::seconds(verdict->header().stamp()) - 0.5 : 0.0;
  const std::string parted = quiet.record.first_differences(loaded.record, compared_until);
  EXPECT_EQ(parted, "") << "the runs parted here (topic: first differing sample, stamps quiet / loaded):\n" << parted;
  ASSERT_EQ(loaded.exit_code, quiet.exit_code);
  EXPECT_EQ(quiet.record.phases, loaded.record.phases)
      << "quiet: " << describe(quiet.record.phases) << "\nloaded: " << describe(loaded.record.phases);
  EXPECT_EQ(quiet.record.events, loaded.record.events)
      << "quiet: " << describe(quiet.record.events) << "\nloaded: " << describe(loaded.record.events);
  EXPECT_NEAR(quiet.record.max_force, loaded.record.max_force, 0.1);
  EXPECT_NEAR(quiet.record.status_max_force, loaded.record.status_max_force, 0.1);
  const auto* fin_q = quiet.record.final_event();
  const auto* fin_l = loaded.record.final_event();
  ASSERT_TRUE(fin_q != nullptr && fin_l != nullptr);
  const auto* truth_q = quiet.record.truth_at(ajar::test::seconds(fin_q->header().stamp()));
  const auto* truth_l = loaded.record.truth_at(ajar::test::seconds(fin_l->header().stamp()));
  ASSERT_TRUE(truth_q != nullptr && truth_l != nullptr);
  EXPECT_NEAR(truth_q->door_angle(), truth_l->door_angle(), 1e-6);
}

}  // namespace
