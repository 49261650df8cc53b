// The campaign's tables (plain text, fixed-width, as `ajar eval` prints its own).
#include <cstdio>
#include <map>
#include <sstream>

#include "ajar/eval/perception_campaign.hpp"

namespace ajar::eval {
namespace {

std::string pct(double r) {
  char b[16];
  std::snprintf(b, sizeof b, "%.1f %%", 100.0 * r);
  return b;
}

std::string num(double v, const char* fmt) {
  char b[32];
  std::snprintf(b, sizeof b, fmt, v);
  return b;
}

void header(std::ostringstream& out, const char* first) {
  char b[256];
  std::snprintf(b, sizeof b, "%-24s %6s %9s %9s %12s %12s %9s %9s %8s\n", first, "frames", "found", "type",
                "grip p95 mm", "normal p95", "hinge", "fixture", "ms med");
  out << b << std::string(104, '-') << "\n";
}

void line(std::ostringstream& out, const std::string& name, const ajar::config::PerceptionStats& s) {
  char b[256];
  std::snprintf(b, sizeof b, "%-24s %6u %9s %9s %12s %12s %9s %9s %8s\n", name.c_str(), s.frames(),
                pct(s.found_rate()).c_str(), pct(s.type_rate()).c_str(),
                s.found() ? num(s.grip_error_p95_m() * 1000, "%.1f").c_str() : "-",
                s.found() ? (num(s.normal_error_p95_deg(), "%.2f") + " deg").c_str() : "-",
                s.door_frames() ? pct(s.hinge_side_rate()).c_str() : "-", pct(s.fixture_rate()).c_str(),
                num(s.wall_ms_median(), "%.1f").c_str());
  out << b;
}

// Protobuf maps have no defined order: the tables list keys sorted.
std::map<std::string, ajar::config::PerceptionStats> sorted(
    const google::protobuf::Map<std::string, ajar::config::PerceptionStats>& m) {
  return {m.begin(), m.end()};
}

}  // namespace

std::string perception_tables(const ajar::config::PerceptionCampaignReport& r) {
  std::ostringstream out;
  out << "Perception against the truth: " << r.options().worlds() << " worlds, seed " << r.options().seed()
      << ", Kinect rendered by " << r.options().renderer() << " at 640/" << r.options().kinect_downsample()
      << "; rates over all frames (hinge: doors only), errors over the frames found, ms = detect() on one core\n\n";
  header(out, "strategy");
  for (const auto& [s, st] : sorted(r.per_strategy())) line(out, s, st);
  for (const auto& [s, st] : sorted(r.per_strategy())) {
    out << "\n" << s << " per handle type (seed 002 Table I form)\n";
    header(out, "fixture/handle");
    for (const auto& [t, ts] : sorted(st.per_handle_type())) line(out, t, ts);
    out << "\n" << s << " per distance (camera to grip point, on the floor)\n";
    header(out, "distance");
    for (const auto& [d, ds] : sorted(st.per_distance())) line(out, d, ds);
  }
  bool any = false;
  for (const auto& row : r.rows()) {
    if (row.found() && row.type_right()) continue;
    if (!any) out << "\nFrames not found or of the wrong type\n";
    any = true;
    out << "  " << row.strategy() << " world " << row.index() << " (" << row.world() << ", " << row.fixture() << "/"
        << row.handle_type() << ", " << num(row.distance(), "%.2f") << " m, " << num(row.view_angle_deg(), "%.1f")
        << " deg, handle at " << num(row.handle_height(), "%.2f") << " m): "
        << (row.found() ? "seen as " + row.seen_type() : "not found: " + row.reason()) << "\n";
  }
  return out.str();
}

}  // namespace ajar::eval
