#include "ajar/perception/door_motion.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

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
