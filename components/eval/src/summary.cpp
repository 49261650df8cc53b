#include "ajar/eval/summary.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>

#include "ajar/eval/judge.hpp"

namespace ajar::eval {

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const auto rank = static_cast<size_t>(std::ceil(p / 100.0 * static_cast<double>(v.size())));
  return v[std::clamp<size_t>(rank, 1, v.size()) - 1];
}

ajar::config::GroupSummary summarize_group(const std::vector<const ajar::config::Trial*>& trials, const std::string& key) {
  ajar::config::GroupSummary g;
  g.set_key(key);
  std::vector<double> times, forces;
  double position_error = 0, normal_error = 0;
  unsigned perceived = 0;
  for (const auto* t : trials) {
    g.set_trials(g.trials() + 1);
    const auto o = t->outcome();
    if (t->openable()) {
      g.set_openable(g.openable() + 1);
      if (o == ajar::config::OPENED) g.set_opened(g.opened() + 1);
      if (o == ajar::config::FALSE_LOCKED) g.set_false_locked(g.false_locked() + 1);
    } else {
      g.set_locked_or_blocked(g.locked_or_blocked() + 1);
      if (o == ajar::config::REPORTED_LOCKED || o == ajar::config::REPORTED_BLOCKED) {
        g.set_reported_as_such(g.reported_as_such() + 1);
      }
    }
    if (o == ajar::config::FAILED) g.set_failed(g.failed() + 1);
    if (o == ajar::config::TIMED_OUT) g.set_timed_out(g.timed_out() + 1);
    if (o == ajar::config::OPENED && t->time_to_open() >= 0) times.push_back(t->time_to_open());
    forces.push_back(t->peak_force());
    if (t->peak_force() > kForceLimit) g.set_above_force_limit(g.above_force_limit() + 1);
    if (t->monitor_agrees()) g.set_monitor_agrees(g.monitor_agrees() + 1);
    if (t->perception_check().first_found()) {
      ++perceived;
      position_error += t->perception_check().handle_position_error();
      normal_error += t->perception_check().door_normal_error_deg();
    }
  }
  auto ratio = [](unsigned a, unsigned b) { return b == 0 ? 0.0 : static_cast<double>(a) / b; };
  g.set_success_rate(ratio(g.opened(), g.openable()));
  g.set_locked_detection_rate(ratio(g.reported_as_such(), g.locked_or_blocked()));
  g.set_false_locked_rate(ratio(g.false_locked(), g.openable()));
  double sum = 0;
  for (double x : times) sum += x;
  g.set_mean_time_to_open(times.empty() ? 0.0 : sum / static_cast<double>(times.size()));
  g.set_p90_time_to_open(percentile(times, 90));
  g.set_p90_peak_force(percentile(forces, 90));
  g.set_max_peak_force(forces.empty() ? 0.0 : *std::max_element(forces.begin(), forces.end()));
  g.set_mean_handle_position_error(perceived ? position_error / perceived : 0.0);
  g.set_mean_door_normal_error_deg(perceived ? normal_error / perceived : 0.0);
  return g;
}

ajar::config::Summary summarize(const ajar::config::EvalReport& report) {
  ajar::config::Summary s;
  std::vector<const ajar::config::Trial*> all;
  for (const auto& t : report.trials()) all.push_back(&t);
  *s.mutable_all() = summarize_group(all, "all");
  using Key = std::function<std::string(const ajar::config::Trial&)>;
  auto groups = [&](const Key& key, google::protobuf::RepeatedPtrField<ajar::config::GroupSummary>* out) {
    std::map<std::string, std::vector<const ajar::config::Trial*>> by;
    for (const auto* t : all) by[key(*t)].push_back(t);
    for (const auto& [k, v] : by) *out->Add() = summarize_group(v, k);
  };
  groups([](const auto& t) { return t.fixture() + "/" + t.handle_type(); }, s.mutable_by_handle_type());
  groups([](const auto& t) { return t.fixture() + "/" + t.direction(); }, s.mutable_by_direction());
  groups([](const auto& t) { return t.fixture(); }, s.mutable_by_fixture());
  groups([](const auto& t) { return t.strategy(); }, s.mutable_by_strategy());
  double wall = 0;
  for (const auto* t : all) wall += t->wall_time();
  s.set_wall_time_total(wall);
  s.set_wall_time_mean(all.empty() ? 0.0 : wall / static_cast<double>(all.size()));
  return s;
}

}  // namespace ajar::eval
