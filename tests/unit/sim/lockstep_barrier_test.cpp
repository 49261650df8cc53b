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
}  // namespace
