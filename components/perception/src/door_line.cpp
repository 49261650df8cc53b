#include "ajar/perception/door_line.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

#include <opencv2/imgproc.hpp>

namespace ajar::perception {
namespace {

double point_segment_distance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / std::max(ab.squaredNorm(), 1e-12), 0.0, 1.0);
  return (a + t * ab - p).norm();
}

// Total least squares line through `pts`: centroid and unit direction.
void fit_line(const std::vector<Eigen::Vector2d>& pts, Eigen::Vector2d& centroid, Eigen::Vector2d& dir) {
  centroid.setZero();
  for (const auto& p : pts) centroid += p;
  centroid /= static_cast<double>(pts.size());
  Eigen::Matrix2d C = Eigen::Matrix2d::Zero();
  for (const auto& p : pts) C += (p - centroid) * (p - centroid).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(C);
  dir = es.eigenvectors().col(1);
}

}  // namespace

std::optional<DoorLine> find_door_line(const std::vector<Eigen::Vector2d>& scan_W,
                                       const Eigen::Vector2d& designated_xy, const Eigen::Vector2d& robot_xy,
                                       double robot_heading, const DoorLineParams& prm, std::string& why) {
  if (scan_W.size() < 10) {
    why = "the planar scan has only " + std::to_string(scan_W.size()) + " valid points";
    return std::nullopt;
  }
  // Draw the scan within 3 m of the designated point into an image of `resolution` pixels.
  const double R = 3.0, res = prm.resolution;
  const Eigen::Vector2d origin = designated_xy - Eigen::Vector2d(R, R);
  const int size = static_cast<int>(2 * R / res);
  cv::Mat img = cv::Mat::zeros(size, size, CV_8UC1);
  int drawn = 0;
  for (const auto& p : scan_W) {
    const int c = static_cast<int>((p.x() - origin.x()) / res), r = static_cast<int>((p.y() - origin.y()) / res);
    if (c < 0 || r < 0 || c >= size || r >= size) continue;
    img.at<std::uint8_t>(r, c) = 255;
    ++drawn;
  }
  if (drawn < 10) {
    why = "fewer than 10 scan points within 3 m of the designated point";
    return std::nullopt;
  }
  // A door 1.1 m and more away, seen at a slight angle, scatters its scan points over 2-3 pixels
  // across the line (Kinect noise plus the disparity step: about 1 cm at 1.2 m), and the
  // probabilistic Hough transform, which follows a line 1 pixel wide, broke it into pieces
  // shorter than min_length ("0 segments"). Thickening the drawn points by one pixel makes
  // that scatter one connected band; the fit below uses the points themselves, not the band.
  cv::dilate(img, img, cv::Mat::ones(3, 3, CV_8UC1));
  std::vector<cv::Vec4i> segments;
  const double min_len_px = prm.min_length / res;
  cv::HoughLinesP(img, segments, 1.0, M_PI / 360.0, static_cast<int>(0.3 * min_len_px), min_len_px, 4.0);
  const Eigen::Vector2d heading(std::cos(robot_heading), std::sin(robot_heading));
  const double cos_max = std::cos(prm.max_facing_angle);
  // Seed 001: of the segments that pass, the farthest (doors are recessed or flush with the wall).
  double best_dist = -1;
  Eigen::Vector2d best_a = Eigen::Vector2d::Zero(), best_b = Eigen::Vector2d::Zero();
  int rejected_far = 0, rejected_angle = 0;
  for (const auto& s : segments) {
    const Eigen::Vector2d a = origin + res * Eigen::Vector2d(s[0] + 0.5, s[1] + 0.5);
    const Eigen::Vector2d b = origin + res * Eigen::Vector2d(s[2] + 0.5, s[3] + 0.5);
    if ((b - a).norm() < prm.min_length) continue;
    if (point_segment_distance(designated_xy, a, b) > prm.max_distance) { ++rejected_far; continue; }
    const Eigen::Vector2d dir = (b - a).normalized();
    const Eigen::Vector2d normal(-dir.y(), dir.x());
    if (std::abs(normal.dot(heading)) < cos_max) { ++rejected_angle; continue; }
    const double perp = std::abs((robot_xy - a).dot(normal));  // robot to the segment's line
    if (perp > best_dist) { best_dist = perp; best_a = a; best_b = b; }
  }
  if (best_dist < 0) {
    why = "no scan line segment longer than " + std::to_string(prm.min_length) + " m near the designated point (" +
          std::to_string(segments.size()) + " segments, " + std::to_string(rejected_far) + " farther than " +
          std::to_string(prm.max_distance) + " m, " + std::to_string(rejected_angle) + " not facing the robot)";
    return std::nullopt;
  }
  // Refine: fit the scan points near the segment (2 cm, then 1.5 cm about the first fit); the
  // inliers are then all scan points within 1.5 cm of the fitted line, so the door's extent is
  // not cut short where the Hough transform split the door into several segments.
  DoorLine line;
  Eigen::Vector2d c = 0.5 * (best_a + best_b), d = (best_b - best_a).normalized();
  const double half = 0.5 * (best_b - best_a).norm() + 0.05;
  for (double tol : {0.02, 0.015}) {
    std::vector<Eigen::Vector2d> near;
    const Eigen::Vector2d n(-d.y(), d.x());
    for (const auto& p : scan_W)
      if (std::abs((p - c).dot(n)) < tol && std::abs((p - c).dot(d)) < half) near.push_back(p);
    if (near.size() < 5) break;
    fit_line(near, c, d);
  }
  {
    const Eigen::Vector2d n(-d.y(), d.x());
    for (const auto& p : scan_W)
      if (std::abs((p - c).dot(n)) < 0.015) line.inliers.push_back(p);
  }
  Eigen::Vector2d n(-d.y(), d.x());
  if (n.dot(robot_xy - c) < 0) n = -n;
  line.normal = n;
  line.point = c;
  line.end_a = c + d * (best_a - c).dot(d);
  line.end_b = c + d * (best_b - c).dot(d);
  return line;
}

}  // namespace ajar::perception
