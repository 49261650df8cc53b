#include "ajar/runtime/node.hpp"

#include <CLI/CLI.hpp>

#include <csignal>
#include <cstdlib>
#include <iostream>
#include <mutex>

#include "ajar/runtime/log.hpp"
#include "rosgraph_msgs/ClockPubSubTypes.h"

namespace ajar::runtime {
namespace {

// The only process-wide state: the signal flag, written by the handler, watched by a thread that
// wakes the contexts (a signal handler may not lock mutexes).
std::atomic<bool> g_signal_received{false};
std::mutex g_contexts_mutex;
std::condition_variable g_exit_cv;

void on_signal(int) { g_signal_received = true; }

}  // namespace

const char* to_string(LifecycleState s) {
  switch (s) {
    case LifecycleState::kUnconfigured: return "unconfigured";
    case LifecycleState::kInactive: return "inactive";
    case LifecycleState::kActive: return "active";
    case LifecycleState::kFinalized: return "finalized";
  }
  return "?";
}

void install_signal_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

NodeContext::NodeContext(const std::string& deployment_path, const std::string& component_name,
                         int domain_override)
    : deployment_path_(deployment_path),
      deployment_(load_deployment(deployment_path)),
      component_(find_component(deployment_, component_name, deployment_path)),
      log_(ajar::runtime::logger(component_name)) {
  if (const char* r = std::getenv("AJAR_RESTARTS"); r != nullptr && *r != '\0') {
    char* end = nullptr;
    const long n = std::strtol(r, &end, 10);
    if (*end != '\0' || n < 0 || n > 1000000) {
      log_->warn("AJAR_RESTARTS=\"{}\" is not a restart count (set by `ajar launch`): taken as 0", r);
    } else {
      restarts_ = static_cast<int>(n);
    }
  }
  if (restarts_ > 0) log_->warn("restarted by the launch (restart {}): what the previous process knew is lost", restarts_);
  ParticipantOptions options;
  options.domain_id = domain_override >= 0 ? static_cast<uint32_t>(domain_override) : deployment_.domain_id();
  options.qos_file = deployment_.qos_file().empty() ? "" : resolve_path(deployment_.qos_file());
  options.name = component_name;
  options.ownership_strength = component_.ownership_strength();
  // Which host this component is on decides its transports, data sharing and discovery.
  options.network = network_plan(deployment_, component_.host(), deployment_path);
  // A component the launch does not start outlives the ones it does: it shares no memory with
  // them (deployment.proto, Component.external).
  if (component_.external()) options.network.share_memory = false;
  // DDS-Security (deployment.proto, Security): this component authenticates as its own name.
  options.network.security = security_plan(deployment_, component_name, deployment_path);
  if (is_multi_host(deployment_) || options.network.discovery != NetworkPlan::Discovery::kSimple ||
      options.network.security.enabled()) {
    log_->info("on host '{}': {}", component_.host(), options.network.describe());
  }
  participant_ = std::make_unique<Participant>(options);
  if (deployment_.clock() == ajar::config::CLOCK_SIM) {
    auto sim = std::make_unique<SimClock>();
    SimClock* raw = sim.get();
    clock_ = std::move(sim);
    // Before any endpoint: samples carry this component's sim time, and its readers hold what
    // was written at or after its next step until that step has run (ReaderBase::hold).
    participant_->set_sim_time([raw] { return raw->now().time_since_epoch().count(); },
                               [this] { return next_wake_ns(); });
    // The clock is not gated by the lifecycle: time must advance while the node configures.
    clock_reader_ = participant_->make_reader<rosgraph_msgs::msg::ClockPubSubType>(
        topic("clock"), qos_profile("clock", "clock"),
        [this, raw](const rosgraph_msgs::msg::Clock& c) {
          raw->set(from_msg(c.clock()));
          {
            std::lock_guard<std::mutex> lock(first_clock_mutex_);
            first_clock_ = true;
          }
          first_clock_cv_.notify_all();
        });
    // The clock is what the world sends, not work it waits for.
    clock_reader_->set_lockstep_exempt();
    reporter_ = std::make_unique<LockstepReporter>(*participant_, component_name, topic("sim/lockstep"),
                                                   qos_profile("sim/lockstep", "lockstep"),
                                                   [this] { return lockstep_state(); });
    participant_->set_progress_hook([this](bool after_callbacks) { notify_lockstep(after_callbacks); });
  } else {
    clock_ = std::make_unique<WallClock>();
  }
}

void NodeContext::watch_primary() {
  if (component_.standby_for().empty() || standby_) return;
  uint32_t primary_strength = 0;
  for (const auto& c : deployment_.components()) {
    if (c.name() == component_.standby_for()) primary_strength = c.ownership_strength();
  }
  standby_ = std::make_unique<StandbyWatch>(*participant_, name(), component_.standby_for(),
                                            primary_strength + component_.ownership_strength(), log_);
}

NodeContext::~NodeContext() {
  standby_.reset();
  stop_loops();
  participant_->set_progress_hook(nullptr);
  reporter_.reset();
  clock_reader_.reset();
}

void NodeContext::notify_lockstep(bool now) {
  ++generation_;
  if (reporter_) {
    if (now) {
      reporter_->report_now();
    } else {
      reporter_->notify();
    }
  }
  std::function<void()> fn;
  {
    std::lock_guard<std::mutex> lock(listener_mutex_);
    fn = progress_listener_;
  }
  if (fn) fn();
}

void NodeContext::set_progress_listener(std::function<void()> fn) {
  std::lock_guard<std::mutex> lock(listener_mutex_);
  progress_listener_ = std::move(fn);
}

int64_t NodeContext::next_wake_ns() const {
  int64_t wake = kNoWake;
  {
    std::lock_guard<std::mutex> lock(periodic_mutex_);
    for (const auto& p : periodic_) wake = std::min(wake, p->next_ns.load());
  }
  {
    std::lock_guard<std::mutex> lock(timers_mutex_);
    if (!timers_.empty()) wake = std::min(wake, timers_.begin()->first);
  }
  return stopping_ ? kNoWake : wake;
}

LockstepReporter::State NodeContext::lockstep_state() const {
  LockstepReporter::State s;
  s.generation = generation_.load();
  s.active = active_.load();
  s.busy = busy_.load();
  s.next_wake_ns = next_wake_ns();
  return s;
}

NodeContext::LockstepHold::LockstepHold(NodeContext* ctx) : ctx_(ctx) {
  if (ctx_ != nullptr) {
    ++ctx_->generation_;  // before and after the change (notify): see LockstepReporter::snapshot
    ++ctx_->busy_;
    ctx_->notify_lockstep();
  }
}

NodeContext::LockstepHold& NodeContext::LockstepHold::operator=(LockstepHold&& o) noexcept {
  if (this != &o) {
    release();
    ctx_ = o.ctx_;
    o.ctx_ = nullptr;
  }
  return *this;
}

void NodeContext::LockstepHold::release() {
  if (ctx_ == nullptr) return;
  ++ctx_->generation_;
  --ctx_->busy_;
  ctx_->notify_lockstep();
  ctx_ = nullptr;
}

void NodeContext::run_at(Time at, std::function<void()> fn) {
  {
    std::lock_guard<std::mutex> lock(timers_mutex_);
    const int64_t due = at.time_since_epoch().count();
    if (!timers_.empty() && due < timers_.begin()->first) sooner_timer_ = true;
    ++generation_;
    timers_.emplace(due, std::move(fn));
    if (!timers_thread_.joinable()) timers_thread_ = std::thread([this] { run_timers(); });
  }
  timers_cv_.notify_all();
  clock_->poke();
  notify_lockstep();
}

// One thread for every timer: waits for the earliest one's time on the Clock, runs it, reports.
void NodeContext::run_timers() {
  std::unique_lock<std::mutex> lock(timers_mutex_);
  while (!stopping_) {
    if (timers_.empty()) {
      timers_cv_.wait(lock, [&] { return stopping_.load() || !timers_.empty(); });
      continue;
    }
    sooner_timer_ = false;  // under the lock, as run_at sets it
    const int64_t due = timers_.begin()->first;
    if (clock_->now().time_since_epoch().count() < due) {
      lock.unlock();
      // A sooner timer added meanwhile wakes this sleep (the world waits for the earliest).
      const bool ok = clock_->sleep_until(Time(Duration(due)), [this] { return sooner_timer_.load(); });
      lock.lock();
      if (!ok) return;
      continue;
    }
    auto fn = std::move(timers_.begin()->second);
    lock.unlock();
    if (active_) fn();
    lock.lock();
    ++generation_;
    timers_.erase(timers_.begin());
    lock.unlock();
    participant_->release_held();
    notify_lockstep();
    lock.lock();
  }
}

std::string NodeContext::resolve_path(const std::string& relative) const {
  return resolve_relative_to(deployment_path_, relative);
}

std::string NodeContext::topic(const std::string& default_topic) const {
  for (const auto& b : component_.topics()) {
    if (b.name() == default_topic && !b.remap().empty()) return b.remap();
  }
  return default_topic;
}

std::string NodeContext::qos_profile(const std::string& default_topic, const std::string& default_profile) const {
  for (const auto& b : component_.topics()) {
    if (b.name() == default_topic && !b.qos_profile().empty()) return b.qos_profile();
  }
  // Without a QoS file there are no profiles: use Fast DDS defaults.
  return deployment_.qos_file().empty() ? std::string() : default_profile;
}

void NodeContext::add_periodic(const std::string& name, Duration period, PeriodicFn fn) {
  if (period <= Duration::zero()) throw std::invalid_argument("periodic '" + name + "': period must be > 0");
  auto p = std::make_unique<Periodic>();
  p->name = name;
  p->period = period;
  p->fn = std::move(fn);
  p->next_ns = kNoWake;  // set when the loops start
  std::lock_guard<std::mutex> lock(periodic_mutex_);
  periodic_.push_back(std::move(p));
  if (state_ == LifecycleState::kActive) {
    Periodic& ref = *periodic_.back();
    ref.next_ns = (clock_->now() + ref.period).time_since_epoch().count();
    ref.thread = std::thread([this, &ref] { run_periodic(ref); });
    notify_lockstep();
  }
}

void NodeContext::run_periodic(Periodic& p) {
  Time next{Duration(p.next_ns.load())};
  while (!stopping_) {
    if (!clock_->sleep_until(next)) return;
    if (stopping_) return;
    const Time now = clock_->now();
    if (active_) p.fn(now, p.period);
    next += p.period;
    if (!clock_->is_sim() && now - next > p.period) {
      const auto missed = (now - next) / p.period;
      log_->warn("loop '{}' fell {} periods behind wall time; skipping them", p.name, missed);
      next += p.period * missed;
    }
    // After the step and what it published: the report that says "not due" comes after them.
    ++generation_;
    p.next_ns = next.time_since_epoch().count();
    if (clock_->is_sim()) participant_->release_held();
    notify_lockstep();
  }
}

void NodeContext::start_loops() {
  stopping_ = false;
  if (clock_->is_sim() && restarts_ > 0) {
    // A restarted component joins a world that is at sim time t, not 0: its loops start from the
    // world's clock (re-sent while the world waits for it), or they would run every step since
    // 0 first, stamping their samples with times long past. A first start needs no wait: the
    // world is at 0 until every component has reported.
    std::unique_lock<std::mutex> lock(first_clock_mutex_);
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (!first_clock_ && !exit_requested_ && std::chrono::steady_clock::now() < until) {
      first_clock_cv_.wait_for(lock, std::chrono::milliseconds(100));
    }
    if (!first_clock_) log_->warn("restarted, but no clock from the world within 30 s: loops start at sim time 0");
  }
  // Every loop's first time is set before any thread runs, so the first report already says
  // when each is due.
  for (auto& p : periodic_) {
    if (!p->thread.joinable()) p->next_ns = (clock_->now() + p->period).time_since_epoch().count();
  }
  for (auto& p : periodic_) {
    if (!p->thread.joinable()) {
      Periodic& ref = *p;
      p->thread = std::thread([this, &ref] { run_periodic(ref); });
    }
  }
  notify_lockstep();
}

void NodeContext::stop_loops() {
  stopping_ = true;
  clock_->interrupt();
  timers_cv_.notify_all();
  for (auto& p : periodic_) {
    if (p->thread.joinable()) p->thread.join();
  }
  if (timers_thread_.joinable()) timers_thread_.join();
}

void NodeContext::set_state(LifecycleState s) {
  ++generation_;
  state_ = s;
  active_ = s == LifecycleState::kActive;
  log_->debug("lifecycle: {}", to_string(s));
  notify_lockstep();
  if (s != LifecycleState::kActive) return;
  // Samples that arrived while configuring wait in the readers' histories: deliver them now.
  for (auto& weak : readers_) {
    if (auto r = weak.lock()) r->drain();
  }
}

void NodeContext::request_exit(int code) {
  exit_code_ = code;
  exit_requested_ = true;
  g_exit_cv.notify_all();
}

void NodeContext::wait_for_exit() {
  std::unique_lock<std::mutex> lock(g_contexts_mutex);
  // Polling the signal flag at 20 Hz keeps the handler async-signal-safe.
  while (!exit_requested_ && !g_signal_received) {
    g_exit_cv.wait_for(lock, std::chrono::milliseconds(50));
  }
}

bool parse_node_args(int argc, char** argv, NodeArgs& args, int& exit_code) {
  CLI::App app{"ajar component: runs one component of a deployment (started by `ajar launch`)"};
  app.add_option("--deployment", args.deployment, "deployment file (.pbtxt)")->required();
  app.add_option("--component", args.component, "name of this component in the deployment")->required();
  app.add_option("--domain", args.domain, "DDS domain, overriding the deployment's");
  app.add_option("--log-level", args.log_level, "trace, debug, info, warn, error");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    exit_code = app.exit(e) == 0 ? 0 : 2;
    return false;
  }
  return true;
}

int run_node(int argc, char** argv, const NodeFactory& factory) {
  NodeArgs args;
  int code = 0;
  if (!parse_node_args(argc, argv, args, code)) return code;
  set_log_level(args.log_level);
  install_signal_handlers();
  std::unique_ptr<NodeContext> ctx;
  try {
    ctx = std::make_unique<NodeContext>(args.deployment, args.component, args.domain);
  } catch (const ConfigError& e) {
    std::cerr << e.what() << (std::string(e.what()).back() == '\n' ? "" : "\n");
    return 2;
  } catch (const std::exception& e) {
    std::cerr << args.component << ": cannot start: " << e.what() << '\n';
    return 1;
  }
  auto& log = ctx->log();
  std::unique_ptr<Node> node;
  try {
    node = factory(*ctx);  // configure
    ctx->watch_primary();  // a standby: after the node's writers (they are raised at a takeover)
    ctx->set_state(LifecycleState::kInactive);
    node->on_activate();
    ctx->set_state(LifecycleState::kActive);
    ctx->start_loops();
    log.info("active ({} clock, domain {})", ctx->clock().is_sim() ? "sim" : "wall", ctx->participant().domain_id());
    ctx->wait_for_exit();
  } catch (const ConfigError& e) {
    log.error("configuration: {}", e.what());
    return 2;
  } catch (const std::exception& e) {
    log.error("failed: {}", e.what());
    ctx->stop_loops();
    return 1;
  }
  ctx->stop_loops();
  ctx->set_state(LifecycleState::kInactive);
  try {
    node->on_deactivate();
  } catch (const std::exception& e) {
    log.error("on_deactivate failed: {}", e.what());
  }
  node.reset();
  ctx->set_state(LifecycleState::kFinalized);
  const int exit_code = ctx->exit_requested() ? (ctx->exit_code() == 0 ? 0 : 3) : 0;
  log.info("finalized (exit {})", exit_code);
  return exit_code;
}

}  // namespace ajar::runtime
