#include "planner_node.hpp"

#include <cmath>

#include <spdlog/spdlog.h>

#include "ajar/task/vocabulary_idl.hpp"
#include "convert.hpp"

namespace ajar::planner {
namespace {

bool contact_phase(Phase p) {
  return p == Phase::kGrasp || p == Phase::kOperateHandle || p == Phase::kOpen;
}

}  // namespace

PlannerNode::PlannerNode(runtime::NodeContext& ctx) : runtime::Node(ctx) {
  const config::PlannerParameters& p = ctx.component().planner();
  std::string error;
  if (!resolve_settings(p, settings_, error))
    throw runtime::ConfigError(ctx.deployment_path() + ": component '" + ctx.name() + "': " + error);
  if (!std::isfinite(p.input_timeout()) || p.input_timeout() < 0.0 || !std::isfinite(p.exit_grace()) ||
      p.exit_grace() < 0.0)
    throw runtime::ConfigError(ctx.deployment_path() + ": component '" + ctx.name() +
                               "': input_timeout and exit_grace must be positive seconds (or left out)");
  if (p.input_timeout() > 0.0) input_timeout_ = p.input_timeout();
  if (p.exit_grace() > 0.0) exit_grace_ = p.exit_grace();
  if (!parse_direction(p.direction(), start_direction_))
    throw runtime::ConfigError(ctx.deployment_path() + ": component '" + ctx.name() + "': direction \"" +
                               p.direction() + "\" is unknown: use auto, push or pull");
  start_task_id_ = p.task_id().empty() ? ctx.deployment().name() + "-1" : p.task_id();
  std::unique_ptr<PatternSource> patterns;
  if (!settings_.knowledge_base.empty()) {
    const std::string path = ctx.resolve_path(settings_.knowledge_base);
    std::string kb_error;
    auto kb = KnowledgeBasePatterns::open(path, kb_error);
    if (!kb)
      throw runtime::ConfigError(ctx.deployment_path() + ": component '" + ctx.name() + "': " + kb_error);
    std::string known;
    for (const auto& t : kb->knowledge().types())
      known += (known.empty() ? "" : ", ") + t.handle_type() + " (push " + std::to_string(t.prior().push_successes()) +
               ", pull " + std::to_string(t.prior().pull_successes()) + ", failed " +
               std::to_string(t.prior().failures()) + ")";
    ctx.log().info("knowledge base {}: {}", path,
                   kb->existed() ? (known.empty() ? "no prior knowledge yet" : "prior " + known)
                                 : "not there yet, created after the first attempt");
    knowledge_ = kb.get();
    patterns = std::move(kb);
  }
  planner_ = std::make_unique<Planner>(settings_, std::move(patterns));

  ep_writer_ = ctx.make_writer<ajar::msg::EquilibriumPointPubSubType>("arm/equilibrium_point", "command");
  gripper_writer_ = ctx.make_writer<device::msg::GripperCommandPubSubType>("gripper/cmd", "command");
  base_writer_ = ctx.make_writer<device::msg::BaseVelocityPubSubType>("base/cmd_vel", "command");
  status_writer_ = ctx.make_writer<ajar::msg::TaskStatusPubSubType>("task/status", "state");
  reference_writer_ = ctx.make_writer<ajar::msg::TriggerPubSubType>("door/motion_reference", "trigger");
  goal_writer_ = ctx.make_writer<ajar::msg::TaskGoalPubSubType>("task/goal", "event");

  goal_reader_ = ctx.make_reader<ajar::msg::TaskGoalPubSubType>(
      "task/goal", "event", [this](const ajar::msg::TaskGoal& g) { on_goal(g); });
  observation_reader_ = ctx.make_reader<ajar::msg::DoorObservationPubSubType>(
      "door/observation", "state", [this](const ajar::msg::DoorObservation& o) {
        if (refused("door/observation", non_finite_field(o))) return;
        std::lock_guard<std::mutex> lock(mutex_);
        observation_ = from_msg(o);
      });
  motion_reader_ = ctx.make_reader<ajar::msg::DoorMotionPubSubType>(
      "door/motion", "sensor", [this](const ajar::msg::DoorMotion& m) {
        std::lock_guard<std::mutex> lock(mutex_);
        motion_ = from_msg(m);
      });
  tactile_reader_ = ctx.make_reader<ajar::msg::TactileFeaturesPubSubType>(
      "tactile/features", "sensor", [this](const ajar::msg::TactileFeatures& f) {
        if (refused("tactile/features", non_finite_field(f))) return;
        const double t = now_s();
        std::lock_guard<std::mutex> lock(mutex_);
        tactile_ = from_msg(f);
        tactile_at_ = t;
      });
  wrench_reader_ = ctx.make_reader<geometry_msgs::msg::WrenchStampedPubSubType>(
      "ft/wrench_world", "sensor_1khz_owned", [this](const geometry_msgs::msg::WrenchStamped& w) {
        if (refused("ft/wrench_world", non_finite_field(w))) return;
        const double t = now_s();
        std::lock_guard<std::mutex> lock(mutex_);
        wrench_ = from_msg(w);
        wrench_at_ = t;
      });
  gripper_reader_ = ctx.make_reader<ajar::msg::GripperPosePubSubType>(
      "arm/gripper_pose", "state", [this](const ajar::msg::GripperPose& g) {
        if (refused("arm/gripper_pose", non_finite_field(g))) return;
        const double t = now_s();
        std::lock_guard<std::mutex> lock(mutex_);
        gripper_ = from_msg(g);
        gripper_at_ = t;
      });
  event_reader_ = ctx.make_reader<ajar::msg::SemanticEventPubSubType>(
      "task/event", "event", [this](const ajar::msg::SemanticEvent& e) { on_event(e); });

  ctx.add_periodic("plan", runtime::from_seconds(settings_.loop_period),
                   [this](runtime::Time now, runtime::Duration period) { step(now, period); });
  ctx.log().info("planner: {} Hz, strategy {}, {}", 1.0 / settings_.loop_period,
                 to_string(settings_.default_strategy),
                 settings_.has_start_task ? "task '" + start_task_id_ + "' from the parameters"
                                          : std::string("waiting for task/goal"));
}

bool PlannerNode::refused(const char* topic, const std::string& field) {
  if (field.empty()) return false;
  // The first, then every 1000th: a broken publisher at 1 kHz must not flood the log.
  if (refused_samples_.fetch_add(1) % 1000 == 0) {
    ctx_.log().warn("{}: {} is not finite (NaN or inf) or beyond 1e6: sample ignored, the previous one is kept ({} refused so far); "
                    "check the component that publishes it", topic, field, refused_samples_.load());
  }
  return true;
}

void PlannerNode::on_goal(const ajar::msg::TaskGoal& g) {
  Goal goal;
  std::string error;
  const bool ok = from_msg(g, settings_.default_strategy, goal, error);
  std::lock_guard<std::mutex> lock(mutex_);
  if (g.task_id() == task_id_) return;  // our own echo, or the transient-local copy of a known task
  if (!ok) {
    pending_goal_error_ = error;
    return;
  }
  pending_goal_ = goal;
}

void PlannerNode::on_event(const ajar::msg::SemanticEvent& e) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (e.task_id() != task_id_) return;
  events_.push_back(e);
}

void PlannerNode::publish_goal(const Goal& g, runtime::Time now) {
  ajar::msg::TaskGoal m;
  m.header().stamp(runtime::to_msg(now));
  m.header().frame_id("world");
  m.task_id(g.task_id);
  m.designated_point_W().x(g.designated_point_W.x());
  m.designated_point_W().y(g.designated_point_W.y());
  m.designated_point_W().z(g.designated_point_W.z());
  m.strategy(to_string(g.strategy));
  m.direction(to_string(g.direction));
  m.max_attempts(g.max_attempts);
  goal_writer_->publish(m);
}

void PlannerNode::step(runtime::Time now, runtime::Duration period) {
  const double t = runtime::to_seconds(now);
  const double dt = runtime::to_seconds(period);
  Inputs in;
  std::string goal_error;
  bool gripper_fresh = false, wrench_fresh = false;
  std::vector<ajar::msg::SemanticEvent> events;
  if (settings_.has_start_task && !start_sent_ && ctx_.restarts() > 0) {
    // Restarted by the launch (README "Faults"): the task of the parameters was running in the
    // process that died, and what it had done (grasp, handle turned, door half open) is lost
    // with it. Starting it again from PERCEIVE would move a gripper that may hold the handle;
    // the task is reported FAILED (COMPONENT_LOST) instead and no equilibrium point is sent, so
    // the arm stays in the hold it entered when this planner's liveliness was lost.
    start_sent_ = true;
    Outputs lost;
    lost.status.task_id = start_task_id_;
    lost.status.phase = Phase::kFailed;
    lost.status.outcome = task::Outcome::kComponentLost;
    lost.status.reason = "planner restarted (restart " + std::to_string(ctx_.restarts()) +
                         "): the task was interrupted and is not resumed; the arm holds";
    {
      std::lock_guard<std::mutex> lock(mutex_);
      task_id_ = start_task_id_;
    }
    ctx_.log().warn("task '{}': {}", start_task_id_, lost.status.reason);
    publish_outputs(lost, now, false);
    lost_task_ = lost.status;
    task_start_ = t;
    finished_ = true;
    finished_at_ = t;
  }
  if (settings_.has_start_task && !start_sent_) {
    Goal g;
    g.task_id = start_task_id_;
    g.designated_point_W = settings_.start_point_W;
    g.strategy = settings_.default_strategy;
    g.direction = start_direction_;
    in.goal = g;
    start_sent_ = true;
    publish_goal(g, now);
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!in.goal && pending_goal_) in.goal = pending_goal_;
    pending_goal_.reset();
    std::swap(goal_error, pending_goal_error_);
    if (in.goal) {
      task_id_ = in.goal->task_id;
      events_.clear();
    }
    in.observation = observation_;
    in.motion = motion_;
    gripper_fresh = gripper_ && t - gripper_at_ <= input_timeout_;
    wrench_fresh = wrench_ && t - wrench_at_ <= input_timeout_;
    if (gripper_fresh) in.gripper = gripper_;
    if (wrench_fresh) in.wrench = wrench_;
    if (tactile_ && t - tactile_at_ <= input_timeout_) in.tactile = tactile_;
    events.assign(events_.begin(), events_.end());
    events_.clear();
  }
  if (!goal_error.empty()) ctx_.log().error("{}; goal ignored", goal_error);
  if (in.goal) {
    task_start_ = t;
    finished_ = false;
    lost_task_.reset();
    verdict_seen_ = false;
    ctx_.log().info("task '{}': designated point ({:.3f}, {:.3f}, {:.3f}), strategy {}, direction {}",
                    in.goal->task_id, in.goal->designated_point_W.x(), in.goal->designated_point_W.y(),
                    in.goal->designated_point_W.z(), to_string(in.goal->strategy),
                    to_string(in.goal->direction));
  }
  for (const auto& e : events) {
    EventKind kind;
    if (!task::event_kind_from_wire(e.kind(), kind)) continue;  // a kind this planner does not know
    if (task::is_verdict(kind)) {
      // The monitor's verdict on the finished task: the planner reports it, it does not act on it.
      if (finished_ || !planner_->running()) {
        verdict_seen_ = true;
        verdict_ = e.kind_name() + " (" + e.evidence() + ")";
      }
      continue;
    }
    ctx_.log().warn("monitor: {} from {}: {}", e.kind_name(), e.source(), e.evidence());
    in.events.push_back(kind);
  }
  // Never move the arm blindly: without a fresh gripper pose (or, in contact, a fresh wrench)
  // the core waits and the arm holds its current pose compliantly.
  const bool running = planner_->running();
  const bool hold = running && (!gripper_fresh || (contact_phase(planner_->phase()) && !wrench_fresh));
  if (hold) in.gripper.reset();
  if (hold != holding_ && (hold || running)) {
    if (hold)
      ctx_.log().warn("holding: {} older than input_timeout {} s",
                      !gripper_fresh ? "arm/gripper_pose" : "ft/wrench_world", input_timeout_);
    else
      ctx_.log().info("inputs fresh again: resuming");
  }
  holding_ = hold;
  const Phase before = planner_->phase();
  const std::string before_op = planner_->status().sub_operation;
  if (in.wrench) op_peak_force_ = std::max(op_peak_force_, in.wrench->force_W.norm());
  const Outputs out = planner_->step(in, t, dt);
  if (out.status.phase != before || out.status.sub_operation != before_op) {
    ctx_.log().info("{:7.2f} s {}/{} [{}] attempt {}: {} (peak |F| {:.1f} N in {})", t - task_start_,
                    to_string(out.status.phase), out.status.sub_operation, task::to_string(out.status.variant),
                    out.status.attempt, out.status.reason, op_peak_force_, before_op);
    op_peak_force_ = 0.0;
  }
  publish_outputs(out, now, hold);
  if (knowledge_ != nullptr) {
    const std::string kb_error = knowledge_->take_save_error();
    if (!kb_error.empty()) ctx_.log().warn("{}", kb_error);
  }
  if (out.finished) {
    finished_ = true;
    finished_at_ = t;
    ctx_.log().info("task '{}' {}: outcome {} ({}); max force {:.1f} N", out.status.task_id,
                    to_string(out.status.phase), to_string(out.status.outcome), out.status.reason, out.status.max_force);
  }
  if (finished_ && settings_.exit_when_done && !exit_sent_ &&
      (verdict_seen_ || t - finished_at_ >= exit_grace_)) {
    const Status& s = lost_task_ ? *lost_task_ : planner_->status();
    const bool success = s.phase == Phase::kDone && s.outcome == task::Outcome::kSuccess;
    ctx_.log().info("OUTCOME task '{}': planner {} {}; monitor {}", s.task_id, to_string(s.phase), to_string(s.outcome),
                    verdict_seen_ ? verdict_ : std::string("gave no verdict within exit_grace"));
    exit_sent_ = true;
    ctx_.request_exit(success ? 0 : 3);
  }
}

void PlannerNode::publish_outputs(const Outputs& out, runtime::Time now, bool hold) {
  const auto stamp = runtime::to_msg(now);
  if (out.ep_active) {
    ajar::msg::EquilibriumPoint ep;
    ep.header().stamp(stamp);
    ep.header().frame_id("world");
    ep.mode(out.ep_hold || hold ? ajar::msg::EquilibriumPoint_Constants::HOLD
                                : ajar::msg::EquilibriumPoint_Constants::TRACK);
    ep.X_WG(to_msg(out.X_WG_eq));
    ep.stiffness_scale(out.stiffness_scale);
    ep_writer_->publish(ep);
  }
  if (out.gripper) {
    device::msg::GripperCommand c;
    c.stamp(stamp);
    c.mode(static_cast<uint8_t>(out.gripper->mode));
    c.width(out.gripper->width);
    c.speed(out.gripper->speed);
    c.max_force(out.gripper->max_force);
    gripper_writer_->publish(c);
  }
  if (out.base) {
    device::msg::BaseVelocity b;
    b.stamp(stamp);
    b.vx(out.base->vx);
    b.vy(out.base->vy);
    b.wz(out.base->wz);
    base_writer_->publish(b);
  }
  if (out.request_motion_reference) {
    ajar::msg::Trigger r;
    r.header().stamp(stamp);
    r.header().frame_id("world");
    r.request("reference");
    reference_writer_->publish(r);
  }
  if (!out.status.task_id.empty()) {
    ajar::msg::TaskStatus s = to_msg(out.status);
    s.header().stamp(stamp);
    s.header().frame_id("world");
    status_writer_->publish(s);
  }
}

}  // namespace ajar::planner
