#include "ajar/eval/trace_page.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "ajar/eval/judge.hpp"
#include "ajar/eval/svg.hpp"

namespace ajar::eval {
namespace {

using svg::escape;

std::vector<svg::Marker> markers(const TraceSeries& s) {
  std::vector<svg::Marker> m;
  for (const auto& p : s.phases) m.push_back({p.t, p.text, "#777"});
  for (const auto& e : s.events) m.push_back({e.t, e.text, "#c00"});
  return m;
}

}  // namespace

std::string trace_page(const TraceSeries& s, const std::string& title) {
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>" << escape(title) << "</title>\n<style>"
       "body{font-family:sans-serif;margin:20px;max-width:1000px} .heat{margin:4px} table{font-size:12px}"
       "</style></head><body>\n<h1>" << escape(title) << "</h1>\n<p>task " << escape(s.task_id) << ", " << s.messages
    << " messages; times are the samples' stamps (sim time) [s]; grey lines: planner phases, red: monitor events.</p>\n";
  const auto mk = markers(s);
  // Opening against the goal's threshold.
  bool drawer = false;
  for (const auto& t : s.truth) drawer |= t.drawer_travel > 1e-3;
  svg::Series open{drawer ? "drawer travel [m]" : "door angle [deg]", "#1f77b4", {}, {}};
  svg::Series latch{"handle [deg]", "#999", {}, {}};
  for (const auto& t : s.truth) {
    open.x.push_back(t.t);
    open.y.push_back(drawer ? t.drawer_travel : t.door_angle * 180 / M_PI);
    if (!drawer) { latch.x.push_back(t.t); latch.y.push_back(t.latch_angle * 180 / M_PI); }
  }
  svg::PlotOptions o;
  o.title = drawer ? "drawer travel (sim/truth) against the goal, 25 cm" : "door angle (sim/truth) against the goal, 35 deg";
  o.x_label = "sim time [s]";
  o.y_label = drawer ? "[m]" : "[deg]";
  o.markers = mk;
  o.hlines = {drawer ? kDrawerOpenedTravel : 35.0};
  h << svg::line_plot({open, latch}, o);
  // Forces and torques at the wrist, in W.
  const char* colours[3] = {"#d62728", "#2ca02c", "#1f77b4"};
  const char* axes[3] = {"x", "y", "z"};
  std::vector<svg::Series> forces, torques;
  svg::Series norm{"|f|", "#000", {}, {}};
  for (int i = 0; i < 3; ++i) {
    forces.push_back({std::string("f") + axes[i], colours[i], {}, {}});
    torques.push_back({std::string("tau") + axes[i], colours[i], {}, {}});
  }
  for (const auto& w : s.wrench) {
    for (int i = 0; i < 3; ++i) {
      forces[i].x.push_back(w.t); forces[i].y.push_back(w.f[i]);
      torques[i].x.push_back(w.t); torques[i].y.push_back(w.tau[i]);
    }
    norm.x.push_back(w.t);
    norm.y.push_back(std::sqrt(w.f[0] * w.f[0] + w.f[1] * w.f[1] + w.f[2] * w.f[2]));
  }
  forces.push_back(norm);
  o.title = "force at the wrist (ft/wrench_world, W); limit 45 N";
  o.y_label = "[N]";
  o.hlines = {kForceLimit};
  h << svg::line_plot(forces, o);
  o.title = "torque at the wrist (ft/wrench_world, W, about the sensor origin)";
  o.y_label = "[N m]";
  o.hlines = {};
  h << svg::line_plot(torques, o);
  // Commanded (equilibrium) and measured gripper position.
  std::vector<svg::Series> pose;
  for (int i = 0; i < 3; ++i) {
    pose.push_back({std::string(axes[i]) + " measured", colours[i], {}, {}});
    pose.push_back({std::string(axes[i]) + " commanded", i == 0 ? "#f4a3a3" : i == 1 ? "#a3e0a3" : "#a3c4f4", {}, {}});
  }
  for (const auto& p : s.gripper) {
    for (int i = 0; i < 3; ++i) {
      pose[2 * i].x.push_back(p.t); pose[2 * i].y.push_back(p.measured[i]);
      pose[2 * i + 1].x.push_back(p.t); pose[2 * i + 1].y.push_back(p.equilibrium[i]);
    }
  }
  o.title = "gripper position: measured (arm/gripper_pose X_WG) and commanded (X_WG_eq), W";
  o.y_label = "[m]";
  h << svg::line_plot(pose, o);
  // Phase timeline and events.
  h << "<h2>Phases and events</h2>\n<table><tr><th>sim time [s]</th><th>planner</th><th>monitor</th></tr>\n";
  size_t i = 0, j = 0;
  while (i < s.phases.size() || j < s.events.size()) {
    const bool phase = j >= s.events.size() || (i < s.phases.size() && s.phases[i].t <= s.events[j].t);
    const auto& l = phase ? s.phases[i++] : s.events[j++];
    char t[32];
    std::snprintf(t, sizeof t, "%.2f", l.t);
    h << "<tr><td>" << t << "</td><td>" << (phase ? escape(l.text) : "") << "</td><td>" << (phase ? "" : escape(l.text))
      << "</td></tr>\n";
  }
  h << "</table>\n<h2>Tactile pressure at key moments</h2>\n<p>four modules of 7 x 4 cells: finger A upper, lower; "
       "finger B upper, lower (row 0 at the fingertip); scale to the largest cell of each image.</p>\n<div>";
  for (const auto& f : s.tactile) {
    float max = 0;
    for (float p : f.pressure) max = std::max(max, p);
    char t[96];
    std::snprintf(t, sizeof t, "%.2f s %s (max %.0f kPa)", f.t, f.label.c_str(), max);
    h << "<div style=\"display:inline-block;margin:6px;vertical-align:top\"><div style=\"font-size:11px\">" << escape(t)
      << "</div>";
    for (int m = 0; m < 4; ++m) {
      std::vector<float> cells(f.pressure.begin() + std::min<size_t>(f.pressure.size(), 28 * m),
                               f.pressure.begin() + std::min<size_t>(f.pressure.size(), 28 * (m + 1)));
      h << svg::heat_map(cells, 7, 4, max, "m" + std::to_string(m));
    }
    h << "</div>";
  }
  h << "</div>\n</body></html>\n";
  return h.str();
}

void write_trace_page(const std::string& trace, const std::string& html, const std::string& title) {
  const TraceSeries s = read_trace(trace);
  std::ofstream out(html);
  if (!out) throw std::runtime_error(html + ": cannot write");
  out << trace_page(s, title.empty() ? trace : title);
}

}  // namespace ajar::eval
