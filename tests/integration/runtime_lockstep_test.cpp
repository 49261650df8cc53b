// The runtime's lockstep reports (domain kRuntimeLockstep): a LockstepReporter's report reaches a reader on
// another participant, and says what the endpoints did: samples written, the sequence numbers a
// reader took from that writer, and the writer's count of samples written before the match.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>

#include "../support/domains.hpp"
#include "../support/participant.hpp"
#include "ajar/LockstepReportPubSubTypes.h"
#include "ajar/TaskGoalPubSubTypes.h"
#include "ajar/runtime/lockstep_reporter.hpp"
#include "e2e_support.hpp"

namespace {

using namespace std::chrono_literals;
constexpr uint32_t kDomain = ajar::test::domain::kRuntimeLockstep;

TEST(RuntimeLockstep, ReportsSayWhatWasWrittenAndTaken) {
  ajar::test::domain::Claim claim(kDomain);
  ASSERT_TRUE(claim.ok()) << claim.error();
  auto world = ajar::test::test_participant(kDomain, "lockstep_world");
  auto component = ajar::test::test_participant(kDomain, "lockstep_component");
  ajar::test::Box box;
  ajar::msg::LockstepReport latest;
  int reports = 0;
  // Closed at first, as a component's readers are until it is active: reports wait in the history.
  std::atomic<bool> gate{false};
  auto report_reader = world->make_reader<ajar::msg::LockstepReportPubSubType>(
      "sim/lockstep", "lockstep", [&](const ajar::msg::LockstepReport& r) {
        box.update([&] {
          latest = r;
          ++reports;
        });
      }, &gate);
  ajar::runtime::LockstepReporter reporter(*component, "unit", "sim/lockstep", "lockstep", [] {
    ajar::runtime::LockstepReporter::State s;
    s.active = true;
    s.next_wake_ns = 20000000;
    return s;
  });
  component->set_progress_hook([&](bool) { reporter.report_now(); });
  auto writer = world->make_writer<ajar::msg::TaskGoalPubSubType>("test/lockstep_goal", "event");
  int taken = 0;
  auto reader = component->make_reader<ajar::msg::TaskGoalPubSubType>(
      "test/lockstep_goal", "event", [&](const ajar::msg::TaskGoal&) { ++taken; });
  ASSERT_TRUE(writer->wait_for_matched(1, 10s));
  ASSERT_TRUE(reader->wait_for_matched(1, 10s));
  ajar::msg::TaskGoal g;
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(writer->publish(g));
  EXPECT_EQ(writer->written(), 3u);
  ASSERT_TRUE(report_reader->wait_for_matched(1, 10s));
  gate = true;
  report_reader->drain();
  const bool got = box.wait([&] {
    for (const auto& r : latest.readers()) {
      if (r.topic() == "test/lockstep_goal" && !r.writers().empty() && r.writers()[0].count() == 3) return true;
    }
    return false;
  }, 10s);
  ASSERT_TRUE(got) << reports << " report(s) arrived; the reader's take count never reached 3";
  EXPECT_EQ(latest.name(), "unit");
  EXPECT_TRUE(latest.active());
  EXPECT_EQ(latest.next_wake_ns(), 20000000);
  EXPECT_EQ(taken, 3);
  // The world's writer: matched the component's reader before any sample, so none is excused.
  const auto progress = world->progress();
  bool found = false;
  for (const auto& w : progress.writers) {
    if (w.topic != "test/lockstep_goal") continue;
    found = true;
    EXPECT_EQ(w.written, 3u);
    ASSERT_EQ(w.matched_readers.size(), 1u);
    EXPECT_EQ(w.matched_readers[0].second, 0u);
  }
  EXPECT_TRUE(found);
  component->set_progress_hook(nullptr);
}

}  // namespace
