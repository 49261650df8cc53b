// The runtime's Reader under a component's drain() and DDS listener threads at once (domain kRuntimeReader).
// Fast DDS calls the listener with the RTPS reader's mutex held; drain() runs on the component's
// thread (every activation does it). The Reader must neither deadlock between the two (seen:
// ajar_monitor hung in its activation) nor deliver out of order, nor leave a sample unseen.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <future>
#include <string>
#include <thread>

#include "../support/domains.hpp"
#include "../support/participant.hpp"
#include "ajar/TaskGoalPubSubTypes.h"
#include "e2e_support.hpp"

namespace {

using namespace std::chrono_literals;
constexpr uint32_t kDomain = ajar::test::domain::kRuntimeReader;

TEST(RuntimeReader, DrainRacingTheListenerNeitherDeadlocksNorReordersNorLosesTheLast) {
  ajar::test::domain::Claim claim(kDomain);
  ASSERT_TRUE(claim.ok()) << claim.error();
  auto pub = ajar::test::test_participant(kDomain, "reader_test_pub");
  auto sub = ajar::test::test_participant(kDomain, "reader_test_sub");
  auto writer = pub->make_writer<ajar::msg::TaskGoalPubSubType>("test/reader_race", "event");
  std::atomic<bool> gate{true};
  ajar::test::Box box;
  int last = -1, count = 0;
  bool in_order = true;
  auto reader = sub->make_reader<ajar::msg::TaskGoalPubSubType>(
      "test/reader_race", "event",
      [&](const ajar::msg::TaskGoal& g) {
        const int seq = std::atoi(g.task_id().c_str());
        box.update([&] {
          if (seq <= last) in_order = false;
          last = seq;
          ++count;
        });
      },
      &gate);
  ASSERT_TRUE(writer->wait_for_matched(1, 20000ms));
  ASSERT_TRUE(reader->wait_for_matched(1, 20000ms));

  constexpr int kSamples = 3000;
  std::atomic<bool> publishing{true};
  // The component's thread: drains as fast as it can while samples arrive on the listener.
  auto drainer = std::async(std::launch::async, [&] {
    size_t drains = 0;
    while (publishing.load()) {
      reader->drain();
      ++drains;
    }
    return drains;
  });
  // In one process the writer delivers on its own thread, through the same listener.
  auto publisher = std::async(std::launch::async, [&] {
    ajar::msg::TaskGoal g;
    for (int i = 0; i < kSamples; ++i) {
      g.task_id(std::to_string(i));
      writer->publish(g);
    }
  });
  const bool all_seen = box.wait([&] { return last == kSamples - 1; }, 30000ms);
  publishing = false;
  if (publisher.wait_for(10s) != std::future_status::ready || drainer.wait_for(10s) != std::future_status::ready) {
    // A deadlocked thread cannot be joined: fail loudly instead of hanging CTest.
    std::fprintf(stderr, "RuntimeReader: drain() or publish() never returned: deadlock between drain and the listener\n");
    std::fflush(stderr);
    std::abort();
  }
  const size_t drains = drainer.get();
  std::printf("READER drains %zu, delivered %d of %d (keep last 100: older ones may be replaced)\n", drains,
              box.read([&] { return count; }), kSamples);
  EXPECT_TRUE(all_seen) << "the last sample was never delivered (last " << box.read([&] { return last; }) << ")";
  EXPECT_TRUE(box.read([&] { return in_order; })) << "a callback saw an older sample after a newer one";
  EXPECT_GT(drains, 10u);
}

}  // namespace
