#include "ajar/eval/perception_scoring.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "ajar/eval/summary.hpp"  // percentile (nearest rank), as `ajar eval` reports
#include "ajar/sim/world_truth.hpp"

namespace ajar::eval {
namespace {

using ajar::perception::HingeSide;
using ajar::perception::Observation;

Eigen::Vector3d vec(const ajar::sim::Vec3& v) { return {v[0], v[1], v[2]}; }

double angle_deg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  if (a.norm() <= 0 || b.norm() <= 0) return 180.0;
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) * 180.0 / M_PI;
}

std::string hinge_name(HingeSide s) {
  return s == HingeSide::kLeft ? "left" : s == HingeSide::kRight ? "right" : "unknown";
}

double rate(unsigned n, unsigned of) { return of ? static_cast<double>(n) / of : 0.0; }

}  // namespace

bool same_handle_type(const std::string& world_type, const std::string& seen) {
  if (world_type == "pull_handle") return seen == "pull" || seen == "pull_handle";
  return world_type == seen;
}

std::string distance_band(double d) {
  if (d < 1.0) return "0.00-1.00 m";  // the names sort in distance order
  if (d < 1.25) return "1.00-1.25 m";
  if (d < 1.5) return "1.25-1.50 m";
  return "1.50 m and more";
}

void describe_truth(const ajar::config::World& world, const Eigen::Vector3d& p_WC, const Eigen::Vector3d& forward_W,
                    ajar::config::PerceptionRow& row) {
  const ajar::sim::HandleTruth t = ajar::sim::handle_truth(world);
  row.set_world(world.name());
  row.set_fixture(t.fixture);
  row.set_handle_type(t.handle_type);
  row.set_hinge(world.has_door() ? (world.door().hinge() == ajar::config::HINGE_LEFT ? "left" : "right") : "");
  const Eigen::Vector3d g = vec(t.grip_point_W);
  row.set_distance((g - p_WC).head<2>().norm());
  row.set_handle_height(g.z());
  // The camera looks towards the door: its forward axis against the reversed normal, on the floor.
  Eigen::Vector3d f = forward_W, n = -vec(t.door_normal_W);
  f.z() = 0;
  n.z() = 0;
  row.set_view_angle_deg(angle_deg(f, n));
}

void score_observation(const ajar::config::World& world, const Observation& obs, ajar::config::PerceptionRow& row) {
  const ajar::sim::HandleTruth t = ajar::sim::handle_truth(world);
  row.set_found(obs.found);
  row.set_reason(obs.reason);
  row.set_confidence(obs.confidence);
  if (!obs.found) return;
  row.set_seen_type(obs.handle_type);
  row.set_type_right(same_handle_type(t.handle_type, obs.handle_type));
  row.set_grip_error_m(ajar::sim::distance_to_segment({obs.grasp_point_W.x(), obs.grasp_point_W.y(), obs.grasp_point_W.z()},
                                                      t.segment_a_W, t.segment_b_W));
  row.set_normal_error_deg(angle_deg(obs.door_normal_W, vec(t.door_normal_W)));
  row.set_seen_hinge(hinge_name(obs.hinge_side));
  row.set_hinge_right(!row.hinge().empty() && row.seen_hinge() == row.hinge());
  row.set_seen_fixture(obs.fixture);
  row.set_fixture_right(obs.fixture == t.fixture);
  for (int i = 0; i < 3; ++i) row.add_grasp_point_w(obs.grasp_point_W[i]);
}

ajar::config::PerceptionStats summarize_rows(const std::vector<const ajar::config::PerceptionRow*>& rows,
                                             bool breakdown) {
  ajar::config::PerceptionStats s;
  unsigned found = 0, type = 0, doors = 0, hinge = 0, fixture = 0, within = 0;
  std::vector<double> grip, normal, ms;
  std::map<std::string, std::vector<const ajar::config::PerceptionRow*>> by_type, by_distance;
  for (const auto* r : rows) {
    ms.push_back(r->wall_ms());
    if (r->fixture() == "door") ++doors;
    if (breakdown) {
      by_type[r->fixture() + "/" + r->handle_type()].push_back(r);
      by_distance[distance_band(r->distance())].push_back(r);
    }
    if (!r->found()) continue;
    ++found;
    type += r->type_right();
    hinge += r->fixture() == "door" && r->hinge_right();
    fixture += r->fixture_right();
    within += r->grip_error_m() <= 0.015;
    grip.push_back(r->grip_error_m());
    normal.push_back(r->normal_error_deg());
  }
  const unsigned n = static_cast<unsigned>(rows.size());
  s.set_frames(n);
  s.set_found(found);
  s.set_found_rate(rate(found, n));
  s.set_type_rate(rate(type, n));
  s.set_grip_error_p95_m(percentile(grip, 95));
  s.set_normal_error_p95_deg(percentile(normal, 95));
  s.set_door_frames(doors);
  s.set_hinge_side_rate(rate(hinge, doors));
  s.set_fixture_rate(rate(fixture, n));
  s.set_wall_ms_median(percentile(ms, 50));
  s.set_grip_within_15mm_rate(rate(within, n));
  for (const auto& [k, v] : by_type) (*s.mutable_per_handle_type())[k] = summarize_rows(v, false);
  for (const auto& [k, v] : by_distance) (*s.mutable_per_distance())[k] = summarize_rows(v, false);
  return s;
}

}  // namespace ajar::eval
