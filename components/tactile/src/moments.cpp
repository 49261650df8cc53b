#include "ajar/tactile/moments.hpp"

#include <algorithm>
#include <cmath>

namespace ajar::tactile {

namespace {
// Spread below this [N mm^2] counts as a point: a lone cell, or float dust after the subtraction
// in the one-pass central moments.
constexpr double kMinSpread = 1e-9;
constexpr double kPi = 3.14159265358979323846;
}  // namespace

double eccentricity_from_moments(double mu20, double mu02, double mu11) {
  const double sum = mu20 + mu02;
  if (!(sum > kMinSpread)) return 0.0;
  const double diff = mu20 - mu02;
  const double e = (diff * diff + 4.0 * mu11 * mu11) / (sum * sum);
  // Exact value is in [0, 1] by Cauchy-Schwarz (mu11^2 <= mu20 mu02); clamp rounding.
  return e < 0.0 ? 0.0 : (e > 1.0 ? 1.0 : e);
}

double theta_from_moments(double mu20, double mu02, double mu11) {
  if (!(mu20 + mu02 > kMinSpread)) return 0.0;
  // atan2 keeps eq. 9 defined at mu20 = mu02 (theta = +-pi/4) and picks the major axis.
  // A circular blob (mu20 = mu02, mu11 = 0) has no principal axis: atan2(0, 0) = 0.
  // Rounding dust in mu11 (one-pass moments) would flip an axis along y between +pi/2 and
  // -pi/2; below a relative 1e-12 it is zero.
  if (std::fabs(mu11) <= 1e-12 * (mu20 + mu02)) mu11 = 0.0;
  double theta = 0.5 * std::atan2(2.0 * mu11, mu20 - mu02);
  if (theta <= -kPi / 2.0) theta += kPi;  // keep (-pi/2, pi/2]
  return theta;
}

ModuleFeatures compute_module_features(const float* pressure_kpa, const bool* saturated,
                                       const MomentConfig& config, bool mirror_columns) {
  ModuleFeatures out;
  const double area_mm2 = config.pitch_mm * config.pitch_mm;
  const double newton_per_kpa = area_mm2 * 1e-3;  // 1 kPa on 1 mm^2 = 1e-3 N
  const float cell_threshold = static_cast<float>(config.cell_threshold_kpa);

  // One pass over raw moments m00, m10, m01, m20, m02, m11 in cell units (row, column indices);
  // scaled to mm at the end. Indices are at most 6, so the subtraction below loses nothing.
  double m00 = 0, m10 = 0, m01 = 0, m20 = 0, m02 = 0, m11 = 0;
  std::uint16_t loaded = 0, saturated_count = 0;
  for (std::size_t row = 0; row < kRows; ++row) {
    for (std::size_t col = 0; col < kColumns; ++col) {
      const std::size_t i = row * kColumns + col;
      saturated_count += saturated[i] ? 1 : 0;
      const float p = pressure_kpa[i];
      if (!(p > cell_threshold)) continue;  // also drops NaN
      const double f = static_cast<double>(p);
      const double x = static_cast<double>(mirror_columns ? kColumns - 1 - col : col);
      const double y = static_cast<double>(row);
      ++loaded;
      m00 += f;
      m10 += x * f;
      m01 += y * f;
      m20 += x * x * f;
      m02 += y * y * f;
      m11 += x * y * f;
    }
  }
  out.loaded_cells = loaded;
  out.saturated_cells = saturated_count;
  if (loaded == 0) return out;

  const double xc = m10 / m00;  // cell units
  const double yc = m01 / m00;
  const double s = config.pitch_mm;
  out.m00 = m00 * newton_per_kpa;
  out.x_c = xc * s;
  out.y_c = yc * s;
  // mu20 = sum (x - xc)^2 f = m20 - xc m10, and alike (eq. 4 expanded).
  const double scale = newton_per_kpa * s * s;
  out.mu20 = std::max(0.0, m20 - xc * m10) * scale;
  out.mu02 = std::max(0.0, m02 - yc * m01) * scale;
  out.mu11 = (m11 - xc * m01) * scale;
  out.contact = out.m00 > config.contact_threshold_n;
  out.shape_valid = out.contact && loaded >= 2 && (out.mu20 + out.mu02) > kMinSpread;
  if (out.shape_valid) {
    out.eccentricity = eccentricity_from_moments(out.mu20, out.mu02, out.mu11);
    out.theta = theta_from_moments(out.mu20, out.mu02, out.mu11);
  }
  return out;
}

}  // namespace ajar::tactile
