#include "ajar/camera/depth_conversion.hpp"

#include <cmath>
#include <limits>

namespace ajar::camera {

namespace {
// Coefficients of the Kinect v1 disparity model (FACTS.md).
constexpr double kRawScale = -0.00307;  // [1/m per count]
constexpr double kRawOffset = 3.3309;   // [1/m]
}  // namespace

double raw11_to_metres(std::uint16_t raw) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  if (raw >= kRaw11Invalid) return kNaN;
  const double inverse_depth = kRawScale * raw + kRawOffset;
  if (inverse_depth <= 0.0) return kNaN;
  const double z = 1.0 / inverse_depth;
  // Depths that would not fit a uint16 in millimetres are beyond any Kinect's range: invalid.
  if (z * 1000.0 > 65535.0) return kNaN;
  return z;
}

Raw11ToMillimetres::Raw11ToMillimetres() {
  for (std::size_t raw = 0; raw < table_.size(); ++raw) {
    const double z = raw11_to_metres(static_cast<std::uint16_t>(raw));
    table_[raw] = std::isnan(z) ? kDepthInvalidMm : static_cast<std::uint16_t>(std::lround(z * 1000.0));
  }
}

void Raw11ToMillimetres::convert(const std::uint16_t* raw, std::uint16_t* millimetres,
                                 std::size_t n) const {
  for (std::size_t i = 0; i < n; ++i) millimetres[i] = (*this)(raw[i]);
}

}  // namespace ajar::camera
