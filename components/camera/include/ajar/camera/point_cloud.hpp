#pragma once
// Organised XYZRGB cloud from a depth image, laid out for sensor_msgs/PointCloud2 on
// `camera/points` (frame "camera_optical" = C: x right, y down, z forward, metres).
//
// Point layout (kPointStep = 16 bytes, little endian, as PCL's fromROSMsg and RViz read it):
//   offset 0 x float32 [m], 4 y float32 [m], 8 z float32 [m],
//   12 rgb float32 holding the bits of uint32 0x00RRGGBB (the PCL / ROS packing).
// The cloud is organised (height rows x width columns, pixel order): an invalid pixel (0 mm, or a
// depth outside the range limits) keeps its slot with x = y = z = NaN, never 0 m, and its colour.
#include <cstddef>
#include <cstdint>

#include "ajar/camera/camera_model.hpp"
#include "ajar/camera/depth_image.hpp"

namespace ajar::camera {

inline constexpr std::uint32_t kPointStep = 16;  // [bytes]
inline constexpr std::uint32_t kOffsetX = 0;
inline constexpr std::uint32_t kOffsetY = 4;
inline constexpr std::uint32_t kOffsetZ = 8;
inline constexpr std::uint32_t kOffsetRgb = 12;

// Bytes needed for an organised cloud of `intrinsics.width * intrinsics.height` points.
inline std::size_t organised_cloud_bytes(const Intrinsics& k) {
  return static_cast<std::size_t>(k.width) * static_cast<std::size_t>(k.height) * kPointStep;
}

// Fills `out` (organised_cloud_bytes(k) bytes) from `image` (same size as k), in frame C.
// Returns the number of valid (finite) points. A null rgb gives black points.
std::size_t fill_organised_xyzrgb(const DepthImageView& image, const Intrinsics& k,
                                  const RangeLimits& limits, std::uint8_t* out);

}  // namespace ajar::camera
