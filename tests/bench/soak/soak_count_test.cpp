// The soak's reliable-sample count (soak_reliable.hpp) on one participant (domains kSoakCount,
// kSoakCountLoss): it counts a sample the reader never saw as lost, and none when every sample
// arrived. The reader's gate (a component's lifecycle) is closed while the writer writes a burst, so the reader's
// history decides: KEEP_LAST 1 ("state") keeps only the newest of the burst, keep last 100
// ("event") all of it. The writer is "event" (reliable, keep last 100), so it never drops one.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <string>

#include "../../support/domains.hpp"
#include "../../support/participant.hpp"
#include "../../integration/e2e_support.hpp"
#include "ajar/TaskGoalPubSubTypes.h"
#include "soak_reliable.hpp"

namespace {

using namespace std::chrono_literals;
using ajar::soak::ReliableCount;

// One sample with the gate open (mark a at its callback), a burst of `burst` with it closed, the gate opened, one
// more sample (mark b): what ReliableCount makes of it with `reader_profile`.
// Each case has its own domain (CTest runs them in parallel).
ReliableCount::Figures burst_through(int domain, const std::string& reader_profile, int burst) {
  ajar::test::domain::Claim claim(domain);
  EXPECT_TRUE(claim.ok()) << claim.error();
  auto p = ajar::test::test_participant(static_cast<uint32_t>(domain), "soak_count_test");
  auto writer = p->make_writer<ajar::msg::TaskGoalPubSubType>("test/soak_count", "event");
  std::atomic<bool> gate{true};
  ReliableCount count("test/soak_count");
  auto reader = count.subscribe<ajar::msg::TaskGoalPubSubType>(*p, reader_profile, &gate);
  EXPECT_TRUE(writer->wait_for_matched(1, 20000ms));
  EXPECT_TRUE(reader->wait_for_matched(1, 20000ms));
  ajar::test::Box box;  // woken by nothing: a bounded wait on the count
  auto wait_received = [&](uint64_t n) {
    for (int i = 0; i < 2000 && count.received() < n; ++i) box.wait([] { return false; }, 10ms);
    return count.received() >= n;
  };
  ajar::msg::TaskGoal g;
  g.task_id("first");
  writer->publish(g);
  EXPECT_TRUE(wait_received(1));
  const auto a = count.mark();  // the first sample's callback: nothing taken before it
  gate = false;
  for (int i = 0; i < burst; ++i) {
    g.task_id(std::to_string(i));
    writer->publish(g);
  }
  // Every sample of the burst is in the reader's history (or replaced there) once acknowledged.
  EXPECT_EQ(writer->raw()->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(20, 0)),
            eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK);
  gate = true;
  reader->drain();
  const uint64_t after_burst = count.received();
  EXPECT_GE(after_burst, 2u);
  g.task_id("last");
  writer->publish(g);
  EXPECT_TRUE(wait_received(after_burst + 1));
  const auto b = count.mark();  // the last sample's callback: the first and the whole burst taken
  // Between a and b the writer wrote the first sample and the burst; the callbacks saw the first
  // and what the history kept of the burst.
  return ReliableCount::between(a, b);
}

TEST(SoakCount, EverySampleOfABurstArrivedNoneLost) {
  const auto f = burst_through(ajar::test::domain::kSoakCount, "event", 50);
  EXPECT_EQ(f.written, 51u);
  EXPECT_EQ(f.received, 51u);
  EXPECT_EQ(f.lost, 0);
  EXPECT_FALSE(f.writers_changed);
  EXPECT_EQ(f.writers, 1u);
}

TEST(SoakCount, SamplesReplacedInAKeepLastOneHistoryAreCountedLost) {
  const auto f = burst_through(ajar::test::domain::kSoakCountLoss, "state", 50);
  // The reader kept only the burst's newest: of the first and the 50, it saw the first and that one.
  EXPECT_EQ(f.written, 51u);
  EXPECT_EQ(f.received, 2u);
  EXPECT_EQ(f.lost, 49);
}

}  // namespace
