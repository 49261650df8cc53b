#include "ajar/perception/scan.hpp"

#include <cmath>
#include <limits>

namespace ajar::perception {

std::vector<Eigen::Vector2d> scan_points_W(const std::vector<float>& ranges, double angle_min,
                                           double angle_increment, double range_min, double range_max,
                                           const ScanPose& pose) {
  std::vector<Eigen::Vector2d> out;
  out.reserve(ranges.size());
  for (std::size_t i = 0; i < ranges.size(); ++i) {
    const double r = ranges[i];
    if (!std::isfinite(r) || r < range_min || r > range_max) continue;
    const double a = pose.yaw + angle_min + angle_increment * static_cast<double>(i);
    out.emplace_back(pose.x + r * std::cos(a), pose.y + r * std::sin(a));
  }
  return out;
}

ScanPose camera_scan_pose(const FrameView& f) {
  const Eigen::Vector3d z = f.X_WC.linear().col(2);
  return {f.X_WC.translation().x(), f.X_WC.translation().y(), std::atan2(z.y(), z.x())};
}

std::vector<Eigen::Vector2d> scan_from_depth(const FrameView& f, double height, double band, int beams,
                                             std::vector<float>* ranges_out, ScanReturn keep) {
  const ScanPose pose = camera_scan_pose(f);
  const double half_fov = std::atan2(0.5 * f.width, f.K.fx) + 0.05;
  const double inc = 2 * half_fov / std::max(beams, 1);
  std::vector<float> best(static_cast<std::size_t>(std::max(beams, 1)), std::numeric_limits<float>::quiet_NaN());
  std::vector<Eigen::Vector2d> pts(best.size());
  // Only rows that can reach the band are visited: a box around the band in front of the camera.
  const Eigen::Vector3d c = f.X_WC.translation();
  const Eigen::Vector3d lo(c.x() - 6.0, c.y() - 6.0, height - band), hi(c.x() + 6.0, c.y() + 6.0, height + band);
  for (const auto& p : points_in_box(f, lo, hi)) {
    const double dx = p.x() - pose.x, dy = p.y() - pose.y;
    double a = std::atan2(dy, dx) - pose.yaw;
    a = std::atan2(std::sin(a), std::cos(a));
    const int i = static_cast<int>((a + half_fov) / inc);
    if (i < 0 || i >= beams) continue;
    const float r = static_cast<float>(std::hypot(dx, dy));
    auto& b = best[static_cast<std::size_t>(i)];
    if (std::isnan(b) || (keep == ScanReturn::kNearest ? r < b : r > b)) {
      b = r;
      pts[static_cast<std::size_t>(i)] = Eigen::Vector2d(p.x(), p.y());
    }
  }
  std::vector<Eigen::Vector2d> out;
  for (std::size_t i = 0; i < best.size(); ++i)
    if (std::isfinite(best[i])) out.push_back(pts[i]);
  if (ranges_out) *ranges_out = best;
  return out;
}

}  // namespace ajar::perception
