// LockstepBarrier: when the lockstep world may step, judged from the components' reports.
#include <gtest/gtest.h>

#include "ajar/sim/lockstep_barrier.hpp"

namespace {

using ajar::runtime::ComponentProgress;
using ajar::runtime::EndpointsProgress;
using ajar::runtime::Guid;
using ajar::runtime::ReaderProgress;
using ajar::runtime::WriterProgress;
using ajar::sim::LockstepBarrier;

Guid guid(uint8_t id) {
  Guid g{};
  g[0] = id;
  return g;
}

constexpr int64_t kMs = 1000000;

// The world writes hw/ft/raw (guid 1); the driver reads it (guid 2) and writes ft/wrench (3);
// the planner reads ft/wrench (4) and steps every 20 ms.
struct Graph {
  EndpointsProgress world;
  ComponentProgress driver, planner;
  Graph() {
    world.writers.push_back({"hw/ft/raw", guid(1), 0, {{guid(2), 0}}});
    driver.component = "ft_sensor";
    driver.active = true;
    driver.endpoints.readers.push_back({"hw/ft/raw", guid(2), {{guid(1), 0}}});
    driver.endpoints.writers.push_back({"ft/wrench", guid(3), 0, {{guid(4), 0}}});
    planner.component = "planner";
    planner.active = true;
    planner.next_wake_ns = 20 * kMs;
    planner.endpoints.readers.push_back({"ft/wrench", guid(4), {{guid(3), 0}}});
  }
};

TEST(LockstepBarrier, WaitsForEveryComponentsFirstReport) {
  Graph g;
  LockstepBarrier b({"ft_sensor", "planner"});
  EXPECT_FALSE(b.ready(0, g.world, true));
  b.update(g.driver);
  const auto why = b.waiting_for(0, g.world, true);
  ASSERT_EQ(why.size(), 1u);
  EXPECT_NE(why[0].find("planner: no report yet"), std::string::npos) << why[0];
  b.update(g.planner);
  EXPECT_TRUE(b.ready(0, g.world, true));
}

TEST(LockstepBarrier, IgnoresComponentsItDoesNotWaitFor) {
  Graph g;
  LockstepBarrier b({"ft_sensor"});
  EXPECT_FALSE(b.update(g.planner));
  b.update(g.driver);
  EXPECT_TRUE(b.ready(0, g.world, true));
}

TEST(LockstepBarrier, WaitsUntilASampleAndWhatItCausedAreTaken) {
  Graph g;
  LockstepBarrier b({"ft_sensor", "planner"});
  b.update(g.driver);
  b.update(g.planner);
  g.world.writers[0].written = 1;  // the world published hw/ft/raw #1
  EXPECT_FALSE(b.ready(kMs, g.world, false));
  EXPECT_NE(b.waiting_for(kMs, g.world, false)[0].find("ft_sensor has not taken 1 sample(s) of hw/ft/raw from world"),
            std::string::npos);
  // The driver took it and published ft/wrench #1 in the same callback: one report says both.
  g.driver.endpoints.readers[0].matched_writers[0].second = 1;
  g.driver.endpoints.writers[0].written = 1;
  b.update(g.driver);
  EXPECT_FALSE(b.ready(kMs, g.world, false));
  EXPECT_NE(b.waiting_for(kMs, g.world, false)[0].find("planner has not taken 1 sample(s) of ft/wrench from ft_sensor"),
            std::string::npos);
  g.planner.endpoints.readers[0].matched_writers[0].second = 1;
  b.update(g.planner);
  EXPECT_TRUE(b.ready(kMs, g.world, false));
}

TEST(LockstepBarrier, AStaleReportNeverLooksDone) {
  // The planner's report that it took ft/wrench #1 arrives before the driver's report that it
  // wrote it: the planner is ahead of what the world knows, which is no reason to wait...
  Graph g;
  LockstepBarrier b({"ft_sensor", "planner"});
  g.planner.endpoints.readers[0].matched_writers[0].second = 1;
  b.update(g.planner);
  b.update(g.driver);
  g.world.writers[0].written = 1;
  // ...but the driver's hw/ft/raw is still owed, so the world waits for the driver's report.
  EXPECT_FALSE(b.ready(kMs, g.world, false));
}

TEST(LockstepBarrier, WaitsForDueLoopsOnlyInTheClockHalf) {
  Graph g;
  LockstepBarrier b({"ft_sensor", "planner"});
  b.update(g.driver);
  b.update(g.planner);
  EXPECT_TRUE(b.ready(19 * kMs, g.world, true));
  EXPECT_FALSE(b.ready(20 * kMs, g.world, true));
  EXPECT_NE(b.waiting_for(20 * kMs, g.world, true)[0].find("planner: periodic step or timer due at 0.020 s"),
            std::string::npos);
  EXPECT_TRUE(b.ready(20 * kMs, g.world, false));
  EXPECT_EQ(b.earliest_wake(), 20 * kMs);
  g.planner.next_wake_ns = 40 * kMs;  // it stepped
  b.update(g.planner);
  EXPECT_TRUE(b.ready(20 * kMs, g.world, true));
}

TEST(LockstepBarrier, WaitsForInactiveAndBusyComponents) {
  Graph g;
  LockstepBarrier b({"ft_sensor", "planner"});
  g.driver.active = false;
  b.update(g.driver);
  b.update(g.planner);
  EXPECT_FALSE(b.ready(0, g.world, false));
  g.driver.active = true;
  g.driver.busy = 1;
  b.update(g.driver);
  EXPECT_NE(b.waiting_for(0, g.world, false)[0].find("ft_sensor: 1 job(s) in flight"), std::string::npos);
  g.driver.busy = 0;
  b.update(g.driver);
  EXPECT_TRUE(b.ready(0, g.world, false));
}

TEST(LockstepBarrier, WaitsUntilEveryPairIsMatchedBothWays) {
  Graph g;
  LockstepBarrier b({"ft_sensor", "planner"});
  g.planner.endpoints.readers[0].matched_writers.clear();  // the planner has not matched the driver yet
  b.update(g.driver);
  b.update(g.planner);
  EXPECT_FALSE(b.ready(0, g.world, false));
  EXPECT_NE(b.waiting_for(0, g.world, false)[0].find("planner's reader of ft/wrench and ft_sensor's writer are not matched"),
            std::string::npos);
}

TEST(LockstepBarrier, SamplesWrittenBeforeAReaderMatchedAreNotOwed) {
  Graph g;
  LockstepBarrier b({"ft_sensor", "planner"});
  g.driver.endpoints.writers[0].written = 3;
  g.driver.endpoints.writers[0].matched_readers[0].second = 3;  // all three before the planner matched
  b.update(g.driver);
  b.update(g.planner);
  EXPECT_TRUE(b.ready(0, g.world, false));
  g.driver.endpoints.writers[0].written = 4;
  b.update(g.driver);
  EXPECT_FALSE(b.ready(0, g.world, false));
}

TEST(LockstepBarrier, ReadersOutsideTheLockstepAreNotWaitedFor) {
  // A test's reader of hw/ft/raw (guid 9) is matched by the world's writer but sends no report.
  Graph g;
  LockstepBarrier b({"ft_sensor", "planner"});
  g.world.writers[0].matched_readers.push_back({guid(9), 0});
  g.world.writers[0].written = 1;
  g.driver.endpoints.readers[0].matched_writers[0].second = 1;
  b.update(g.driver);
  b.update(g.planner);
  EXPECT_TRUE(b.ready(kMs, g.world, false));
}

}  // namespace

// kill -9 of the driver in the middle of a run, then its restart by the launch (README "Faults"):
// the world waits for the dead process (its last report stays), and a new process of the same
// name, with new endpoints, replaces it; the world goes on once the new pairs are matched.
namespace {
TEST(LockstepBarrier, AKilledComponentPausesTheWorldAndItsRestartRejoins) {
  Graph g;
  LockstepBarrier b({"ft_sensor", "planner"});
  b.update(g.driver);
  b.update(g.planner);
  g.world.writers[0].written = 7;  // the world published hw/ft/raw #7; the driver died before taking it
  g.driver.endpoints.readers[0].matched_writers[0].second = 6;
  b.update(g.driver);
  EXPECT_FALSE(b.ready(7 * kMs, g.world, false));
  // Its participant's lease ran out: the world's writer no longer matches the dead reader. Still
  // no step: the last report of "ft_sensor" names a reader nobody matches.
  g.world.writers[0].matched_readers.clear();
  EXPECT_FALSE(b.ready(7 * kMs, g.world, false));
  // The restarted driver: new GUIDs (reader 12, writer 13), matched with the world and the planner.
  ComponentProgress reborn;
  reborn.component = "ft_sensor";
  reborn.active = true;
  reborn.endpoints.readers.push_back({"hw/ft/raw", guid(12), {{guid(1), 0}}});
  reborn.endpoints.writers.push_back({"ft/wrench", guid(13), 0, {{guid(4), 0}}});
  EXPECT_FALSE(b.ready(7 * kMs, g.world, false)) << "nothing changed before the new report";
  b.update(reborn);
  // Matched after sample 7 was written (count 7 before the match): sample 7 is not owed to it.
  g.world.writers[0].matched_readers.push_back({guid(12), 7});
  g.planner.endpoints.readers[0].matched_writers.push_back({guid(13), 0});
  b.update(g.planner);
  EXPECT_TRUE(b.ready(7 * kMs, g.world, false)) << b.waiting_for(7 * kMs, g.world, false).front();
  // The next sample is owed to the new reader.
  g.world.writers[0].written = 8;
  EXPECT_FALSE(b.ready(8 * kMs, g.world, false));
}

// A hot standby (README "Swapping components and standby drivers"): "ft_sensor" (strength 10) and
// "ft_sensor_standby" (5) both read hw/ft/raw and write ft/wrench with EXCLUSIVE ownership; the
// planner's reader takes only the strongest writer's samples. The standby (reader 22, writer 23)
// is outranked: the world does not wait for it. The primary is killed before taking sample 7:
// the world pauses (as without a standby) until the standby, told by the launch, raises its
// strength to 15; then the dead primary is outranked, and the world goes on without it, owed by
// the standby only what it writes from then on.
TEST(LockstepBarrier, AStandbyThatTakesOverLetsTheWorldGoOnWithoutItsDeadPrimary) {
  Graph g;
  g.driver.endpoints.writers[0].ownership_strength = 10;
  ComponentProgress standby;
  standby.component = "ft_sensor_standby";
  standby.active = true;
  standby.endpoints.readers.push_back({"hw/ft/raw", guid(22), {{guid(1), 0}}});
  standby.endpoints.writers.push_back({"ft/wrench", guid(23), 0, {{guid(4), 0}}, 5});
  g.world.writers[0].matched_readers.push_back({guid(22), 0});
  g.planner.endpoints.readers[0].matched_writers.push_back({guid(23), 0});
  LockstepBarrier b({"ft_sensor", "ft_sensor_standby", "planner"});
  b.update(g.driver);
  b.update(standby);
  b.update(g.planner);
  ASSERT_TRUE(b.ready(0, g.world, true)) << b.waiting_for(0, g.world, true).front();
  EXPECT_EQ(b.outranked(), std::vector<std::string>{"ft_sensor_standby"});

  // Steps 1-6: both drivers answer; the planner takes the primary's samples only (DDS ownership),
  // and the world does not wait for it to take the standby's, nor for the standby at all.
  g.world.writers[0].written = 6;
  g.driver.endpoints.readers[0].matched_writers[0].second = 6;
  g.driver.endpoints.writers[0].written = 6;
  standby.endpoints.writers[0].written = 4;  // the standby is behind: it is not waited for
  g.planner.endpoints.readers[0].matched_writers[0].second = 6;
  b.update(g.driver);
  b.update(standby);
  b.update(g.planner);
  EXPECT_TRUE(b.ready(6 * kMs, g.world, false)) << b.waiting_for(6 * kMs, g.world, false).front();

  // Sample 7: the primary is killed before taking it. The world pauses, as without a standby.
  g.world.writers[0].written = 7;
  standby.endpoints.readers[0].matched_writers[0].second = 7;
  standby.endpoints.writers[0].written = 7;
  b.update(standby);
  EXPECT_FALSE(b.ready(7 * kMs, g.world, false));
  const auto why = b.waiting_for(7 * kMs, g.world, false);
  ASSERT_FALSE(why.empty());
  EXPECT_NE(why.front().find("ft_sensor has not taken"), std::string::npos) << why.front();

  // The launch says ft_sensor exited; the standby raises its writer to 10 + 5 = 15 and reports.
  standby.endpoints.writers[0].ownership_strength = 15;
  b.update(standby);
  EXPECT_EQ(b.outranked(), std::vector<std::string>{"ft_sensor"});
  // Its 7 samples written while outranked were never taken by the planner: not owed.
  EXPECT_TRUE(b.ready(7 * kMs, g.world, false)) << b.waiting_for(7 * kMs, g.world, false).front();

  // Step 8: the planner's DDS reader has not seen the raised strength yet and drops the standby's
  // sample 8: not owed (it would never be taken), the world goes on.
  g.world.writers[0].written = 8;
  standby.endpoints.readers[0].matched_writers[0].second = 8;
  standby.endpoints.writers[0].written = 8;
  b.update(standby);
  EXPECT_TRUE(b.ready(8 * kMs, g.world, false)) << b.waiting_for(8 * kMs, g.world, false).front();
  // Step 9: the planner took it: from now on the standby's samples are owed to it.
  g.planner.endpoints.readers[0].matched_writers[1].second = 9;
  b.update(g.planner);
  g.world.writers[0].written = 10;
  standby.endpoints.readers[0].matched_writers[0].second = 10;
  standby.endpoints.writers[0].written = 10;
  b.update(standby);
  EXPECT_FALSE(b.ready(10 * kMs, g.world, false));
  EXPECT_NE(b.waiting_for(10 * kMs, g.world, false).front().find("planner has not taken 1 sample(s) of ft/wrench from ft_sensor_standby"),
            std::string::npos)
      << b.waiting_for(10 * kMs, g.world, false).front();
  g.planner.endpoints.readers[0].matched_writers[1].second = 10;
  b.update(g.planner);
  EXPECT_TRUE(b.ready(10 * kMs, g.world, false)) << b.waiting_for(10 * kMs, g.world, false).front();

  // The primary restarted (new GUIDs) at its own strength 10 < 15: outranked, the standby stays the owner.
  ComponentProgress reborn;
  reborn.component = "ft_sensor";
  reborn.active = true;
  reborn.endpoints.readers.push_back({"hw/ft/raw", guid(32), {{guid(1), 0}}});
  reborn.endpoints.writers.push_back({"ft/wrench", guid(33), 0, {}, 10});
  b.update(reborn);
  EXPECT_EQ(b.outranked(), std::vector<std::string>{"ft_sensor"});
  EXPECT_TRUE(b.ready(10 * kMs, g.world, false)) << b.waiting_for(10 * kMs, g.world, false).front();
}

// A swap (`ajar swap perception --with perception_colour`): the world waits for the new member
// from the announcement on (its report, kept aside before, counts at once), no longer for the old.
TEST(LockstepBarrier, ASwapReplacesAMemberByAnotherEntry) {
  Graph g;
  LockstepBarrier b({"ft_sensor", "planner"});
  b.update(g.driver);
  b.update(g.planner);
  ComponentProgress spare = g.planner;
  spare.component = "planner_b";
  spare.active = false;  // not active yet: waited for once swapped in
  spare.endpoints.readers[0].guid = guid(44);
  g.driver.endpoints.writers[0].matched_readers.push_back({guid(44), 0});
  b.update(g.driver);
  EXPECT_FALSE(b.update(spare)) << "not a member before the swap";
  EXPECT_TRUE(b.ready(0, g.world, true));
  EXPECT_FALSE(b.replace("nobody", "planner_b"));
  ASSERT_TRUE(b.replace("planner", "planner_b"));
  EXPECT_EQ(b.components(), (std::vector<std::string>{"ft_sensor", "planner_b"}));
  EXPECT_FALSE(b.ready(0, g.world, true));
  EXPECT_NE(b.waiting_for(0, g.world, true).front().find("planner_b: not active yet"), std::string::npos);
  spare.active = true;
  b.update(spare);
  // The old planner's reader of ft/wrench no longer counts; the new one's does.
  g.driver.endpoints.writers[0].written = 1;
  b.update(g.driver);
  EXPECT_FALSE(b.ready(0, g.world, true));
  spare.endpoints.readers[0].matched_writers[0].second = 1;
  b.update(spare);
  EXPECT_TRUE(b.ready(0, g.world, true)) << b.waiting_for(0, g.world, true).front();
}
// A standby raises its writers one by one: while some are raised and some not, neither it nor its
// dead primary is outranked (the world would otherwise wait for no F/T driver at all).
TEST(LockstepBarrier, AStandbyHalfwayThroughItsRaiseOutranksNobody) {
  ComponentProgress primary, standby;
  primary.component = "ft_sensor";
  primary.active = true;
  primary.endpoints.writers.push_back({"ft/wrench", guid(3), 0, {}, 10});
  primary.endpoints.writers.push_back({"ft/wrench_world", guid(5), 0, {}, 10});
  standby.component = "ft_sensor_standby";
  standby.active = true;
  standby.endpoints.writers.push_back({"ft/wrench", guid(23), 0, {}, 5});
  standby.endpoints.writers.push_back({"ft/wrench_world", guid(25), 0, {}, 5});
  LockstepBarrier b({"ft_sensor", "ft_sensor_standby"});
  b.update(primary);
  b.update(standby);
  EXPECT_EQ(b.outranked(), std::vector<std::string>{"ft_sensor_standby"});
  standby.endpoints.writers[0].ownership_strength = 15;
  b.update(standby);
  EXPECT_TRUE(b.outranked().empty());
  standby.endpoints.writers[1].ownership_strength = 15;
  b.update(standby);
  EXPECT_EQ(b.outranked(), std::vector<std::string>{"ft_sensor"});
}
}  // namespace
