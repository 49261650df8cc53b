#pragma once
// Views of one registered depth + RGB frame, as carried by CameraFrame / KinectFrame: row-major,
// pixel (u, v) = (column, row) at index v * width + u; depth in millimetres with 0 = invalid; rgb8
// at 3 bytes per pixel. The views do not own the memory (it is usually a DDS loaned sample).
#include <cstdint>

namespace ajar::camera {

inline constexpr std::uint16_t kDepthInvalidMm = 0;  // ajar's invalid depth, never 0 m

struct DepthImageView {
  const std::uint16_t* depth_mm = nullptr;  // width * height values [mm], 0 = invalid
  const std::uint8_t* rgb = nullptr;        // width * height * 3 bytes, may be null (no colour)
  int width = 0;                            // [px]
  int height = 0;                           // [px]
};

// Depths accepted as measurements; anything else is treated as invalid (Kinect v1: 0.4 m in near
// mode, 0.8 m normally, to about 4 m).
struct RangeLimits {
  double min_m = 0.4;  // [m]
  double max_m = 4.0;  // [m]
  bool contains(double z) const { return z >= min_m && z <= max_m; }
};

}  // namespace ajar::camera
