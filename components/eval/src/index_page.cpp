#include "ajar/eval/index_page.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "ajar/eval/judge.hpp"
#include "ajar/eval/svg.hpp"
#include "ajar/eval/tables.hpp"

namespace ajar::eval {
namespace {

using svg::escape;

std::string f1(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f", v);
  return b;
}

std::string success_bars(const google::protobuf::RepeatedPtrField<ajar::config::GroupSummary>& groups,
                         const std::string& title) {
  std::vector<svg::Bar> bars;
  for (const auto& g : groups) {
    if (g.openable() == 0) continue;
    bars.push_back({g.key(), 100.0 * g.success_rate(), std::to_string(g.opened()) + "/" + std::to_string(g.openable())});
  }
  svg::PlotOptions o;
  o.title = title;
  o.y_label = "opened [%]";
  o.width = 560;
  return svg::bar_chart(bars, o, 100);
}

}  // namespace

std::string trial_page_of(const ajar::config::Trial& t) {
  const std::string& trace = t.trace();
  if (trace.size() < 5 || trace.substr(trace.size() - 5) != ".mcap") return "";
  return trace.substr(0, trace.size() - 5) + ".html";
}

std::string index_page(const ajar::config::EvalReport& r) {
  std::ostringstream h;
  const auto& o = r.options();
  h << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>ajar eval</title>\n<style>"
       "body{font-family:sans-serif;margin:20px;max-width:1300px} pre{background:#f6f6f6;padding:8px;overflow-x:auto}"
       "table{border-collapse:collapse;font-size:12px} td,th{border:1px solid #ccc;padding:2px 6px;text-align:right}"
       "td:nth-child(2),th:nth-child(2){text-align:left} .OPENED{background:#dfd} .FAILED,.FALSE_LOCKED{background:#fdd}"
       ".TIMED_OUT{background:#ffd} .REPORTED_LOCKED,.REPORTED_BLOCKED{background:#ddf}</style></head><body>\n";
  h << "<h1>ajar eval</h1>\n<p>seed " << o.seed() << ", " << (o.worlds() ? std::to_string(o.worlds()) + " random worlds"
                                                                          : std::to_string(o.world_files_size()) + " world files")
    << ", strategies";
  for (const auto& s : o.strategies()) h << ' ' << escape(s);
  h << ", perception " << escape(o.perception()) << ", sim-time limit " << f1(o.sim_time_limit()) << " s, deployment "
    << escape(o.deployment()) << (o.shard().empty() ? "" : ", shard " + escape(o.shard())) << "; " << r.trials_size() << " of "
    << o.total_trials() << " trials; wall time " << f1(r.summary().wall_time_total()) << " s ("
    << f1(r.summary().wall_time_mean()) << " s per trial). Outcomes are judged from sim/truth (door at least 35 degrees, "
    << "drawer at least 25 cm); the monitor's verdict is shown beside them.</p>\n";
  h << "<h2>Summary</h2>\n<pre>" << escape(summary_table(r)) << "</pre>\n";
  h << "<h2>Per door type (seed 001 Table I shape)</h2>\n<pre>" << escape(stage_table(r)) << "</pre>\n";
  h << "<h2>Perception against the truth</h2>\n<pre>" << escape(perception_table(r)) << "</pre>\n";
  if (o.strategies_size() > 1) h << "<h2>Strategies (seed 000)</h2>\n<pre>" << escape(strategy_table(r)) << "</pre>\n";
  h << "<h2>Success per handle type and direction</h2>\n<div>" << success_bars(r.summary().by_handle_type(), "per handle type")
    << success_bars(r.summary().by_direction(), "per direction") << "</div>\n";
  std::vector<double> times, forces;
  for (const auto& t : r.trials()) {
    if (t.outcome() == ajar::config::OPENED && t.time_to_open() >= 0) times.push_back(t.time_to_open());
    forces.push_back(t.peak_force());
  }
  svg::PlotOptions ho;
  ho.width = 560;
  ho.title = "time to open (opened trials)";
  ho.x_label = "[s] from the goal";
  ho.y_label = "trials";
  const double t_hi = std::max(20.0, std::ceil(o.sim_time_limit() / 10) * 10);
  h << "<h2>Distributions</h2>\n<div>" << svg::histogram(times, 0, t_hi, 10, ho);
  ho.title = "peak force at the wrist (every trial; limit 45 N)";
  ho.x_label = "[N]";
  h << svg::histogram(forces, 0, 60, 12, ho) << "</div>\n";
  h << "<h2>Trials</h2>\n<table><tr><th>#</th><th>world</th><th>type</th><th>dir</th><th>state</th><th>strategy</th>"
       "<th>outcome</th><th>monitor</th><th>max open</th><th>t_open [s]</th><th>peak [N]</th><th>retries</th>"
       "<th>fail phase</th><th>grip err [cm]</th><th>wall [s]</th><th>files</th></tr>\n";
  for (const auto& t : r.trials()) {
    const std::string out = outcome_name(t.outcome());
    const bool drawer = t.fixture() == "drawer";
    h << "<tr class=\"" << out << "\"><td>" << t.index() << "</td><td>" << escape(t.world()) << "</td><td>"
      << escape(t.fixture() + "/" + t.handle_type()) << "</td><td>" << escape(t.direction()) << "</td><td>"
      << (t.locked() ? "locked" : t.blocked() ? "blocked" : "free") << "</td><td>" << escape(t.strategy()) << "</td><td>"
      << out << "</td><td>" << escape(t.monitor_final_event().empty() ? "-" : t.monitor_final_event()) << "</td><td>"
      << (drawer ? f1(100 * t.max_opening()) + " cm" : f1(t.max_opening() * 180 / M_PI) + " deg") << "</td><td>"
      << (t.time_to_open() >= 0 ? f1(t.time_to_open()) : "-") << "</td><td>" << f1(t.peak_force()) << "</td><td>"
      << t.retries() << "</td><td>" << escape(t.failure_phase().empty() ? "-" : t.failure_phase()) << "</td><td>"
      << (t.perception_check().first_found() ? f1(100 * t.perception_check().handle_position_error()) : "not found")
      << "</td><td>" << f1(t.wall_time()) << "</td><td>";
    const std::string page = trial_page_of(t);
    if (!page.empty()) h << "<a href=\"" << escape(page) << "\">report</a> <a href=\"" << escape(t.trace()) << "\">mcap</a> ";
    if (!t.log().empty()) h << "<a href=\"" << escape(t.log()) << "\">log</a>";
    h << "</td></tr>\n";
  }
  h << "</table>\n</body></html>\n";
  return h.str();
}

}  // namespace ajar::eval
