#include "ajar/eval/judge.hpp"

#include <algorithm>
#include <cmath>

namespace ajar::eval {
namespace {

using ajar::config::TrialOutcome;

double angle_deg(const std::array<double, 3>& a, const ajar::sim::Vec3& b) {
  double dot = 0, na = 0, nb = 0;
  for (int i = 0; i < 3; ++i) {
    dot += a[i] * b[i];
    na += a[i] * a[i];
    nb += b[i] * b[i];
  }
  if (na <= 0 || nb <= 0) return 180.0;
  return std::acos(std::clamp(dot / std::sqrt(na * nb), -1.0, 1.0)) * 180.0 / M_PI;
}

// The world's handle type in perception's words (DoorObservation.handle_type).
bool same_type(const std::string& world_type, const std::string& seen) {
  if (world_type == "pull_handle") return seen == "pull" || seen == "pull_handle";
  return world_type == seen;
}

void check_perception(const TrialRecord& r, const ajar::sim::HandleTruth& truth, double limit,
                      ajar::config::PerceptionCheck& p) {
  for (const auto& o : r.observations) {
    if (o.t > limit) break;
    p.set_observations(p.observations() + 1);
    if (!o.found) continue;
    p.set_found(p.found() + 1);
    if (p.first_found()) continue;
    p.set_first_found(true);
    p.set_at(o.t);
    p.set_handle_type(o.handle_type);
    p.set_handle_type_right(same_type(truth.handle_type, o.handle_type));
    if (truth.known) {
      p.set_handle_position_error(ajar::sim::distance_to_segment(o.grasp_point_W, truth.segment_a_W, truth.segment_b_W));
      p.set_door_normal_error_deg(angle_deg(o.door_normal_W, truth.door_normal_W));
    }
  }
}

}  // namespace

void describe_world(const ajar::config::World& w, ajar::config::Trial& t) {
  const ajar::sim::HandleTruth truth = ajar::sim::handle_truth(w);
  t.set_world(w.name());
  t.set_fixture(truth.fixture);
  t.set_handle_type(truth.handle_type);
  if (w.has_door()) {
    const auto& d = w.door();
    t.set_direction(d.opens() == ajar::config::PUSH ? "push" : "pull");
    t.set_hinge(d.hinge() == ajar::config::HINGE_LEFT ? "left" : "right");
    t.set_closer(d.closer().enabled());
    t.set_locked(d.locked());
    t.set_blocked(d.blocked_at() > 0);
  } else if (w.has_drawer()) {
    t.set_direction("pull");
    t.set_locked(w.drawer().locked());
    t.set_blocked(w.drawer().blocked_at() > 0);
  } else {
    t.set_direction("unknown");
    t.set_locked(w.external().locked());
  }
  t.set_openable(!t.locked() && !t.blocked());
}

bool monitor_agrees(TrialOutcome outcome, const std::string& e) {
  switch (outcome) {
    case ajar::config::OPENED: return e == "SUCCESS";
    case ajar::config::REPORTED_LOCKED: return e == "LOCKED";
    case ajar::config::REPORTED_BLOCKED: return e == "BLOCKED";
    case ajar::config::FAILED: return e == "FAIL" || e == "PARTIAL";
    case ajar::config::TIMED_OUT: return e.empty();
    default: return false;  // FALSE_LOCKED: the monitor said what did not hold
  }
}

void judge(const TrialRecord& r, const ajar::sim::HandleTruth& truth, double limit, ajar::config::Trial& t) {
  const bool drawer = t.fixture() == "drawer";
  const double threshold = drawer ? kDrawerOpenedTravel : kDoorOpenedAngle;
  double max_open = 0, final_open = 0, opened_at = -1, peak = 0, end = 0;
  for (const auto& s : r.truth) {
    if (s.t > limit) break;
    const double open = drawer ? s.drawer_travel : s.door_angle;
    max_open = std::max(max_open, open);
    final_open = open;
    peak = std::max(peak, s.handle_contact_force);
    if (opened_at < 0 && open >= threshold) opened_at = s.t;
    end = s.t;
  }
  t.set_max_opening(max_open);
  t.set_final_opening(final_open);
  t.set_peak_contact_force(peak);
  t.set_peak_force(r.peak_wrench_force);
  t.set_sim_time(std::min(end, limit));
  t.set_launch_exit_code(r.stopped_at_limit ? -1 : r.launch_exit_code);

  const EventSample* final_event = nullptr;
  for (const auto& e : r.events) {
    if (e.t > limit) break;
    t.add_monitor_events(e.kind);
    if (e.final && final_event == nullptr) final_event = &e;
  }
  if (final_event) {
    t.set_monitor_final_event(final_event->kind);
    t.set_monitor_final_at(final_event->t);
    t.set_monitor_evidence(final_event->evidence);
  }

  double planner_force = 0;
  unsigned attempt = 0;
  std::string last_phase, last_outcome;
  for (const auto& s : r.statuses) {
    if (s.t > limit) break;
    planner_force = std::max(planner_force, s.max_force);
    attempt = std::max(attempt, s.attempt);
    if (!s.variant.empty() && (t.variants_size() == 0 || t.variants(t.variants_size() - 1) != s.variant)) {
      t.add_variants(s.variant);
    }
    if (s.phase != last_phase) {
      auto* v = t.add_phases();
      v->set_at(s.t);
      v->set_phase(s.phase);
      // The phase a failure happened in: the last one before the task ended.
      if (s.phase != "DONE" && s.phase != "FAILED" && s.phase != "RETREAT" && s.phase != "IDLE") {
        t.set_failure_phase(s.phase);
      }
      last_phase = s.phase;
    }
    if (!s.outcome.empty()) last_outcome = s.outcome;
  }
  t.set_planner_outcome(last_outcome);
  t.set_planner_max_force(planner_force);
  t.set_retries(attempt > 0 ? attempt - 1 : 0);
  t.set_goal_at(r.goal_at);
  t.set_opened_at(opened_at);
  t.set_time_to_open(opened_at >= 0 && r.goal_at >= 0 ? opened_at - r.goal_at : -1);

  TrialOutcome outcome;
  const std::string said = final_event ? final_event->kind : "";
  const bool says_cannot = said == "LOCKED" || said == "BLOCKED";
  if (opened_at >= 0) {
    outcome = ajar::config::OPENED;
  } else if (says_cannot) {
    outcome = t.openable() ? ajar::config::FALSE_LOCKED
                           : (said == "LOCKED" ? ajar::config::REPORTED_LOCKED : ajar::config::REPORTED_BLOCKED);
  } else if (final_event == nullptr && (r.stopped_at_limit || end >= limit)) {
    outcome = ajar::config::TIMED_OUT;
  } else {
    outcome = ajar::config::FAILED;
  }
  t.set_outcome(outcome);
  if (outcome == ajar::config::OPENED) t.clear_failure_phase();
  t.set_monitor_agrees(monitor_agrees(outcome, said));
  check_perception(r, truth, limit, *t.mutable_perception_check());
}

}  // namespace ajar::eval
