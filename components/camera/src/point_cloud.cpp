#include "ajar/camera/point_cloud.hpp"

#include <cstring>
#include <limits>
#include <stdexcept>
#include <vector>

namespace ajar::camera {

std::size_t fill_organised_xyzrgb(const DepthImageView& image, const Intrinsics& k,
                                  const RangeLimits& limits, std::uint8_t* out) {
  if (image.width != k.width || image.height != k.height || image.depth_mm == nullptr) {
    throw std::invalid_argument("fill_organised_xyzrgb: image is " + std::to_string(image.width) +
                                " x " + std::to_string(image.height) + " but the intrinsics are for " +
                                std::to_string(k.width) + " x " + std::to_string(k.height));
  }
  const float nan = std::numeric_limits<float>::quiet_NaN();
  // Per-column x factor once per frame instead of a division per pixel.
  std::vector<float> x_per_z(static_cast<std::size_t>(k.width));
  for (int u = 0; u < k.width; ++u) x_per_z[u] = static_cast<float>((u - k.cx) / k.fx);
  // Range limits compared in millimetres, as the image holds them.
  const double min_mm = limits.min_m * 1000.0;
  const double max_mm = limits.max_m * 1000.0;
  std::size_t valid = 0;
  std::size_t i = 0;
  for (int v = 0; v < k.height; ++v) {
    const float y_per_z = static_cast<float>((v - k.cy) / k.fy);
    for (int u = 0; u < k.width; ++u, ++i) {
      const std::uint16_t mm = image.depth_mm[i];
      float xyz_rgb[4];
      if (mm != kDepthInvalidMm && mm >= min_mm && mm <= max_mm) {
        const float z = static_cast<float>(mm) * 0.001f;
        xyz_rgb[0] = x_per_z[u] * z;
        xyz_rgb[1] = y_per_z * z;
        xyz_rgb[2] = z;
        ++valid;
      } else {
        xyz_rgb[0] = xyz_rgb[1] = xyz_rgb[2] = nan;
      }
      std::uint32_t packed = 0;
      if (image.rgb != nullptr) {
        const std::uint8_t* c = image.rgb + 3 * i;
        packed = (std::uint32_t{c[0]} << 16) | (std::uint32_t{c[1]} << 8) | std::uint32_t{c[2]};
      }
      std::memcpy(&xyz_rgb[3], &packed, sizeof packed);
      std::memcpy(out + i * kPointStep, xyz_rgb, sizeof xyz_rgb);
    }
  }
  return valid;
}

}  // namespace ajar::camera
