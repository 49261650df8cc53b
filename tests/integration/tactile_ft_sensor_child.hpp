// Test support for the tactile and ft_sensor integration tests: start a driver binary as a
// separate process (its output in a log file for the failure message), stop it with SIGTERM and
// wait for its exit code with a timeout, without sleeping (a thread blocks in waitpid).
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <fstream>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace ajar::test {

class ChildProcess {
 public:
  ChildProcess(const std::vector<std::string>& args, const std::string& log_path) : log_path_(log_path) {
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
    if (posix_spawn(&pid_, argv[0], &actions, nullptr, argv.data(), environ) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&actions);
    if (pid_ > 0) {
      waiter_ = std::thread([this] {
        int status = 0;
        while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
        }
        std::lock_guard<std::mutex> lock(mutex_);
        exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
        exited_ = true;
        cv_.notify_all();
      });
    }
  }

  ~ChildProcess() {
    if (pid_ > 0 && !wait_for_exit(std::chrono::milliseconds(0))) {
      kill(pid_, SIGKILL);
      wait_for_exit(std::chrono::seconds(10));
    }
    if (waiter_.joinable()) waiter_.join();
  }

  bool started() const { return pid_ > 0; }
  pid_t pid() const { return pid_; }

  // True when the process has exited within `timeout`.
  bool wait_for_exit(std::chrono::milliseconds timeout) {
    std::unique_lock<std::mutex> lock(mutex_);
    return cv_.wait_for(lock, timeout, [this] { return exited_; });
  }

  // SIGTERM, then the exit code (negative: killed by that signal; -1000: did not exit in time).
  int stop(std::chrono::milliseconds timeout) {
    if (pid_ <= 0) return -1000;
    if (!wait_for_exit(std::chrono::milliseconds(0))) kill(pid_, SIGTERM);
    if (!wait_for_exit(timeout)) return -1000;
    return exit_code();
  }

  // SIGKILL, as a crash or `kill -9` ends it: no destructor runs, so its shared-memory segments
  // and ports are left behind for the next run on the domain. The signal, negated, once it died.
  int kill_now(std::chrono::milliseconds timeout) {
    if (pid_ <= 0) return -1000;
    if (!wait_for_exit(std::chrono::milliseconds(0))) kill(pid_, SIGKILL);
    if (!wait_for_exit(timeout)) return -1000;
    return exit_code();
  }

  int exit_code() {
    std::lock_guard<std::mutex> lock(mutex_);
    return exit_code_;
  }

  std::string log() const {
    std::ifstream in(log_path_);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }

 private:
  std::string log_path_;
  pid_t pid_ = -1;
  std::thread waiter_;
  std::mutex mutex_;
  std::condition_variable cv_;
  bool exited_ = false;
  int exit_code_ = -1000;
};

// Latest sample of a topic, handed from a DDS listener thread to the test thread.
template <class Msg>
class Latest {
 public:
  void set(const Msg& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    msg_ = m;
    ++count_;
    cv_.notify_all();
  }
  // Waits until `pred(latest)` holds; false on timeout.
  template <class Pred>
  bool wait_for(std::chrono::milliseconds timeout, Pred pred) {
    std::unique_lock<std::mutex> lock(mutex_);
    return cv_.wait_for(lock, timeout, [&] { return count_ > 0 && pred(msg_); });
  }
  Msg get() {
    std::lock_guard<std::mutex> lock(mutex_);
    return msg_;
  }
  size_t count() {
    std::lock_guard<std::mutex> lock(mutex_);
    return count_;
  }

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  Msg msg_;
  size_t count_ = 0;
};

}  // namespace ajar::test
