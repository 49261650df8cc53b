#include "ajar/camera/planar_scan.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace ajar::camera {

namespace {
constexpr double kPi = 3.14159265358979323846;
// Below this horizontal length a direction counts as vertical.
constexpr double kVerticalEpsilon = 1e-9;
}  // namespace

std::string validate(const PlanarScanConfig& c) {
  std::ostringstream error;
  if (!std::isfinite(c.height_W)) {
    error << "scan height " << c.height_W << " m must be finite";
  } else if (!(c.band > 0.0) || !std::isfinite(c.band)) {
    error << "scan band " << c.band << " m must be positive (half thickness of the slab)";
  } else if (c.beams < 2) {
    error << "scan beams " << c.beams << " must be at least 2";
  } else if ((c.angle_min != 0.0 || c.angle_max != 0.0) &&
             !(c.angle_min < c.angle_max && c.angle_min >= -kPi && c.angle_max <= kPi)) {
    error << "scan angles [" << c.angle_min << ", " << c.angle_max
          << "] rad must satisfy -pi <= min < max <= pi (or both 0 for the view's extent)";
  } else if (!(c.limits.min_m > 0.0) || !(c.limits.max_m > c.limits.min_m)) {
    error << "range limits [" << c.limits.min_m << ", " << c.limits.max_m
          << "] m must satisfy 0 < min < max";
  }
  return error.str();
}

Eigen::Isometry3d scan_frame_pose(const Eigen::Isometry3d& X_WC, double height_W) {
  const Eigen::Matrix3d& R_WC = X_WC.linear();
  Eigen::Vector3d forward = R_WC.col(2);  // optical axis in W
  if (std::hypot(forward.x(), forward.y()) < kVerticalEpsilon) forward = -R_WC.col(1);  // image up
  const double yaw = std::atan2(forward.y(), forward.x());
  Eigen::Isometry3d X_WS = planar_base_pose(X_WC.translation().x(), X_WC.translation().y(), yaw);
  X_WS.translation().z() = height_W;
  return X_WS;
}

PlanarScanExtractor::PlanarScanExtractor(const Intrinsics& intrinsics, const PlanarScanConfig& config)
    : k_(intrinsics), config_(config), beam_ranges_(config.beams > 0 ? config.beams : 0) {
  if (std::string e = validate(intrinsics); !e.empty()) throw std::invalid_argument("camera intrinsics: " + e);
  if (std::string e = validate(config); !e.empty()) throw std::invalid_argument("camera scan: " + e);
}

void PlanarScanExtractor::set_angles(const Eigen::Isometry3d& X_WS, const Eigen::Isometry3d& X_WC,
                                     PlanarScan& scan) const {
  double lo = config_.angle_min, hi = config_.angle_max;
  if (lo == 0.0 && hi == 0.0) {
    // Bearings are extreme at the image corners: the pixels of one bearing form a line in the
    // image, so over the rectangle the bearing is bounded by its corners, as long as every corner
    // ray points ahead of S (otherwise the view may wrap around: take the full circle).
    const Eigen::Matrix3d R_SC = X_WS.linear().transpose() * X_WC.linear();
    lo = kPi;
    hi = -kPi;
    bool all_ahead = true;
    for (double u : {0.0, double(k_.width - 1)}) {
      for (double v : {0.0, double(k_.height - 1)}) {
        const Eigen::Vector3d d_S = R_SC * pixel_ray(k_, u, v);
        if (d_S.x() <= kVerticalEpsilon) all_ahead = false;
        const double bearing = std::atan2(d_S.y(), d_S.x());
        lo = std::min(lo, bearing);
        hi = std::max(hi, bearing);
      }
    }
    if (!all_ahead) {
      lo = -kPi;
      hi = kPi - 2.0 * kPi / config_.beams;
    }
  }
  scan.angle_min = static_cast<float>(lo);
  scan.angle_max = static_cast<float>(hi);
  scan.angle_increment = static_cast<float>((hi - lo) / (config_.beams - 1));
}

PlanarScan PlanarScanExtractor::extract(const DepthImageView& image, const Eigen::Isometry3d& X_WC) {
  if (image.width != k_.width || image.height != k_.height || image.depth_mm == nullptr) {
    throw std::invalid_argument("planar scan: image is " + std::to_string(image.width) + " x " +
                                std::to_string(image.height) + " but the intrinsics are for " +
                                std::to_string(k_.width) + " x " + std::to_string(k_.height));
  }
  PlanarScan scan;
  scan.X_WS = scan_frame_pose(X_WC, config_.height_W);
  set_angles(scan.X_WS, X_WC, scan);
  scan.range_min = static_cast<float>(config_.limits.min_m);
  scan.range_max = static_cast<float>(config_.limits.max_m);
  for (auto& beam : beam_ranges_) beam.clear();

  // Work in S: p_S = p_SC + z * (R_SC * ray(u, v)), with ray(u, v) = x_u e_x + (y_v e_y + e_z),
  // so one column term and one row term per pixel instead of a matrix product.
  const Eigen::Isometry3d X_SC = scan.X_WS.inverse() * X_WC;
  const Eigen::Matrix3d& R_SC = X_SC.linear();
  const Eigen::Vector3d p_SC = X_SC.translation();
  std::vector<Eigen::Vector3d> column_term(static_cast<std::size_t>(k_.width));
  for (int u = 0; u < k_.width; ++u) column_term[u] = R_SC.col(0) * ((u - k_.cx) / k_.fx);
  const double min_mm = config_.limits.min_m * 1000.0, max_mm = config_.limits.max_m * 1000.0;
  const double inverse_increment = 1.0 / scan.angle_increment;
  // In the full-circle fallback a bearing just below +pi rounds to one past the last beam, which
  // is the first beam (-pi) again.
  const bool wraps = (scan.angle_max - scan.angle_min) + scan.angle_increment >= 2.0 * kPi - 1e-6;
  std::size_t in_band = 0;

  for (int v = 0; v < k_.height; ++v) {
    const Eigen::Vector3d row_term = R_SC.col(1) * ((v - k_.cy) / k_.fy) + R_SC.col(2);
    const std::uint16_t* depth_row = image.depth_mm + static_cast<std::size_t>(v) * k_.width;
    for (int u = 0; u < k_.width; ++u) {
      const std::uint16_t mm = depth_row[u];
      if (mm == kDepthInvalidMm || mm < min_mm || mm > max_mm) continue;
      const double z = mm * 0.001;
      const Eigen::Vector3d p_S = p_SC + z * (row_term + column_term[u]);
      if (std::abs(p_S.z()) > config_.band) continue;
      ++in_band;
      const double range = std::hypot(p_S.x(), p_S.y());
      if (range < config_.limits.min_m || range > config_.limits.max_m) continue;
      const double bearing = std::atan2(p_S.y(), p_S.x());
      long beam = std::lround((bearing - scan.angle_min) * inverse_increment);
      if (wraps && beam == config_.beams) beam = 0;
      if (beam < 0 || beam >= config_.beams) continue;
      beam_ranges_[beam].push_back(static_cast<float>(range));
    }
  }

  scan.points_in_band = in_band;
  scan.ranges.assign(config_.beams, std::numeric_limits<float>::infinity());
  for (int i = 0; i < config_.beams; ++i) {
    auto& beam = beam_ranges_[i];
    if (beam.empty()) continue;
    if (config_.reduction == PlanarScanConfig::Reduction::kNearest) {
      scan.ranges[i] = *std::min_element(beam.begin(), beam.end());
    } else {
      // Lower median: an actual sample, so a beam of two points never averages a handle and a door.
      auto middle = beam.begin() + (beam.size() - 1) / 2;
      std::nth_element(beam.begin(), middle, beam.end());
      scan.ranges[i] = *middle;
    }
  }
  return scan;
}

}  // namespace ajar::camera
