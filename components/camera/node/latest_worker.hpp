#pragma once
// A worker thread that processes the latest job handed to it and drops older ones it had no time
// for. The camera publishes camera/frame on the source's thread (a DDS listener: it must return
// quickly, or data-shared frames are overwritten before they are read) and leaves the scan and the
// 4.9 MB cloud to workers; a slow cloud then skips frames instead of delaying camera/frame.
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>
#include <utility>

namespace ajar::camera {

template <class Job>
class LatestWorker {
 public:
  using Process = std::function<void(Job&)>;
  explicit LatestWorker(Process process) : process_(std::move(process)) {}
  ~LatestWorker() { stop(); }
  LatestWorker(const LatestWorker&) = delete;
  LatestWorker& operator=(const LatestWorker&) = delete;

  void start() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (thread_.joinable()) return;
    stopping_ = false;
    thread_ = std::thread([this] { run(); });
  }

  // Stops after the job in progress; a pending job is dropped.
  void stop() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stopping_ = true;
      has_pending_ = false;
      pending_ = Job();  // what it holds (a lockstep hold) goes now
    }
    cv_.notify_all();
    if (thread_.joinable()) thread_.join();
  }

  // Fills the pending slot with `fill(Job&)` (replacing a job not started yet) and wakes the worker.
  // The slot's buffers are reused, so steady state allocates nothing. Returns false when a pending
  // job was replaced (dropped).
  template <class Fill>
  bool post(Fill&& fill) {
    bool replaced;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      replaced = has_pending_;
      fill(pending_);
      has_pending_ = true;
    }
    cv_.notify_one();
    return !replaced;
  }

 private:
  void run() {
    std::unique_lock<std::mutex> lock(mutex_);
    while (true) {
      cv_.wait(lock, [this] { return stopping_ || has_pending_; });
      if (stopping_) return;
      std::swap(pending_, working_);
      has_pending_ = false;
      lock.unlock();
      process_(working_);
      lock.lock();
    }
  }

  Process process_;
  std::mutex mutex_;
  std::condition_variable cv_;
  Job pending_;
  Job working_;
  bool has_pending_ = false;
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace ajar::camera
