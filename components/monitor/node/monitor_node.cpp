#include "monitor_node.hpp"

#include <cmath>

#include <spdlog/spdlog.h>

#include "ajar/task/vocabulary_idl.hpp"
#include "convert.hpp"

namespace ajar::monitor {
MonitorNode::MonitorNode(runtime::NodeContext& ctx) : runtime::Node(ctx) {
  MonitorSettings s;
  std::string error;
  if (!resolve_settings(ctx.component().monitor(), s, error))
    throw runtime::ConfigError(ctx.deployment_path() + ": component '" + ctx.name() + "': " + error);
  monitor_ = std::make_unique<Monitor>(s);

  event_writer_ = ctx.make_writer<ajar::msg::SemanticEventPubSubType>("task/event", "event");
  status_reader_ = ctx.make_reader<ajar::msg::TaskStatusPubSubType>(
      "task/status", "state", [this](const ajar::msg::TaskStatus& m) {
        std::lock_guard<std::mutex> lock(mutex_);
        status_ = from_msg(m);
      });
  tactile_reader_ = ctx.make_reader<ajar::msg::TactileFeaturesPubSubType>(
      "tactile/features", "sensor", [this](const ajar::msg::TactileFeatures& f) {
        const double t = now_s();
        std::lock_guard<std::mutex> lock(mutex_);
        force_a_ = f.total_force_a();
        force_b_ = f.total_force_b();
        last_tactile_ = t;
        tactile_missed_ = false;
      });
  wrench_reader_ = ctx.make_reader<geometry_msgs::msg::WrenchStampedPubSubType>(
      "ft/wrench_world", "sensor_1khz_owned", [this](const geometry_msgs::msg::WrenchStamped& w) {
        const double t = now_s();
        const auto& f = w.wrench().force();
        const double n = std::sqrt(f.x() * f.x() + f.y() * f.y() + f.z() * f.z());
        std::lock_guard<std::mutex> lock(mutex_);
        force_ = n;
        force_peak_ = std::max(force_peak_, n);
        last_wrench_ = t;
        wrench_missed_ = false;
      });
  motion_reader_ = ctx.make_reader<ajar::msg::DoorMotionPubSubType>(
      "door/motion", "sensor", [this](const ajar::msg::DoorMotion& m) {
        std::lock_guard<std::mutex> lock(mutex_);
        motion_valid_ = m.reference_valid();
        moved_points_ = m.moved_points();
        receded_points_ = m.receded_points();
      });
  gripper_reader_ = ctx.make_reader<ajar::msg::GripperPosePubSubType>(
      "arm/gripper_pose", "state", [this](const ajar::msg::GripperPose&) {
        const double t = now_s();
        std::lock_guard<std::mutex> lock(mutex_);
        last_gripper_ = t;
      });
  // Only for the planner's liveliness (command QoS: automatic, 1 s lease); the samples are unused.
  ep_reader_ = ctx.make_reader<ajar::msg::EquilibriumPointPubSubType>(
      "arm/equilibrium_point", "command", [](const ajar::msg::EquilibriumPoint&) {});
  ctx.on_liveliness_lost(ep_reader_, [this] {
    // On sim time a 1 s wall lease lapses on a loaded machine while the planner is alive (the
    // arm says why, arm_node.cpp): a planner that died is seen when its writer goes or is
    // replaced by its restart (watched_ below), in sim time.
    if (ctx_.clock().is_sim()) {
      ctx_.log().info("the planner's liveliness on arm/equilibrium_point lapsed on the wall clock: not a loss on sim time");
      return;
    }
    std::lock_guard<std::mutex> lock(mutex_);
    liveliness_lost_.push_back("arm/equilibrium_point (planner)");
  });
  // Logged once per silence (until the next sample), so the log shows when a stream stopped.
  ctx.on_deadline_missed(tactile_reader_, [this] {
    std::lock_guard<std::mutex> lock(mutex_);
    if (task_active_ && !tactile_missed_) ctx_.log().warn("DDS deadline missed on tactile/features during the task");
    tactile_missed_ = true;
  });
  ctx.on_deadline_missed(wrench_reader_, [this] {
    std::lock_guard<std::mutex> lock(mutex_);
    if (task_active_ && !wrench_missed_) ctx_.log().warn("DDS deadline missed on ft/wrench_world during the task");
    wrench_missed_ = true;
  });
  // Only to see the camera's writer go or be replaced; the scans are perception's.
  scan_reader_ = ctx.make_reader<sensor_msgs::msg::LaserScanPubSubType>(
      "camera/scan", "sensor", [](const sensor_msgs::msg::LaserScan&) {});
  watched_ = {{"task/status (planner)", status_reader_, 0, {}},
              {"arm/gripper_pose (arm)", gripper_reader_, 0, {}},
              {"tactile/features (tactile)", tactile_reader_, 0, {}},
              {"ft/wrench_world (ft_sensor)", wrench_reader_, 0, {}},
              {"arm/equilibrium_point (planner)", ep_reader_, 0, {}},
              {"door/motion (perception)", motion_reader_, 0, {}},
              {"camera/scan (camera)", scan_reader_, 0, {}}};
  launch_reader_ = ctx.make_reader<ajar::msg::LaunchEventPubSubType>(
      runtime::kLaunchEventsTopic, "event", [this](const ajar::msg::LaunchEvent& e) { on_launch_event(e); });
  launch_reader_->set_lockstep_exempt();  // the launch is no lockstep member
  ctx.add_periodic("monitor", std::chrono::milliseconds(10),
                   [this](runtime::Time now, runtime::Duration) { step(now); });
}

void MonitorNode::on_launch_event(const ajar::msg::LaunchEvent& e) {
  namespace K = ajar::msg::LaunchEvent_Constants;
  std::string replaced, what;
  if (e.kind() == K::SWAP) {
    replaced = e.name().to_string();
    what = "swap of " + replaced + " for " + e.other().to_string();
  } else if (e.kind() == K::TAKEOVER) {
    replaced = e.other().to_string();
    what = e.name().to_string() + " (standby) took over from " + replaced;
  } else {
    return;
  }
  std::string kind;
  for (const auto& c : ctx_.deployment().components()) {
    if (c.name() == replaced) kind = c.kind();
  }
  if (kind.empty()) return;
  const double until = now_s() + kHandoverWindow;
  std::lock_guard<std::mutex> lock(mutex_);
  handover_[kind] = {until, what};
  ctx_.log().info("announced: {}: a change of the {} streams' writers until {:.3f} s is not a loss", what, kind, until);
}

void MonitorNode::step(runtime::Time now) {
  Inputs in;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    in.status = status_;
    in.force_a = force_a_;
    in.force_b = force_b_;
    in.force = force_;
    in.force_peak = force_peak_;
    force_peak_ = 0.0;
    in.motion_valid = motion_valid_;
    in.moved_points = moved_points_;
    in.receded_points = receded_points_;
    in.last_tactile = last_tactile_;
    in.last_wrench = last_wrench_;
    in.last_gripper = last_gripper_;
    in.liveliness_lost.swap(liveliness_lost_);
    task_active_ = status_ && active(status_->phase);
  }
  const bool task_running = in.status && active(in.status->phase);
  // A writer that was matched and is gone during a task: its component stopped or died. One of a
  // new GUID on a stream whose writer was known: its component was restarted (see the header).
  std::map<std::string, std::pair<double, std::string>> handover;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    handover = handover_;
  }
  for (Watched& w : watched_) {
    const size_t m = w.reader->matched();
    const auto paren = w.label.rfind('(');
    const std::string kind = paren == std::string::npos ? "" : w.label.substr(paren + 1, w.label.size() - paren - 2);
    if (auto h = handover.find(kind); h != handover.end() && runtime::to_seconds(now) <= h->second.first) {
      // Announced (a swap, a standby's takeover): whatever the writers do now is the handover.
      std::set<runtime::Guid> now_matched;
      for (const auto& [guid, taken] : w.reader->progress().matched_writers) now_matched.insert(guid);
      if (task_running && now_matched != w.writers) {
        ctx_.log().info("{}: writers changed during the announced {}: not a loss", w.label, h->second.second);
      }
      w.writers = now_matched;
      w.peak_matched = m;
      continue;
    }
    if (m < w.peak_matched && m == 0 && task_running) in.liveliness_lost.push_back(w.label + " writer gone");
    w.peak_matched = m == 0 ? 0 : std::max(w.peak_matched, m);
    std::set<runtime::Guid> now_matched;
    for (const auto& [guid, taken] : w.reader->progress().matched_writers) now_matched.insert(guid);
    if (!task_running) {
      w.writers = now_matched;
      continue;
    }
    // New writers while a known one is still matched: the known one died without leaving (its
    // participant stays matched until its lease ends) and its component came back. A writer that
    // left cleanly before another came (a swap of components) is not a loss.
    bool old_still_there = false, replaced = false;
    for (const auto& g : now_matched) old_still_there |= w.writers.count(g) > 0;
    for (const auto& g : now_matched) replaced |= w.writers.insert(g).second && old_still_there;
    if (!old_still_there) w.writers = now_matched;
    if (replaced) in.liveliness_lost.push_back(w.label + " writer replaced (its component was restarted)");
  }
  if (task_running && ctx_.restarts() > 0 && !restart_reported_) {
    restart_reported_ = true;
    in.liveliness_lost.push_back("task/event (monitor) restarted (restart " + std::to_string(ctx_.restarts()) +
                                 "): the task was not watched while it was gone");
  }
  for (const Event& e : monitor_->step(in, runtime::to_seconds(now))) publish(e, now);
}

void MonitorNode::publish(const Event& e, runtime::Time now) {
  ajar::msg::SemanticEvent m;
  m.header().stamp(runtime::to_msg(now));
  m.header().frame_id("world");
  m.task_id(e.task_id);
  m.kind(task::wire(e.kind));
  m.kind_name(to_string(e.kind));
  m.final(e.final);
  m.source(e.source);
  m.evidence(e.evidence);
  m.opening_angle(e.opening_angle);
  m.travel(e.travel);
  m.max_force(e.max_force);
  event_writer_->publish(m);
  const bool verdict = e.kind == EventKind::kSuccess;
  ctx_.log().log(verdict ? spdlog::level::info : spdlog::level::warn, "task '{}': {}{} from {}: {}",
                 e.task_id, to_string(e.kind), e.final ? " (final)" : "", e.source, e.evidence);
}

}  // namespace ajar::monitor
