// LatestWorker: processes the latest posted job, drops the ones it had no time for, stops cleanly.
#include <gtest/gtest.h>

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <vector>

#include "latest_worker.hpp"

namespace ajar::camera {
namespace {

using namespace std::chrono_literals;

// The worker's process function blocks until the test releases it, so "busy" is deterministic.
struct Gate {
  std::mutex mutex;
  std::condition_variable cv;
  bool open = false;
  std::vector<int> processed;
  int started = 0;
};

TEST(LatestWorker, BusyWorkerKeepsOnlyTheLatestJob) {
  Gate g;
  LatestWorker<int> worker([&](int& job) {
    std::unique_lock<std::mutex> lock(g.mutex);
    ++g.started;
    g.cv.notify_all();
    g.cv.wait(lock, [&] { return g.open; });
    g.processed.push_back(job);
    g.cv.notify_all();
  });
  worker.start();
  EXPECT_TRUE(worker.post([](int& j) { j = 1; }));
  {
    std::unique_lock<std::mutex> lock(g.mutex);
    ASSERT_TRUE(g.cv.wait_for(lock, 10s, [&] { return g.started == 1; }));  // job 1 in progress
  }
  EXPECT_TRUE(worker.post([](int& j) { j = 2; }));
  EXPECT_FALSE(worker.post([](int& j) { j = 3; }));  // 2 was still pending: replaced
  {
    std::unique_lock<std::mutex> lock(g.mutex);
    g.open = true;
    g.cv.notify_all();
    ASSERT_TRUE(g.cv.wait_for(lock, 10s, [&] { return g.processed.size() == 2; }));
    EXPECT_EQ(g.processed, (std::vector<int>{1, 3}));
  }
  worker.stop();
}

TEST(LatestWorker, StopWithoutStartAndRestart) {
  std::mutex m;
  std::condition_variable cv;
  int count = 0;
  LatestWorker<int> worker([&](int&) {
    std::lock_guard<std::mutex> lock(m);
    ++count;
    cv.notify_all();
  });
  worker.stop();  // never started: no-op
  worker.start();
  worker.post([](int& j) { j = 0; });
  std::unique_lock<std::mutex> lock(m);
  ASSERT_TRUE(cv.wait_for(lock, 10s, [&] { return count == 1; }));
  lock.unlock();
  worker.stop();
  worker.start();  // lifecycle: deactivate then activate again
  worker.post([](int& j) { j = 0; });
  lock.lock();
  ASSERT_TRUE(cv.wait_for(lock, 10s, [&] { return count == 2; }));
}

}  // namespace
}  // namespace ajar::camera
