#include "sim_node.hpp"

#include <cmath>

#include <spdlog/spdlog.h>

#include "ajar/sim/world_file.hpp"
#include "kinect_publisher.hpp"

namespace ajar::sim {
namespace {

uint64_t every(double rate_hz, double dt) {
  return std::max<uint64_t>(1, static_cast<uint64_t>(std::llround(1.0 / (rate_hz * dt))));
}

/// ajar::runtime::to_msg without constructing a message (see the header on constructors).
void set_stamp(builtin_interfaces::msg::Time& m, ajar::runtime::Time t) {
  const int64_t ns = t.time_since_epoch().count();
  m.sec(static_cast<int32_t>(ns / 1000000000));
  m.nanosec(static_cast<uint32_t>(ns % 1000000000));
}

}  // namespace

SimNode::SimNode(ajar::runtime::NodeContext& ctx) : Node(ctx) {
  const auto& c = ctx.component();
  if (!c.has_sim()) throw ajar::runtime::ConfigError(ctx.name() + ": kind 'sim' needs a `sim { world: ... }` block");
  params_ = c.sim();
  if (params_.world().empty()) {
    throw ajar::runtime::ConfigError(ctx.name() + ": sim.world: empty (name a world file, e.g. ../hw_emulators/worlds/default.pbtxt)");
  }
  World::Options options;
  options.seed = params_.seed() == 0 ? 1 : params_.seed();
  try {
    world_ = World::load(ctx.resolve_path(params_.world()), options, params_.overrides());
  } catch (const WorldError& e) {
    throw ajar::runtime::ConfigError(ctx.name() + ": " + e.what());
  }
  const auto& w = world_->config();
  const double dt = world_->timestep();
  tactile_every_ = every(w.tactile_rate_hz(), dt);
  gripper_every_ = every(w.gripper_rate_hz(), dt);
  truth_every_ = every(w.truth_rate_hz(), dt);
  kinect_every_ = every(w.kinect().rate_hz(), dt);
  clock_every_ = params_.clock_every_steps();  // 0: only when a component is due
  max_rtf_ = std::max(0.0, params_.lockstep_max_real_time_factor());
  lockstep_timeout_ = params_.lockstep_timeout() > 0 ? params_.lockstep_timeout() : 60.0;

  arm_state_ = ctx.make_writer<device::msg::ArmStatePubSubType>("hw/arm/state", "control_fast");
  ft_ = ctx.make_writer<device::msg::RawWrenchPubSubType>("hw/ft/raw", "sensor_1khz");
  tactile_ = ctx.make_writer<device::msg::TactileRawPubSubType>("hw/tactile/raw", "sensor");
  gripper_state_ = ctx.make_writer<device::msg::GripperStatePubSubType>("hw/gripper/state", "sensor");
  truth_ = ctx.make_writer<ajar::msg::SimTruthPubSubType>("sim/truth", "sensor");
  if (params_.lockstep()) {
    clock_ = ctx.make_writer<rosgraph_msgs::msg::ClockPubSubType>("clock", "clock_fast");
    clock_->set_lockstep_exempt();
    barrier_ = std::make_unique<LockstepBarrier>(lockstep_components());
    reports_ = ctx.make_reader<ajar::msg::LockstepReportPubSubType>(
        "sim/lockstep", "lockstep", [this](const ajar::msg::LockstepReport& m) { on_lockstep_report(m); });
    reports_->set_lockstep_exempt();
    // `ajar swap` (launch/events SWAP): whom the world waits for changes. Not in the lockstep:
    // the launch is no member.
    launch_events_ = ctx.make_reader<ajar::msg::LaunchEventPubSubType>(
        ajar::runtime::kLaunchEventsTopic, "event", [this](const ajar::msg::LaunchEvent& e) { on_launch_event(e); });
    launch_events_->set_lockstep_exempt();
    ctx.set_progress_listener([this] { wake_stepper(); });
    // The world judges the reports; it does not wait for itself (its own endpoints are read
    // directly), and a report written inside its own publications would only cost time.
    if (auto* reporter = ctx.lockstep_reporter()) reporter->disable();
  }

  torque_cmd_ = ctx.make_reader<device::msg::ArmTorqueCommandPubSubType>(
      "hw/arm/torque_cmd", "control_fast", [this](const device::msg::ArmTorqueCommand& m) { on_torque_command(m); });
  gripper_cmd_ = ctx.make_reader<device::msg::GripperCommandPubSubType>(
      "hw/gripper/cmd", "command", [this](const device::msg::GripperCommand& m) {
        GripperCommandSpec g;
        g.mode = m.mode() == device::msg::GripperCommand_Constants::FORCE ? GripperCommandSpec::kForce
                                                                          : GripperCommandSpec::kPosition;
        g.width = m.width();
        g.speed = m.speed();
        g.max_force = m.max_force();
        std::lock_guard<std::mutex> lock(mutex_);
        gripper_pending_ = g;
      });
  if (world_->robot().has_base()) {
    base_cmd_ = ctx.make_reader<device::msg::BaseVelocityPubSubType>(
        "hw/base/cmd_vel", "command", [this](const device::msg::BaseVelocity& m) {
          std::lock_guard<std::mutex> lock(mutex_);
          base_pending_ = std::array<double, 3>{m.vx(), m.vy(), m.wz()};
        });
  }
  if (w.kinect().renderer() != ajar::config::RENDER_OFF) {
    kinect_ = std::make_unique<KinectPublisher>(ctx, *world_, params_.lockstep(), options.seed);
  }
  ctx.log().info("world '{}' ({}), {} mode, step {} ms, Kinect {}", w.name(), params_.world(),
                 params_.lockstep() ? "lockstep" : "real-time", dt * 1e3, kinect_ ? kinect_->backend() : "off");
  if (barrier_) {
    std::string names;
    for (const auto& n : barrier_->components()) names += (names.empty() ? "" : ", ") + n;
    ctx.log().info("lockstep with: {}", names.empty() ? "(no other component)" : names);
  }
}

std::vector<std::string> SimNode::lockstep_components() const {
  std::vector<std::string> names(params_.lockstep_components().begin(), params_.lockstep_components().end());
  if (!names.empty()) return names;
  for (const auto& c : ctx_.deployment().components()) {
    // A spare is not running until `ajar swap` starts it in another's place (on_launch_event).
    if (c.name() == ctx_.name() || c.outside_lockstep() || c.spare()) continue;
    names.push_back(c.name());
  }
  return names;
}

SimNode::~SimNode() {
  ctx_.set_progress_listener(nullptr);
  on_deactivate();
  // The readers' callbacks use mutex_ and world_: delete the DDS readers (which waits for a
  // callback in progress) before those members go.
  torque_cmd_.reset();
  gripper_cmd_.reset();
  base_cmd_.reset();
  reports_.reset();
}

void SimNode::on_activate() {
  stop_ = false;
  if (physics_.joinable()) return;
  if (params_.lockstep()) {
    physics_ = std::thread([this] { run_lockstep(); });
  } else {
    physics_ = std::thread([this] { run_real_time(); });
  }
}

void SimNode::on_deactivate() {
  {
    // Under the mutex: a torque command being applied finishes its step first.
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_stepper();
  if (physics_.joinable()) physics_.join();
}

ajar::runtime::Time SimNode::sim_stamp() const {
  return ajar::runtime::Time(ajar::runtime::Duration(static_cast<int64_t>(world_->step_count()) *
                                                     std::llround(world_->timestep() * 1e9)));
}

void SimNode::apply_pending_commands_locked() {
  if (gripper_pending_) world_->set_gripper_command(*gripper_pending_);
  if (base_pending_) world_->set_base_velocity((*base_pending_)[0], (*base_pending_)[1], (*base_pending_)[2]);
  gripper_pending_.reset();
  base_pending_.reset();
}

void SimNode::publish_state(const builtin_interfaces::msg::Time& t, uint64_t k) {
  const ArmReading a = world_->arm();
  device::msg::ArmState& s = state_msg_;
  s.stamp(t);
  s.step(k);
  for (int i = 0; i < 7; ++i) {
    s.q()[i] = a.q[i];
    s.qdot()[i] = a.qdot[i];
    s.tau()[i] = a.tau[i];
  }
  for (int i = 0; i < 3; ++i) s.base_pose()[i] = a.base[i];
  s.has_base(world_->robot().has_base());
  arm_state_->publish(s);
}

void SimNode::publish_samples(ajar::runtime::Time stamp) {
  const uint64_t k = world_->step_count();
  builtin_interfaces::msg::Time& t = clock_msg_.clock();  // reused: no message constructed
  set_stamp(t, stamp);
  publish_state(t, k);
  {
    const Wrench f = world_->ft();
    device::msg::RawWrench& r = ft_msg_;
    r.stamp(t);
    r.sequence_number(ft_seq_++);
    for (int i = 0; i < 3; ++i) {
      r.force_S()[i] = f.force[i];
      r.torque_S()[i] = f.torque[i];
    }
    ft_->publish(r);
  }
  if (k % tactile_every_ == 0) {
    device::msg::TactileRaw r;
    r.stamp(t);
    r.sequence_number(tactile_seq_++);
    r.counts() = world_->tactile();
    tactile_->publish(r);
  }
  if (k % gripper_every_ == 0) {
    const GripperReading g = world_->gripper();
    device::msg::GripperState s;
    s.stamp(t);
    s.width(g.width);
    s.velocity(g.velocity);
    s.force(g.force);
    gripper_state_->publish(s);
  }
  if (k % truth_every_ == 0) {
    const Truth tr = world_->truth();
    ajar::msg::SimTruth s;
    s.header().stamp(t);
    s.header().frame_id("world");
    s.step(k);
    s.door_angle(tr.is_drawer ? 0.0 : tr.fixture_position);
    s.drawer_travel(tr.is_drawer ? tr.fixture_position : 0.0);
    s.latch_angle(tr.latch_angle);
    s.latched(tr.latched);
    s.gripper_contacts(tr.gripper_contacts);
    s.handle_contact_force(tr.handle_contact_force);
    truth_->publish(s);
  }
  if (kinect_ && k % kinect_every_ == 0) {
    if (params_.lockstep()) kinect_->publish_pending();  // the frame exposed one period ago
    kinect_->expose(world_->qpos(), stamp);
  }
}

// Its own lock, never mutex_: the stepper holds mutex_ while it publishes, and Fast DDS delivers a
// sample to this process's own readers inside the write, whose progress then calls this.
void SimNode::wake_stepper() {
  {
    std::lock_guard<std::mutex> lock(events_mutex_);
    ++events_;
  }
  events_cv_.notify_all();
}

// Lockstep: the answer to the state of the current step (the world steps on its own thread).
void SimNode::on_torque_command(const device::msg::ArmTorqueCommand& m) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    torque_ = m;
    torque_received_ = std::chrono::steady_clock::now();
    if (params_.lockstep() && half_ == Half::kSamples && m.step() == world_->step_count()) answered_step_ = true;
  }
  if (params_.lockstep()) wake_stepper();
}

void SimNode::on_launch_event(const ajar::msg::LaunchEvent& e) {
  if (e.kind() != ajar::msg::LaunchEvent_Constants::SWAP) return;
  bool replaced = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    replaced = barrier_->replace(e.name().to_string(), e.other().to_string());
  }
  if (replaced) {
    ctx_.log().warn("lockstep: {} swapped for {} at sim time {:.3f} s: the world waits for {} from now on",
                    e.name().to_string(), e.other().to_string(), ajar::runtime::to_seconds(sim_stamp()), e.other().to_string());
  }
  wake_stepper();
}

void SimNode::on_lockstep_report(const ajar::msg::LockstepReport& m) {
  ajar::runtime::ComponentProgress p;
  p.component = m.name();
  p.active = m.active();
  p.next_wake_ns = m.next_wake_ns();
  p.busy = m.busy();
  auto guid = [](const std::array<uint8_t, 16>& g) {
    ajar::runtime::Guid out;
    std::copy(g.begin(), g.end(), out.begin());
    return out;
  };
  p.endpoints.writers.reserve(m.writers().size());
  for (const auto& w : m.writers()) {
    ajar::runtime::WriterProgress out;
    out.topic = w.topic();
    out.guid = guid(w.guid());
    out.written = w.written();
    out.ownership_strength = w.ownership_strength();
    for (const auto& r : w.readers()) out.matched_readers.emplace_back(guid(r.guid()), r.count());
    p.endpoints.writers.push_back(std::move(out));
  }
  p.endpoints.readers.reserve(m.readers().size());
  for (const auto& r : m.readers()) {
    ajar::runtime::ReaderProgress out;
    out.topic = r.topic();
    out.guid = guid(r.guid());
    for (const auto& w : r.writers()) out.matched_writers.emplace_back(guid(w.guid()), w.count());
    p.endpoints.readers.push_back(std::move(out));
  }
  // Which process reports: the GUID prefix of its endpoints (one participant per process).
  std::array<uint8_t, 12> process{};
  const ajar::runtime::Guid* any = !p.endpoints.writers.empty()   ? &p.endpoints.writers.front().guid
                                   : !p.endpoints.readers.empty() ? &p.endpoints.readers.front().guid
                                                                  : nullptr;
  if (any != nullptr) std::copy(any->begin(), any->begin() + 12, process.begin());
  bool first = false, rejoined = false;
  double gone_s = 0, at_s = 0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    first = reported_.insert(p.component).second;
    const auto now = std::chrono::steady_clock::now();
    if (any != nullptr) {
      auto it = processes_.find(p.component);
      if (it != processes_.end() && it->second.prefix != process) {
        // A new process of a member (restarted by its launch): its report replaces the old one in
        // the barrier, which waited for the old process since it died (the world paused).
        rejoined = true;
        gone_s = std::chrono::duration<double>(now - it->second.last_report).count();
        at_s = ajar::runtime::to_seconds(sim_stamp());
      }
      processes_[p.component] = {process, now};
    }
    const auto outranked_before = barrier_->outranked();
    if (!barrier_->update(std::move(p))) return;
    const auto outranked_now = barrier_->outranked();
    if (outranked_now != outranked_before) {
      // A standby took over (README "Swapping components and standby drivers").
      std::string names;
      for (const auto& n : outranked_now) names += (names.empty() ? "" : ", ") + n;
      ctx_.log().warn("lockstep: outranked (not waited for) at sim time {:.3f} s: {}", ajar::runtime::to_seconds(sim_stamp()),
                      names.empty() ? "none" : names);
    }
  }
  if (first) ctx_.log().info("lockstep: {} reports", m.name());
  if (rejoined) {
    ctx_.log().warn("lockstep: {} rejoined as a new process at sim time {:.3f} s, {:.2f} s (wall) after the "
                    "last report of the old one; the world waited for it",
                    m.name(), at_s, gone_s);
  }
  wake_stepper();
}

// The clock of the current step, when a component's step or timer is due (it wakes every
// sim-time component, so not on every step), every clock_every_ steps, or `always`.
void SimNode::publish_clock_locked(bool always) {
  const auto stamp = sim_stamp();
  const uint64_t k = world_->step_count();
  const bool due = barrier_->earliest_wake() <= stamp.time_since_epoch().count();
  if (!always && !due && (clock_every_ == 0 || k % clock_every_ != 0)) return;
  set_stamp(clock_msg_.clock(), stamp);
  clock_->publish(clock_msg_);
  clock_sent_step_ = k;
  clock_sent_ = stamp;
}

// The last clock again, for a best-effort reader that may have missed it (never a newer time).
void SimNode::resend_clock_locked() {
  if (clock_sent_step_ == UINT64_MAX) return;
  set_stamp(clock_msg_.clock(), clock_sent_);
  clock_->publish(clock_msg_);
}

// One half step (see the header), when the barrier lets it.
bool SimNode::advance_locked() {
  const auto stamp = sim_stamp();
  const int64_t t = stamp.time_since_epoch().count();
  const auto world_endpoints = ctx_.participant().progress();
  if (half_ == Half::kClock) {
    if (!barrier_->ready(t, world_endpoints, true)) {
      // A component that became due at t after the step began (a timer set meanwhile) needs it.
      if (clock_sent_step_ != world_->step_count() && barrier_->earliest_wake() <= t) publish_clock_locked(true);
      return false;
    }
    half_ = Half::kSamples;
    answered_step_ = torque_ && torque_->step() == world_->step_count();
    publish_samples(stamp);
    return true;
  }
  if (!answered_step_ || !barrier_->ready(t, world_endpoints, false)) return false;
  std::array<double, 7> tau;
  for (int i = 0; i < 7; ++i) tau[i] = torque_->tau()[i];
  world_->set_arm_torque(tau);
  apply_pending_commands_locked();
  world_->step();
  ++answered_;
  answered_step_ = false;
  half_ = Half::kClock;
  if (max_rtf_ > 0) {
    // Paced: sim time since the first step may not run ahead of max_rtf_ times the wall time.
    const auto due = lockstep_start_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                           std::chrono::duration<double>(answered_ * world_->timestep() / max_rtf_));
    if (due > std::chrono::steady_clock::now()) std::this_thread::sleep_until(due);
  }
  publish_clock_locked(false);
  return true;
}

// Lockstep: the stepping thread. Publishes the clock of the current step, then takes half steps
// whenever something arrives and the barrier lets it. A state (and clock) unanswered for
// resend_after_ms is published again; no progress for lockstep_timeout ends the run, naming
// whom the world waits for.
void SimNode::run_lockstep() {
  using steady = std::chrono::steady_clock;
  const auto resend = std::chrono::duration_cast<steady::duration>(
      std::chrono::duration<double, std::milli>(params_.resend_after_ms() > 0 ? params_.resend_after_ms() : 100.0));
  const auto timeout = std::chrono::duration_cast<steady::duration>(std::chrono::duration<double>(lockstep_timeout_));
  auto last_progress = steady::now();
  auto last_resend = last_progress;
  auto last_log = last_progress;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (stop_) return;
    lockstep_start_ = steady::now() - std::chrono::duration_cast<steady::duration>(std::chrono::duration<double>(
                                          max_rtf_ > 0 ? answered_ * world_->timestep() / max_rtf_ : 0.0));
    // The step a (re-)activation starts at: its clock first.
    half_ = Half::kClock;
    publish_clock_locked(true);
  }
  while (!stop_) {
    uint64_t seen;
    {
      std::lock_guard<std::mutex> events(events_mutex_);
      seen = events_;  // before trying: what arrives while we try wakes the wait below at once
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      bool moved = false;
      while (!stop_ && advance_locked()) moved = true;
      if (stop_) break;
      const auto now = steady::now();
      if (moved) {
        last_progress = last_resend = now;
      } else if (now - last_progress > timeout) {
        const auto why = barrier_->waiting_for(sim_stamp().time_since_epoch().count(), ctx_.participant().progress(),
                                               half_ == Half::kClock);
        std::string text;
        for (const auto& w : why) text += "\n  " + w;
        if (half_ == Half::kSamples && !answered_step_) {
          text += "\n  arm driver: no hw/arm/torque_cmd for step " + std::to_string(world_->step_count());
        }
        ctx_.log().error("lockstep: no progress for {:.0f} s (wall) at sim time {:.3f} s, step {}; waiting for:{}",
                         lockstep_timeout_, ajar::runtime::to_seconds(sim_stamp()), world_->step_count(), text);
        ctx_.request_exit(1);
        break;
      } else if (now - last_resend > resend) {
        // A best-effort reader may have missed the clock or the state: send them again (the same
        // time twice is no step back; the arm answers a state once per step).
        last_resend = now;
        resend_clock_locked();
        if (half_ == Half::kSamples && !answered_step_) {
          // The very sample of this step again, not a new reading: world_->arm() draws encoder
          // noise, and a reading per resend moved the noise stream by as many draws as the wall
          // clock caused resends (LockstepDeterminism parted under load 40, 2026-12-21).
          arm_state_->publish(state_msg_);
        }
        if (now - last_log > std::chrono::seconds(5)) {
          last_log = now;
          const auto why = barrier_->waiting_for(sim_stamp().time_since_epoch().count(),
                                                 ctx_.participant().progress(), half_ == Half::kClock);
          ctx_.log().info("lockstep: waiting at sim time {:.3f} s for {}{} ({} report writers matched)",
                          ajar::runtime::to_seconds(sim_stamp()),
                          why.empty() ? std::string("hw/arm/torque_cmd") : why.front(),
                          why.size() > 1 ? " (and " + std::to_string(why.size() - 1) + " more)" : "",
                          reports_->matched());
        }
      }
    }
    std::unique_lock<std::mutex> events(events_mutex_);
    events_cv_.wait_for(events, resend, [&] { return stop_.load() || events_ != seen; });
  }
}

void SimNode::run_real_time() {
  using clock = std::chrono::steady_clock;
  const double dt = world_->timestep();
  const double rtf = params_.real_time_factor() > 0 ? params_.real_time_factor() : 1.0;
  const auto timeout = std::chrono::duration<double, std::milli>(params_.command_timeout_ms() > 0 ? params_.command_timeout_ms() : 100.0);
  const auto start = clock::now();
  const uint64_t first = world_->step_count();
  while (!stop_) {
    const uint64_t k = world_->step_count();
    // Real time: pace by the wall clock; stamps from the deployment's clock (wall).
    std::this_thread::sleep_until(start + std::chrono::duration_cast<clock::duration>(
                                              std::chrono::duration<double>((k - first) * dt / rtf)));
    publish_samples(ctx_.clock().now());
    std::lock_guard<std::mutex> lock(mutex_);
    const bool fresh = torque_ && clock::now() - torque_received_ < timeout;
    if (fresh) {
      std::array<double, 7> tau;
      for (int i = 0; i < 7; ++i) tau[i] = torque_->tau()[i];
      world_->set_arm_torque(tau);
      warned_stale_ = false;
    } else {
      // No (recent) command: zero torque would drop the arm, so hold it with gravity
      // compensation from MuJoCo's qfrc_bias, as a driver-less arm on its brakes.
      world_->set_arm_torque(world_->gravity_compensation());
      if (torque_ && !warned_stale_) {
        ctx_.log().warn("hw/arm/torque_cmd silent for {} ms: holding the arm by gravity compensation", timeout.count());
        warned_stale_ = true;
      }
    }
    apply_pending_commands_locked();
    world_->step();
  }
}

}  // namespace ajar::sim
