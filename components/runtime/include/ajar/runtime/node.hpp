// Components: a Node is configured from its deployment entry, then activated; its periodic loops
// run on the deployment's Clock; SIGINT/SIGTERM deactivate and finalize it cleanly.
//
// Lifecycle (as ROS 2 managed nodes): UNCONFIGURED -> (constructor = configure) INACTIVE ->
// on_activate() -> ACTIVE -> on_deactivate() -> INACTIVE -> destructor -> FINALIZED.
// Reader callbacks and periodic loops only run while ACTIVE.
//
// Lockstep: in a CLOCK_SIM deployment the context reports the component's progress on
// `sim/lockstep` (ajar/runtime/lockstep_reporter.hpp): its periodic loops' and timers' next sim
// times, the samples its readers took, jobs held by lockstep_hold(). The emulated world steps past
// sim time t only when every component has done its work for t, so the same world and seed give
// the same run however loaded the machine is.
//
// A component binary is `ajar_<kind> --deployment FILE --component NAME`; exit codes:
//   0 clean stop or task done, 1 runtime failure, 2 bad usage or configuration,
//   3 the node asked to exit with a failure of its task (request_exit(code)).
#pragma once

#include <atomic>
#include <condition_variable>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "ajar/runtime/clock.hpp"
#include "ajar/runtime/config.hpp"
#include "ajar/runtime/lockstep_reporter.hpp"
#include "ajar/runtime/participant.hpp"
#include "ajar/runtime/standby.hpp"
#include "ajar/runtime/time.hpp"

namespace spdlog { class logger; }

namespace ajar::runtime {

enum class LifecycleState { kUnconfigured, kInactive, kActive, kFinalized };
const char* to_string(LifecycleState s);

class NodeContext {
 public:
  /// Builds the context of component `component_name` in the deployment at `deployment_path`:
  /// participant (domain and XML profiles from the deployment), clock, logger.
  /// `domain_override` >= 0 replaces the deployment's domain (tests).
  NodeContext(const std::string& deployment_path, const std::string& component_name,
              int domain_override = -1);
  ~NodeContext();

  const ajar::config::Deployment& deployment() const { return deployment_; }
  const ajar::config::Component& component() const { return component_; }
  const std::string& name() const { return component_.name(); }
  const std::string& deployment_path() const { return deployment_path_; }
  std::string resolve_path(const std::string& relative) const;
  Clock& clock() { return *clock_; }
  spdlog::logger& log() { return *log_; }
  std::shared_ptr<spdlog::logger> logger() { return log_; }
  Participant& participant() { return *participant_; }
  /// How many times `ajar launch` has restarted this component (its restart policy, after a
  /// crash or a kill): the launch passes it in the environment as AJAR_RESTARTS; 0 for a first
  /// start or a component started by hand. A restarted component has lost what it knew (a
  /// planner its task, a monitor what it watched, an F/T driver its tare): it must not act as if
  /// it had not (README "Faults").
  int restarts() const { return restarts_; }

  /// The wire-independent topic name after the deployment's remapping of `default_topic`.
  std::string topic(const std::string& default_topic) const;
  /// The QoS profile for `default_topic`: the deployment's binding, else `default_profile`.
  std::string qos_profile(const std::string& default_topic, const std::string& default_profile) const;

  template <class PubSubT>
  std::shared_ptr<Writer<PubSubT>> make_writer(const std::string& default_topic,
                                               const std::string& default_profile) {
    return participant_->make_writer<PubSubT>(topic(default_topic), qos_profile(default_topic, default_profile));
  }
  template <class PubSubT>
  std::shared_ptr<Reader<PubSubT>> make_reader(const std::string& default_topic,
                                               const std::string& default_profile,
                                               typename Reader<PubSubT>::Callback callback) {
    auto r = participant_->make_reader<PubSubT>(topic(default_topic), qos_profile(default_topic, default_profile),
                                                std::move(callback), &active_);
    readers_.push_back(r);
    return r;
  }
  void on_deadline_missed(const std::shared_ptr<ReaderBase>& r, std::function<void()> fn) {
    r->on_deadline_missed(std::move(fn));
  }
  void on_liveliness_lost(const std::shared_ptr<ReaderBase>& r, std::function<void()> fn) {
    r->on_liveliness_changed([fn = std::move(fn)](bool lost) { if (lost) fn(); });
  }

  using PeriodicFn = std::function<void(Time now, Duration period)>;
  /// Runs `fn` every `period` of the Clock while the node is active, on a thread of its own.
  /// On sim time a loop that falls behind catches up step by step (lockstep determinism); on wall
  /// time it skips missed periods and logs how many.
  void add_periodic(const std::string& name, Duration period, PeriodicFn fn);

  /// Runs `fn` once when the Clock reaches `at` (on the timers' thread), while the node is active.
  /// On sim time the world does not step past `at` before it has run: a result computed now but
  /// due later (perception's fixed sim-time latency) goes out at the same sim time on every run.
  void run_at(Time at, std::function<void()> fn);

  /// Work in flight on a component's own thread (a worker fed by a callback): while a hold lives,
  /// the world does not step (lockstep), so what the worker publishes comes at the same sim time
  /// on every run. Free on wall time.
  class LockstepHold {
   public:
    LockstepHold() = default;
    explicit LockstepHold(NodeContext* ctx);
    LockstepHold(LockstepHold&& o) noexcept : ctx_(o.ctx_) { o.ctx_ = nullptr; }
    LockstepHold& operator=(LockstepHold&& o) noexcept;
    ~LockstepHold() { release(); }
    void release();

   private:
    NodeContext* ctx_ = nullptr;
  };
  LockstepHold lockstep_hold() { return LockstepHold(this); }
  /// The lockstep reporter, or nullptr on wall time.
  LockstepReporter* lockstep_reporter() { return reporter_.get(); }
  /// Also called (on the thread where it happened, often a DDS listener: note it and return)
  /// whenever this component's progress changes; the lockstep world wakes its stepper with it.
  /// nullptr removes it.
  void set_progress_listener(std::function<void()> fn);

  /// Ends the component with `code` (0 = success): the node is deactivated and destroyed.
  void request_exit(int code);
  bool exit_requested() const { return exit_requested_.load(); }
  int exit_code() const { return exit_code_.load(); }
  bool active() const { return active_.load(); }
  LifecycleState state() const { return state_.load(); }

  // Used by run_node.
  /// A standby (deployment standby_for): watches the launch for its primary's end and then takes
  /// over (standby.hpp). Called once the node's writers exist; nothing for other components.
  void watch_primary();
  void set_state(LifecycleState s);
  void start_loops();
  void stop_loops();
  /// Blocks until a signal or request_exit().
  void wait_for_exit();

 private:
  struct Periodic {
    std::string name;
    Duration period;
    PeriodicFn fn;
    std::atomic<int64_t> next_ns{0};  // the Clock time of its next step
    std::thread thread;
  };
  void run_periodic(Periodic& p);
  void run_timers();
  /// `now`: report on this thread (it may write to DDS); else on the reporter's thread.
  void notify_lockstep(bool now = true);
  LockstepReporter::State lockstep_state() const;
  int64_t next_wake_ns() const;  // earliest periodic step or timer [ns], kNoWake when none

  std::string deployment_path_;
  ajar::config::Deployment deployment_;
  ajar::config::Component component_;
  std::shared_ptr<spdlog::logger> log_;
  int restarts_ = 0;
  std::unique_ptr<Clock> clock_;
  std::unique_ptr<Participant> participant_;
  std::shared_ptr<ReaderBase> clock_reader_;
  std::mutex first_clock_mutex_;        // a restarted component waits for the world's clock
  std::condition_variable first_clock_cv_;
  bool first_clock_ = false;
  std::vector<std::weak_ptr<ReaderBase>> readers_;  // drained when the node becomes active
  mutable std::mutex periodic_mutex_;  // the vector (the reporter's thread reads it)
  std::vector<std::unique_ptr<Periodic>> periodic_;
  mutable std::mutex timers_mutex_;
  std::condition_variable timers_cv_;
  std::multimap<int64_t, std::function<void()>> timers_;  // due time [ns] -> fn
  std::atomic<bool> sooner_timer_{false};  // run_at added one before the earliest being waited for
  std::thread timers_thread_;
  std::atomic<uint32_t> busy_{0};
  std::atomic<uint64_t> generation_{0};  // bumped by every change of what lockstep_state() says
  std::unique_ptr<LockstepReporter> reporter_;  // after participant_: destroyed before it
  std::unique_ptr<StandbyWatch> standby_;
  std::mutex listener_mutex_;
  std::function<void()> progress_listener_;
  std::atomic<bool> active_{false};
  std::atomic<bool> stopping_{false};
  std::atomic<bool> exit_requested_{false};
  std::atomic<int> exit_code_{0};
  std::atomic<LifecycleState> state_{LifecycleState::kUnconfigured};
};

class Node {
 public:
  explicit Node(NodeContext& ctx) : ctx_(ctx) {}
  virtual ~Node() = default;
  virtual void on_activate() {}
  virtual void on_deactivate() {}

 protected:
  NodeContext& ctx_;
};

struct NodeArgs {
  std::string deployment;
  std::string component;
  int domain = -1;
  std::string log_level = "info";
};

/// Parses `--deployment FILE --component NAME [--domain N] [--log-level L]`. Returns false (and
/// sets exit_code) when the process should exit at once (help, usage error).
bool parse_node_args(int argc, char** argv, NodeArgs& args, int& exit_code);

/// Installs SIGINT/SIGTERM handlers that wake wait_for_exit() of every context.
void install_signal_handlers();

using NodeFactory = std::function<std::unique_ptr<Node>(NodeContext&)>;
int run_node(int argc, char** argv, const NodeFactory& factory);

template <class NodeT>
int run_node(int argc, char** argv) {
  return run_node(argc, argv, [](NodeContext& ctx) { return std::make_unique<NodeT>(ctx); });
}

}  // namespace ajar::runtime
