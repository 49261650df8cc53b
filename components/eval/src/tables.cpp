#include "ajar/eval/tables.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <vector>

namespace ajar::eval {
namespace {

using Row = std::vector<std::string>;

// Columns padded to their widest cell, the first left-aligned, the others right-aligned.
std::string format(const std::vector<Row>& rows) {
  std::vector<size_t> w;
  for (const auto& r : rows) {
    if (w.size() < r.size()) w.resize(r.size(), 0);
    for (size_t i = 0; i < r.size(); ++i) w[i] = std::max(w[i], r[i].size());
  }
  std::ostringstream s;
  for (size_t k = 0; k < rows.size(); ++k) {
    const auto& r = rows[k];
    for (size_t i = 0; i < r.size(); ++i) {
      const std::string pad(w[i] - r[i].size(), ' ');
      s << (i ? "  " : "") << (i == 0 ? r[i] + pad : pad + r[i]);
    }
    s << '\n';
    if (k == 0) {
      size_t total = 0;
      for (size_t x : w) total += x + 2;
      s << std::string(total - 2, '-') << '\n';
    }
  }
  return s.str();
}

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}
std::string frac(unsigned a, unsigned b) { return b == 0 ? "-" : std::to_string(a) + "/" + std::to_string(b); }
std::string pct(double r, unsigned n) { return n == 0 ? "-" : fmt("%.0f %%", 100 * r); }

bool visited_any(const ajar::config::Trial& t, std::initializer_list<const char*> phases) {
  for (const auto& v : t.phases()) {
    for (const char* p : phases) if (v.phase() == p) return true;
  }
  return false;
}

}  // namespace

std::string outcome_name(ajar::config::TrialOutcome o) { return ajar::config::TrialOutcome_Name(o); }

std::string trials_table(const ajar::config::EvalReport& r) {
  std::vector<Row> rows{{"#", "world", "type", "dir", "state", "strategy", "outcome", "monitor", "open", "t_open [s]",
                         "peak [N]", "retries", "fail phase", "wall [s]"}};
  for (const auto& t : r.trials()) {
    const bool drawer = t.fixture() == "drawer";
    rows.push_back({std::to_string(t.index()), t.world(), t.fixture() + "/" + t.handle_type(), t.direction(),
                    t.locked() ? "locked" : t.blocked() ? "blocked" : "free", t.strategy(), outcome_name(t.outcome()),
                    t.monitor_final_event().empty() ? "-" : t.monitor_final_event(),
                    drawer ? fmt("%.2f m", t.max_opening()) : fmt("%.0f deg", t.max_opening() * 180 / M_PI),
                    t.time_to_open() >= 0 ? fmt("%.1f", t.time_to_open()) : "-", fmt("%.1f", t.peak_force()),
                    std::to_string(t.retries()), t.failure_phase().empty() ? "-" : t.failure_phase(),
                    fmt("%.0f", t.wall_time())});
  }
  return format(rows);
}

std::string stage_table(const ajar::config::EvalReport& r) {
  struct Counts { unsigned n = 0, approach = 0, touch = 0, operate = 0, openable = 0, open = 0, locked_ok = 0; };
  std::map<std::string, Counts> by;
  for (const auto& t : r.trials()) {
    for (const std::string& key : {t.fixture() + "/" + t.handle_type() + "/" + t.direction(), std::string("all")}) {
      Counts& c = by[key];
      ++c.n;
      if (visited_any(t, {"GRASP", "OPERATE_HANDLE", "OPEN", "CHECK"})) ++c.approach;
      if (t.perception_check().first_found() && t.perception_check().handle_position_error() <= 0.03 &&
          visited_any(t, {"OPERATE_HANDLE", "OPEN", "CHECK"})) {
        ++c.touch;
      }
      if (visited_any(t, {"OPEN"})) ++c.operate;
      if (t.openable()) {
        ++c.openable;
        if (t.outcome() == ajar::config::OPENED) ++c.open;
      }
      const bool said_cannot = t.outcome() == ajar::config::REPORTED_LOCKED || t.outcome() == ajar::config::REPORTED_BLOCKED;
      if (t.openable() ? t.outcome() != ajar::config::FALSE_LOCKED : said_cannot) ++c.locked_ok;
    }
  }
  std::vector<Row> rows{{"door type", "trials", "approach", "segment+touch", "operate handle", "open", "determine if locked"}};
  for (const auto& [k, c] : by) {
    if (k == "all") continue;
    rows.push_back({k, std::to_string(c.n), frac(c.approach, c.n), frac(c.touch, c.n), frac(c.operate, c.n),
                    frac(c.open, c.openable), frac(c.locked_ok, c.n)});
  }
  const Counts& a = by["all"];
  rows.push_back({"all", std::to_string(a.n), frac(a.approach, a.n), frac(a.touch, a.n), frac(a.operate, a.n),
                  frac(a.open, a.openable), frac(a.locked_ok, a.n)});
  return format(rows);
}

std::string summary_table(const ajar::config::EvalReport& r) {
  std::vector<Row> rows{{"group", "trials", "success", "locked det.", "false locked", "t_open mean", "t_open p90",
                         "peak p90", "peak max", ">45 N", "monitor agrees"}};
  auto add = [&](const ajar::config::GroupSummary& g) {
    rows.push_back({g.key(), std::to_string(g.trials()),
                    frac(g.opened(), g.openable()) + (g.openable() ? " (" + pct(g.success_rate(), 1) + ")" : ""),
                    frac(g.reported_as_such(), g.locked_or_blocked()), frac(g.false_locked(), g.openable()),
                    g.opened() ? fmt("%.1f s", g.mean_time_to_open()) : "-",
                    g.opened() ? fmt("%.1f s", g.p90_time_to_open()) : "-", fmt("%.1f N", g.p90_peak_force()),
                    fmt("%.1f N", g.max_peak_force()), std::to_string(g.above_force_limit()),
                    frac(g.monitor_agrees(), g.trials())});
  };
  const auto& s = r.summary();
  add(s.all());
  for (const auto& g : s.by_handle_type()) add(g);
  for (const auto& g : s.by_direction()) add(g);
  return format(rows);
}

std::string strategy_table(const ajar::config::EvalReport& r) {
  std::vector<Row> rows{{"strategy", "trials", "success", "false locked", "t_open mean", "peak p90", "peak max"}};
  for (const auto& g : r.summary().by_strategy()) {
    rows.push_back({g.key(), std::to_string(g.trials()), frac(g.opened(), g.openable()),
                    frac(g.false_locked(), g.openable()), g.opened() ? fmt("%.1f s", g.mean_time_to_open()) : "-",
                    fmt("%.1f N", g.p90_peak_force()), fmt("%.1f N", g.max_peak_force())});
  }
  return format(rows);
}

std::string perception_table(const ajar::config::EvalReport& r) {
  struct Counts { unsigned n = 0, found = 0, type = 0; double grip = 0, normal = 0; };
  std::map<std::string, Counts> by;
  for (const auto& t : r.trials()) {
    for (const std::string& key : {t.fixture() + "/" + t.handle_type(), std::string("~all")}) {
      Counts& c = by[key];
      ++c.n;
      const auto& p = t.perception_check();
      if (!p.first_found()) continue;
      ++c.found;
      if (p.handle_type_right()) ++c.type;
      c.grip += p.handle_position_error();
      c.normal += p.door_normal_error_deg();
    }
  }
  std::vector<Row> rows{{"handle type", "trials", "found", "type right", "grip error", "normal error"}};
  for (const auto& [k, c] : by) {
    rows.push_back({k == "~all" ? "all" : k, std::to_string(c.n), frac(c.found, c.n), frac(c.type, c.found),
                    c.found ? fmt("%.1f cm", 100 * c.grip / c.found) : "-", c.found ? fmt("%.1f deg", c.normal / c.found) : "-"});
  }
  return format(rows);
}

}  // namespace ajar::eval
