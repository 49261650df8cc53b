#include "ajar/monitor/monitor.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace ajar::monitor {

const char* to_string(EventKind k) {
  switch (k) {
    case EventKind::kSuccess: return "SUCCESS";
    case EventKind::kFail: return "FAIL";
    case EventKind::kPartial: return "PARTIAL";
    case EventKind::kSlip: return "SLIP";
    case EventKind::kLocked: return "LOCKED";
    case EventKind::kBlocked: return "BLOCKED";
    case EventKind::kWrongDirection: return "WRONG_DIRECTION";
    case EventKind::kSensorLost: return "SENSOR_LOST";
    case EventKind::kComponentLost: return "COMPONENT_LOST";
  }
  return "?";
}

namespace {

bool take(double v, const char* field, double& target, std::string& error, double scale = 1.0) {
  if (!std::isfinite(v) || v < 0.0) {
    error = std::string("monitor parameter ") + field + " = " + std::to_string(v) +
            " is invalid: give a positive number or leave it out for the default";
    return false;
  }
  if (v > 0.0) target = v * scale;
  return true;
}

bool active(Phase p) { return p != Phase::kIdle && p != Phase::kDone && p != Phase::kFailed; }
bool acting(Phase p) { return p == Phase::kOperateHandle || p == Phase::kOpen || p == Phase::kCheck; }

std::string fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", v);
  return b;
}

std::pair<std::string, std::string> split_variant(const std::string& v) {
  const auto slash = v.find('/');
  if (slash == std::string::npos) return {v, ""};
  return {v.substr(0, slash), v.substr(slash + 1)};
}

}  // namespace

bool resolve_settings(const ajar::config::MonitorParameters& p, MonitorSettings& s,
                      std::string& error) {
  s = MonitorSettings{};
  const double deg = 3.14159265358979323846 / 180.0;
  if (!(take(p.slip_force_threshold(), "slip_force_threshold", s.slip_force_threshold, error) &&
        take(p.force_limit(), "force_limit", s.force_limit, error) &&
        take(p.success_angle_deg(), "success_angle_deg", s.success_angle, error, deg) &&
        take(p.success_travel(), "success_travel", s.success_travel, error) &&
        take(p.sensor_deadline(), "sensor_deadline", s.sensor_deadline, error) &&
        take(p.sensor_startup_deadline(), "sensor_startup_deadline", s.sensor_startup_deadline, error) &&
        take(p.slip_persistence(), "slip_persistence", s.slip_persistence, error) &&
        take(p.locked_force(), "locked_force", s.locked_force, error) &&
        take(p.motion_travel(), "motion_travel", s.motion_travel, error) &&
        take(p.blocked_window(), "blocked_window", s.blocked_window, error) &&
        take(p.blocked_progress(), "blocked_progress", s.blocked_progress, error) &&
        take(p.blocked_force(), "blocked_force", s.blocked_force, error) &&
        take(p.blocked_rise(), "blocked_rise", s.blocked_rise, error) &&
        take(p.wrong_direction_travel(), "wrong_direction_travel", s.wrong_direction_travel, error) &&
        take(p.partial_travel(), "partial_travel", s.partial_travel, error) &&
        take(p.push_success_travel(), "push_success_travel", s.push_success_travel, error)))
    return false;
  if (p.motion_points() > 0) s.motion_points = p.motion_points();
  if (s.locked_force > s.force_limit) {
    error = "monitor parameter locked_force must not exceed force_limit";
    return false;
  }
  return true;
}

Event Monitor::make(EventKind k, bool final, const std::string& source,
                    const std::string& evidence) const {
  Event e;
  e.task_id = task_id_;
  e.kind = k;
  e.final = final;
  e.source = source;
  e.evidence = evidence;
  e.opening_angle = max_angle_;
  e.travel = max_travel_;
  e.max_force = max_force_;
  return e;
}

void Monitor::reset_task(const TaskView& t, double now) {
  *this = Monitor(s_);
  task_id_ = t.task_id;
  have_task_ = true;
  task_start_ = now;
}

void Monitor::close_variant() {
  if (current_variant_.empty()) return;
  const VariantRecord& r = variants_[current_variant_];
  if (r.peak >= s_.locked_force && !r.motion) failed_.insert(current_variant_);
}

bool Monitor::locked_now() const {
  std::vector<std::pair<std::string, std::string>> counted;
  for (const auto& v : failed_) {
    auto it = variants_.find(v);
    if (it != variants_.end() && !it->second.wrong_direction) counted.push_back(split_variant(v));
  }
  for (std::size_t i = 0; i < counted.size(); ++i)
    for (std::size_t j = i + 1; j < counted.size(); ++j)
      if (counted[i].first != counted[j].first || counted[i].second != counted[j].second) return true;
  // Every variant of the pattern failed, mistakes included.
  return last_.variants_total > 0 && failed_.size() >= last_.variants_total;
}

std::vector<Event> Monitor::step(const Inputs& in, double now) {
  std::vector<Event> out;
  if (in.status && (!have_task_ || in.status->task_id != task_id_)) reset_task(*in.status, now);
  if (!have_task_) return out;
  const TaskView prev = last_;
  if (in.status) last_ = *in.status;
  const TaskView& t = last_;
  const double force = std::max(in.force.value_or(0.0), in.force_peak);
  const bool is_active = active(t.phase);
  if (is_active) max_force_ = std::max(max_force_, force);
  const bool motion_scan = in.motion_valid && in.moved_points >= s_.motion_points;

  // Variant bookkeeping for LOCKED: a variant ends when the planner switches or retreats.
  if (t.variant != current_variant_ || (t.phase == Phase::kRetreat && prev.phase != Phase::kRetreat) ||
      (!is_active && active(prev.phase))) {
    close_variant();
    current_variant_ = is_active ? t.variant : std::string();
    if (!final_sent_ && locked_now()) {
      std::string list;
      for (const auto& v : failed_) list += (list.empty() ? "" : ", ") + v + " (" + fmt(variants_[v].peak) + " N)";
      out.push_back(make(EventKind::kLocked, true, "ft/wrench_world, door/motion",
                         "force reached locked_force " + fmt(s_.locked_force) +
                             " N without door motion on: " + list));
      final_sent_ = true;
    }
  }
  if (!current_variant_.empty() && acting(t.phase)) {
    VariantRecord& r = variants_[current_variant_];
    r.peak = std::max(r.peak, force);
    const bool moved = motion_scan || (t.phase == Phase::kOpen && t.travel >= s_.motion_travel);
    if (moved) r.motion = true;
    if (moved) any_motion_ = true;
  }
  // CHECK keeps the figures of the pull or push that just ended (the planner may decide door or
  // drawer in the very step it leaves OPEN).
  if (t.phase == Phase::kOpen || t.phase == Phase::kCheck) {
    max_travel_ = std::max(max_travel_, t.travel);
    max_angle_ = std::max(max_angle_, t.angle);
  }
  if (is_active && t.object_kind != 0) kind_ = t.object_kind;

  // SLIP (Procedure 2 CHECKEXCEPTION): both pads below the slip threshold while grasped.
  if (!t.grasped) { slip_sent_ = false; slip_since_ = -1.0; }
  if (t.grasped && acting(t.phase) && in.force_a && in.force_b && !slip_sent_) {
    const bool low = *in.force_a < s_.slip_force_threshold && *in.force_b < s_.slip_force_threshold;
    if (!low) slip_since_ = -1.0;
    else if (slip_since_ < 0.0) slip_since_ = now;
    if (low && now - slip_since_ >= s_.slip_persistence) {
      out.push_back(make(EventKind::kSlip, false, "tactile/features",
                         "finger A " + fmt(*in.force_a) + " N and finger B " + fmt(*in.force_b) +
                             " N below slip_force_threshold " + fmt(s_.slip_force_threshold) +
                             " N while grasped in " + t.sub_operation));
      slip_sent_ = true;
    }
  }

  // WRONG_DIRECTION: a grasped rotation against its stop.
  if (t.phase == Phase::kOperateHandle &&
      (t.sub_operation == "rotate_lever" || t.sub_operation == "rotate_knob") &&
      force >= 0.9 * s_.force_limit && t.travel < s_.wrong_direction_travel) {
    const std::string key = t.variant + "#" + std::to_string(t.attempt);
    if (!wrong_sent_.count(key)) {
      wrong_sent_.insert(key);
      variants_[t.variant].wrong_direction = true;
      out.push_back(make(EventKind::kWrongDirection, false, "ft/wrench_world, task/status",
                         t.sub_operation + " reached " + fmt(force) + " N after " + fmt(t.travel) +
                             " m (< wrong_direction_travel " + fmt(s_.wrong_direction_travel) + " m)"));
    }
  }

  // BLOCKED: moved, then stopped with a rising force.
  if (t.phase == Phase::kOpen) {
    travel_window_.emplace_back(now, t.travel);
    force_window_.emplace_back(now, force);
    while (!travel_window_.empty() && now - travel_window_.front().first > s_.blocked_window) travel_window_.pop_front();
    while (!force_window_.empty() && now - force_window_.front().first > s_.blocked_window) force_window_.pop_front();
    const bool full = !travel_window_.empty() && now - travel_window_.front().first >= 0.9 * s_.blocked_window;
    if (!final_sent_ && full && t.travel >= s_.motion_travel) {
      const double progress = t.travel - travel_window_.front().second;
      const double rise = force - force_window_.front().second;
      if (progress < s_.blocked_progress && force >= s_.blocked_force && rise >= s_.blocked_rise) {
        out.push_back(make(EventKind::kBlocked, true, "task/status, ft/wrench_world",
                           "moved " + fmt(t.travel) + " m, then " + fmt(progress) + " m in " +
                               fmt(s_.blocked_window) + " s while the force rose by " + fmt(rise) +
                               " N to " + fmt(force) + " N"));
        final_sent_ = true;
      }
    }
  } else {
    travel_window_.clear();
    force_window_.clear();
  }

  // SENSOR_LOST / COMPONENT_LOST while a task runs.
  if (is_active && !sensor_sent_) {
    const struct { const char* name; double last; } streams[] = {
        {"tactile/features", in.last_tactile}, {"ft/wrench_world", in.last_wrench},
        {"arm/gripper_pose", in.last_gripper}};
    for (const auto& st : streams) {
      const bool never = st.last < 0.0;
      const double since = never ? now - task_start_ : now - st.last;
      const double deadline = never ? std::max(s_.sensor_deadline, s_.sensor_startup_deadline) : s_.sensor_deadline;
      if (since > deadline) {
        out.push_back(make(EventKind::kSensorLost, true, st.name,
                           std::string("no ") + st.name + " sample for " + fmt(since) + " s (" +
                               (never ? "never since the task began; sensor_startup_deadline "
                                      : "sensor_deadline ") +
                               fmt(deadline) + " s)"));
        sensor_sent_ = final_sent_ = true;
        break;
      }
    }
  }
  if (is_active && !component_sent_ && !in.liveliness_lost.empty()) {
    std::string list;
    for (const auto& l : in.liveliness_lost) list += (list.empty() ? "" : ", ") + l;
    out.push_back(make(EventKind::kComponentLost, true, list, "writer liveliness lost on " + list));
    component_sent_ = final_sent_ = true;
  }

  // The semantic state when the task ends.
  if (!verdict_sent_ && (t.phase == Phase::kDone || t.phase == Phase::kFailed)) {
    verdict_sent_ = true;
    const bool moved = any_motion_ || max_travel_ >= s_.partial_travel;
    bool criteria = false;
    std::string why;
    if (kind_ == 1) {
      criteria = max_angle_ >= 0.95 * s_.success_angle;
      why = "door turned " + fmt(max_angle_ * 180.0 / 3.14159265358979323846) + " deg";
    } else if (kind_ == 2) {
      criteria = max_travel_ >= 0.95 * s_.success_travel;
      why = "drawer travelled " + fmt(max_travel_) + " m";
    } else {
      criteria = moved && max_travel_ >= s_.push_success_travel * 0.8;
      why = "gripper travelled " + fmt(max_travel_) + " m" + (moved ? " with door motion" : " without door motion");
    }
    EventKind k = EventKind::kFail;
    if (t.phase == Phase::kDone && criteria) k = EventKind::kSuccess;
    else if (moved) k = EventKind::kPartial;
    out.push_back(make(k, true, "task/status, door/motion",
                       "planner " + std::string(t.phase == Phase::kDone ? "DONE" : "FAILED") +
                           " (" + t.outcome + "); " + why + "; max force " + fmt(max_force_) + " N"));
  }
  return out;
}

}  // namespace ajar::monitor
