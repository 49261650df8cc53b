#include "analysis.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace ajar::bench::control_loop {
namespace {

constexpr double kMs = 1e-6;  // ns -> ms

double median(std::vector<double> v) { return percentiles(std::move(v)).p50; }

// Indices of `v` ordered by `key` (samples arrive in write order per writer, but a tap's
// listener may take two transports' deliveries out of order).
template <class Key>
std::vector<size_t> order_by(const std::vector<Sample>& v, Key key) {
  std::vector<size_t> idx(v.size());
  for (size_t i = 0; i < idx.size(); ++i) idx[i] = i;
  std::stable_sort(idx.begin(), idx.end(), [&](size_t a, size_t b) { return key(v[a]) < key(v[b]); });
  return idx;
}

// The first element of `sorted` (indices into v, ordered by key) whose key is >= t; -1 = none.
template <class Key>
long first_at_or_after(const std::vector<Sample>& v, const std::vector<size_t>& sorted, Key key, int64_t t) {
  auto it = std::lower_bound(sorted.begin(), sorted.end(), t, [&](size_t i, int64_t x) { return key(v[i]) < x; });
  return it == sorted.end() ? -1 : static_cast<long>(*it);
}

// The last element whose key is <= t; -1 = none.
template <class Key>
long last_at_or_before(const std::vector<Sample>& v, const std::vector<size_t>& sorted, Key key, int64_t t) {
  auto it = std::upper_bound(sorted.begin(), sorted.end(), t, [&](int64_t x, size_t i) { return x < key(v[i]); });
  return it == sorted.begin() ? -1 : static_cast<long>(*(it - 1));
}

auto by_stamp = [](const Sample& s) { return s.stamp; };
auto by_written = [](const Sample& s) { return s.written; };
auto by_received = [](const Sample& s) { return s.received; };

struct Chain {
  bool ok = false;
  long ep = -1, torque = -1;
};

}  // namespace

Percentiles percentiles(std::vector<double> ms) {
  Percentiles p;
  p.count = ms.size();
  if (ms.empty()) return p;
  std::sort(ms.begin(), ms.end());
  auto rank = [&](double q) {  // nearest rank
    const size_t r = static_cast<size_t>(std::ceil(q * static_cast<double>(ms.size())));
    return ms[std::min(ms.size() - 1, r == 0 ? 0 : r - 1)];
  };
  p.p50 = rank(0.50);
  p.p99 = rank(0.99);
  p.max = ms.back();
  return p;
}

ControlLoop control_loop(const Recording& r) {
  ControlLoop out;
  std::unordered_map<int64_t, size_t> wrench_of_stamp, raw_of_stamp;
  for (size_t i = 0; i < r.wrench.size(); ++i) wrench_of_stamp[r.wrench[i].stamp] = i;
  for (size_t i = 0; i < r.raw.size(); ++i) raw_of_stamp[r.raw[i].stamp] = i;
  const auto ep_by_stamp = order_by(r.ep, by_stamp);
  const auto torque_by_written = order_by(r.torque, by_written);

  // From a wrench's arrival at the planner to the torque that carries its step's EP.
  auto chain = [&](int64_t wrench_arrival, bool at_write) {
    Chain c;
    c.ep = first_at_or_after(r.ep, ep_by_stamp, by_stamp, wrench_arrival);
    if (c.ep < 0) return c;
    const Sample& ep = r.ep[static_cast<size_t>(c.ep)];
    const int64_t ep_arrival = at_write ? ep.written : ep.received;
    c.torque = first_at_or_after(r.torque, torque_by_written, by_written, ep_arrival + 1);
    c.ok = c.torque >= 0;
    return c;
  };

  std::vector<double> per_sample, per_sample_w, ft_stage, to_step, step_stage, to_arm;
  for (const Sample& raw : r.raw) {
    const auto w = wrench_of_stamp.find(raw.stamp);
    if (w == wrench_of_stamp.end()) {
      ++out.raw_without_wrench;
      continue;
    }
    const Sample& wrench = r.wrench[w->second];
    const Chain c = chain(wrench.received, false);
    const Chain cw = chain(wrench.written, true);
    if (!c.ok || !cw.ok) {
      ++out.unresolved;
      continue;
    }
    const Sample& ep = r.ep[static_cast<size_t>(c.ep)];
    const Sample& torque = r.torque[static_cast<size_t>(c.torque)];
    per_sample.push_back((torque.written - raw.written) * kMs);
    per_sample_w.push_back((r.torque[static_cast<size_t>(cw.torque)].written - raw.written) * kMs);
    ft_stage.push_back((wrench.written - raw.written) * kMs);
    to_step.push_back((ep.stamp - wrench.written) * kMs);
    step_stage.push_back((ep.written - ep.stamp) * kMs);
    to_arm.push_back((torque.written - ep.written) * kMs);
  }
  out.per_sample = percentiles(per_sample);
  out.per_sample_at_write = percentiles(per_sample_w);
  out.ft_sensor_ms = median(ft_stage);
  out.to_planner_step_ms = median(to_step);
  out.planner_step_ms = median(step_stage);
  out.to_arm_torque_ms = median(to_arm);

  // Per planner step: the newest wrench it had, back to its raw sample.
  const auto wrench_by_received = order_by(r.wrench, by_received);
  const auto wrench_by_written = order_by(r.wrench, by_written);
  std::vector<double> freshest, freshest_w;
  for (const Sample& ep : r.ep) {
    for (bool at_write : {false, true}) {
      const long wi = at_write ? last_at_or_before(r.wrench, wrench_by_written, by_written, ep.stamp)
                               : last_at_or_before(r.wrench, wrench_by_received, by_received, ep.stamp);
      if (wi < 0) continue;
      const Sample& wrench = r.wrench[static_cast<size_t>(wi)];
      const auto raw = raw_of_stamp.find(wrench.stamp);
      if (raw == raw_of_stamp.end()) continue;
      const Chain c = chain(at_write ? wrench.written : wrench.received, at_write);
      if (!c.ok) continue;
      const double ms = (r.torque[static_cast<size_t>(c.torque)].written - r.raw[raw->second].written) * kMs;
      (at_write ? freshest_w : freshest).push_back(ms);
    }
  }
  out.freshest = percentiles(freshest);
  out.freshest_at_write = percentiles(freshest_w);
  auto rate = [](const std::vector<Sample>& v) {
    if (v.size() < 2) return 0.0;
    const auto [lo, hi] = std::minmax_element(v.begin(), v.end(), [](const Sample& a, const Sample& b) { return a.written < b.written; });
    return (static_cast<double>(v.size()) - 1.0) / ((hi->written - lo->written) * 1e-9);
  };
  out.ep_rate_hz = rate(r.ep);
  out.raw_rate_hz = rate(r.raw);
  return out;
}

EpcLoop epc_loop(const Recording& r, double nominal_ms) {
  EpcLoop out;
  auto by_sequence = [](const Sample& s) { return static_cast<int64_t>(s.sequence); };
  const auto torque = order_by(r.torque, by_sequence);
  const auto raw = order_by(r.raw, by_sequence);
  std::unordered_map<int64_t, size_t> raw_pos_of_stamp;  // stamp -> position in `raw`
  for (size_t p = 0; p < raw.size(); ++p) raw_pos_of_stamp[r.raw[raw[p]].stamp] = p;

  std::vector<double> periods, jitter;
  for (size_t n = 1; n < torque.size(); ++n) {
    const Sample& a = r.torque[torque[n - 1]];
    const Sample& b = r.torque[torque[n]];
    if (b.sequence != a.sequence + 1) {
      out.bench_lost += b.sequence - a.sequence - 1;
      continue;
    }
    if (b.step <= a.step) continue;  // an answer sent again for the same step (lockstep only)
    out.world_steps += b.step - a.step;
    out.unanswered += b.step - a.step - 1;
    const double period = (b.written - a.written) * kMs;
    periods.push_back(period);
    jitter.push_back(std::fabs(period - nominal_ms));
  }
  // Late: written after the world published the next step (the next raw F/T, written after the
  // step's state and before the world reads its newest command). Judged where the bench saw both.
  for (size_t n : torque) {
    const Sample& t = r.torque[n];
    const auto pos = raw_pos_of_stamp.find(t.stamp);
    if (pos == raw_pos_of_stamp.end() || pos->second + 1 >= raw.size()) continue;
    const Sample& step = r.raw[raw[pos->second]];
    const Sample& next = r.raw[raw[pos->second + 1]];
    if (next.sequence != step.sequence + 1) continue;
    if (t.written > next.written) ++out.late;
  }
  std::vector<double> world;
  for (size_t p = 1; p < raw.size(); ++p) {
    const Sample& a = r.raw[raw[p - 1]];
    const Sample& b = r.raw[raw[p]];
    if (b.sequence == a.sequence + 1) world.push_back(std::fabs((b.written - a.written) * kMs - nominal_ms));
  }
  out.period = percentiles(periods);
  out.jitter = percentiles(jitter);
  out.world_jitter = percentiles(world);
  if (out.world_steps > 0) {
    out.missed_percent = 100.0 * static_cast<double>(out.unanswered + out.late) / static_cast<double>(out.world_steps);
  }
  return out;
}

}  // namespace ajar::bench::control_loop
