#include "ajar/perception/door_motion.hpp"

#include "ajar/perception/door_line.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace ajar::perception {
namespace {
bool valid(float r, const ScanLayout& l) { return std::isfinite(r) && r >= l.range_min && r <= l.range_max; }

double distance_to_segment(double x, double y, const BodyInScan::Segment& s) {
  const double dx = s.bx - s.ax, dy = s.by - s.ay;
  const double len2 = dx * dx + dy * dy;
  const double t = len2 > 0 ? std::clamp(((x - s.ax) * dx + (y - s.ay) * dy) / len2, 0.0, 1.0) : 0.0;
  return std::hypot(x - (s.ax + t * dx), y - (s.ay + t * dy));
}

bool on_body(float r, std::size_t i, const ScanLayout& l, const BodyInScan& body) {
  if (body.segments.empty()) return false;
  const double a = l.angle_min + static_cast<double>(i) * l.angle_increment;
  return body.covers(r * std::cos(a), r * std::sin(a));
}
}  // namespace

bool BodyInScan::covers(double x, double y) const {
  return std::any_of(segments.begin(), segments.end(),
                     [&](const Segment& s) { return distance_to_segment(x, y, s) <= radius; });
}

void DoorMotionDetector::set_reference(const std::vector<float>& ranges, const ScanLayout& layout,
                                       const BodyInScan& body) {
  reference_.resize(ranges.size());
  reference_on_body_.assign(ranges.size(), false);
  for (std::size_t i = 0; i < ranges.size(); ++i) {
    const bool ok = valid(ranges[i], layout);
    reference_[i] = ok ? ranges[i] : std::numeric_limits<float>::quiet_NaN();
    reference_on_body_[i] = ok && on_body(ranges[i], i, layout, body);
  }
  has_reference_ = true;
}

MotionCount DoorMotionDetector::compare(const std::vector<float>& ranges, const ScanLayout& layout,
                                        const BodyInScan& body) const {
  MotionCount c;
  c.reference_valid = has_reference_ && ranges.size() == reference_.size();
  if (!c.reference_valid) return c;
  for (std::size_t i = 0; i < ranges.size(); ++i) {
    if (!std::isfinite(reference_[i]) || !valid(ranges[i], layout)) continue;
    if (reference_on_body_[i] || on_body(ranges[i], i, layout, body)) {
      ++c.masked;
      continue;
    }
    ++c.compared;
    const float change = ranges[i] - reference_[i];
    if (std::abs(change) > threshold_) ++c.moved;
    if (change > threshold_) ++c.receded;
  }
  return c;
}

}  // namespace ajar::perception

namespace ajar::perception {
namespace {

double line_distance(const PlaneLine& l, const Eigen::Vector2d& p) {
  const Eigen::Vector2d d = p - l.point;
  return std::abs(d.x() * l.direction.y() - d.y() * l.direction.x());
}

// Total least squares: the line through the centroid along the principal direction.
PlaneLine tls_line(const std::vector<Eigen::Vector2d>& points, const std::vector<std::size_t>& idx) {
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (std::size_t i : idx) c += points[i];
  c /= static_cast<double>(idx.size());
  double sxx = 0, sxy = 0, syy = 0;
  for (std::size_t i : idx) {
    const Eigen::Vector2d d = points[i] - c;
    sxx += d.x() * d.x();
    sxy += d.x() * d.y();
    syy += d.y() * d.y();
  }
  const double theta = 0.5 * std::atan2(2.0 * sxy, sxx - syy);  // the direction of most spread
  return {c, Eigen::Vector2d(std::cos(theta), std::sin(theta))};
}

std::vector<std::size_t> inliers_of(const PlaneLine& l, const std::vector<Eigen::Vector2d>& points, double dist) {
  std::vector<std::size_t> in;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (line_distance(l, points[i]) <= dist) in.push_back(i);
  return in;
}

// Beam i's point in W, or nothing (no return, or on the robot's body, which is given in S).
std::optional<Eigen::Vector2d> beam_point(float r, std::size_t i, const ScanLayout& l, const ScanPose& X_WS,
                                          const BodyInScan& body) {
  if (!valid(r, l)) return std::nullopt;
  const double a = l.angle_min + static_cast<double>(i) * l.angle_increment;
  const double xs = r * std::cos(a), ys = r * std::sin(a);
  if (!body.segments.empty() && body.covers(xs, ys)) return std::nullopt;
  const double c = std::cos(X_WS.yaw), s = std::sin(X_WS.yaw);
  return Eigen::Vector2d(X_WS.x + c * xs - s * ys, X_WS.y + s * xs + c * ys);
}

// Where two lines meet, or nothing when they are parallel within `min_sin`.
std::optional<Eigen::Vector2d> intersection(const PlaneLine& a, const PlaneLine& b, double min_sin) {
  const double cross = a.direction.x() * b.direction.y() - a.direction.y() * b.direction.x();
  if (std::abs(cross) < min_sin) return std::nullopt;
  const Eigen::Vector2d d = b.point - a.point;
  const double t = (d.x() * b.direction.y() - d.y() * b.direction.x()) / cross;
  return Eigen::Vector2d(a.point + t * a.direction);
}

}  // namespace

std::optional<LineFit> ransac_line(const std::vector<Eigen::Vector2d>& points, double inlier_distance, int iterations,
                                   const std::function<bool(const PlaneLine&)>& accept) {
  const std::size_t n = points.size();
  if (n < 2) return std::nullopt;
  // A fixed-seed generator and plain modulo (not std::uniform_int_distribution, whose output the
  // standard leaves to the library): the same samples, hence the same line, in every run.
  std::mt19937 gen(20240601u);
  std::optional<LineFit> best;
  const auto consider = [&](const PlaneLine& l) {
    if (accept && !accept(l)) return;
    std::vector<std::size_t> in = inliers_of(l, points, inlier_distance);
    if (!best || in.size() > best->inliers.size()) best = LineFit{l, std::move(in)};
  };
  const std::size_t pairs = n * (n - 1) / 2;
  if (pairs <= static_cast<std::size_t>(std::max(iterations, 0))) {
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j) {
        const Eigen::Vector2d d = points[j] - points[i];
        if (d.norm() > 1e-6) consider({points[i], d.normalized()});
      }
  } else {
    for (int k = 0; k < iterations; ++k) {
      const std::size_t i = gen() % n, j = gen() % n;
      const Eigen::Vector2d d = points[j] - points[i];
      if (i == j || d.norm() < 1e-6) continue;
      consider({points[i], d.normalized()});
    }
  }
  if (!best || best->inliers.size() < 2) return std::nullopt;
  // Refine twice: total least squares on the inliers, then the inliers of the refined line
  // (kept only while it is still acceptable and holds no fewer points).
  for (int k = 0; k < 2; ++k) {
    const PlaneLine l = tls_line(points, best->inliers);
    if (accept && !accept(l)) break;
    std::vector<std::size_t> in = inliers_of(l, points, inlier_distance);
    if (in.size() < best->inliers.size()) break;
    best = LineFit{l, std::move(in)};
  }
  return best;
}

bool LeafAngleEstimator::set_reference(const std::vector<float>& ranges, const ScanLayout& layout,
                                       const ScanPose& X_WS, const BodyInScan& body,
                                       const Eigen::Vector2d& designated_W) {
  designated_W_ = designated_W;
  reference_.resize(ranges.size());
  closed_.reset();
  hinge_W_.reset();
  std::vector<Eigen::Vector2d> all, near;
  for (std::size_t i = 0; i < ranges.size(); ++i) {
    reference_[i] = valid(ranges[i], layout) ? ranges[i] : std::numeric_limits<float>::quiet_NaN();
    const auto p = beam_point(ranges[i], i, layout, X_WS, body);
    if (!p) continue;
    all.push_back(*p);
    if ((*p - designated_W).norm() <= params_.closed_radius) near.push_back(*p);
  }
  // Seed 001 IV-A's door line first (the farthest long segment facing the scanner near the
  // designated point): the gripper and forearm at the handle, nearer the scanner, are not it.
  std::string why;
  const auto door = find_door_line(all, designated_W, Eigen::Vector2d(X_WS.x, X_WS.y), X_WS.yaw, DoorLineParams{}, why);
  if (door && door->inliers.size() >= params_.min_closed_inliers) {
    closed_ = PlaneLine{door->point, Eigen::Vector2d(-door->normal.y(), door->normal.x())};
    closed_why_.clear();
    return true;
  }
  // Else the line with the most points near the designated point.
  const auto fit = ransac_line(near, params_.inlier_distance, params_.iterations);
  if (!fit || fit->inliers.size() < params_.min_closed_inliers) {
    closed_why_ = "no closed door line (" + why + "): " + std::to_string(fit ? fit->inliers.size() : 0) + " of " +
                  std::to_string(near.size()) + " reference points near the designated point on a line";
    return false;
  }
  closed_ = fit->line;
  closed_why_.clear();
  return true;
}

LeafAngle LeafAngleEstimator::measure(const std::vector<float>& ranges, const ScanLayout& layout, const ScanPose& X_WS,
                                      const BodyInScan& body) {
  LeafAngle out;
  if (!closed_ || ranges.size() != reference_.size()) {
    out.why = closed_ ? "the scan's beams differ from the reference's" : closed_why_;
    return out;
  }
  out.closed = *closed_;
  const PlaneLine closed = *closed_;
  std::vector<Eigen::Vector2d> moved;
  for (std::size_t i = 0; i < ranges.size(); ++i) {
    if (std::isfinite(reference_[i]) && valid(ranges[i], layout) && std::abs(ranges[i] - reference_[i]) <= threshold_)
      continue;  // the same range as in the reference
    const auto p = beam_point(ranges[i], i, layout, X_WS, body);
    if (!p || (*p - designated_W_).norm() > params_.leaf_radius) continue;
    if (line_distance(closed, *p) <= params_.off_line) continue;
    moved.push_back(*p);
  }
  out.candidates = static_cast<std::uint32_t>(moved.size());
  // The designated point's foot on the closed line: the hinge is within a door's width of it.
  const Eigen::Vector2d foot = closed.point + (designated_W_ - closed.point).dot(closed.direction) * closed.direction;
  const double min_sin = std::sin(params_.min_angle);
  const double max_hinge = params_.max_hinge_distance;
  const auto through_hinge = [&](const PlaneLine& l) {
    const auto h = intersection(closed, l, min_sin);
    if (!h) return false;
    const double d = (*h - foot).norm();
    return d >= params_.min_hinge_distance && d <= max_hinge;
  };
  const auto fit = ransac_line(moved, params_.inlier_distance, params_.iterations, through_hinge);
  if (!fit || fit->inliers.size() < params_.min_leaf_inliers) {
    out.inliers = fit ? static_cast<std::uint32_t>(fit->inliers.size()) : 0;
    out.why = "no leaf line: " + std::to_string(out.inliers) + " of " + std::to_string(moved.size()) +
              " moved points on a line through a hinge";
    return out;
  }
  const Eigen::Vector2d hinge = *intersection(closed, fit->line, min_sin);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  double gap = std::numeric_limits<double>::infinity();
  for (std::size_t i : fit->inliers) {
    const double t = (moved[i] - fit->line.point).dot(fit->line.direction);
    lo = std::min(lo, t);
    hi = std::max(hi, t);
    gap = std::min(gap, (moved[i] - hinge).norm());
  }
  out.inliers = static_cast<std::uint32_t>(fit->inliers.size());
  out.leaf = fit->line;
  const double angle = std::acos(std::clamp(std::abs(closed.direction.dot(fit->line.direction)), 0.0, 1.0));
  if (hi - lo < params_.min_span) {
    out.why = "leaf line too short: " + std::to_string(hi - lo) + " m";
    return out;
  }
  // A leaf's points begin near its hinge, past the stretch still within off_line of the closed
  // line; an arm or a gripper floats free of the hinge its line would have. When the hinge is
  // beyond the scan's view, the leaf can be seen only from the view's edge on: the gap is then
  // measured from where the leaf's line leaves the view (seen on knob doors: the hinge 0.8 m
  // beside a handle the robot stands before, the leaf seen to 0.2-0.4 m short of it, its angle
  // right to a degree).
  const double c = std::cos(X_WS.yaw), sn = std::sin(X_WS.yaw);
  const auto to_S = [&](const Eigen::Vector2d& p_W) {
    return Eigen::Vector2d(c * (p_W.x() - X_WS.x) + sn * (p_W.y() - X_WS.y), -sn * (p_W.x() - X_WS.x) + c * (p_W.y() - X_WS.y));
  };
  const Eigen::Vector2d h_S = to_S(hinge);
  const double bearing = std::atan2(h_S.y(), h_S.x());
  const double view_max = layout.angle_min + static_cast<double>(ranges.size() - 1) * layout.angle_increment;
  double unseen = 0.0;  // [m] of the leaf's line from the hinge to the view's edge
  if (bearing < layout.angle_min || bearing > view_max) {
    const double edge = bearing < layout.angle_min ? layout.angle_min : view_max;
    const PlaneLine edge_ray{Eigen::Vector2d(X_WS.x, X_WS.y), Eigen::Vector2d(std::cos(X_WS.yaw + edge), std::sin(X_WS.yaw + edge))};
    const auto exit = intersection(fit->line, edge_ray, min_sin);
    if (exit && (*exit - edge_ray.point).dot(edge_ray.direction) > 0.0) unseen = (*exit - hinge).norm();
  }
  const double still = params_.off_line / std::max(std::sin(angle), min_sin);  // not yet off the closed line
  const bool reaches_hinge = gap <= std::max(unseen, still) + params_.max_hinge_gap;
  // Seen on a knob pull door: the leaf right to 0.3 degrees up to 15, then its points began 0.5 m
  // from the hinge (the arm across the part near it) and the pull went on by the handle's path,
  // which read 38 degrees with the leaf at 30.
  const bool known_hinge = hinge_W_ && (hinge - *hinge_W_).norm() <= params_.hinge_tolerance;
  if (!reaches_hinge && !known_hinge) {
    out.why = "the line's points begin " + std::to_string(gap) + " m from its hinge: not a leaf";
    return out;
  }
  if (reaches_hinge && angle >= params_.min_hinge_fix_angle) hinge_W_ = hinge;
  out.angle = angle;
  out.valid = true;
  return out;
}

}  // namespace ajar::perception
