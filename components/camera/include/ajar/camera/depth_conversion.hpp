#pragma once
// Kinect v1 depth conversion: 11-bit raw disparity counts to millimetres.
//
// Model (FACTS.md, Kinect v1): z [m] = 1 / (-0.00307 * raw + 3.3309). Raw 2047 is the device's
// "no return" code. Counts whose model depth does not fit a uint16 in mm (raw >= 1081: beyond
// 65.5 m, and negative from raw 1085 on) are invalid too. Invalid is 0 mm everywhere in ajar
// (CameraFrame.depth_mm, KinectFrame.depth in DEPTH_MILLIMETRES): never a depth of 0 m.
#include <array>
#include <cstddef>
#include <cstdint>

#include "ajar/camera/depth_image.hpp"

namespace ajar::camera {

inline constexpr std::uint16_t kRaw11Invalid = 2047;  // device code for "no depth"

// Metres for one raw count by the model above; NaN when invalid (2047, out of 11 bits, or a
// non-positive / unrepresentable model depth).
double raw11_to_metres(std::uint16_t raw);

// Table of all 2048 raw counts to rounded millimetres, built once; converting a frame is then one
// lookup per pixel (307200 per frame at 30 Hz).
class Raw11ToMillimetres {
 public:
  Raw11ToMillimetres();
  // 0 (invalid) for raw >= 2048 as well: such counts cannot come from an 11-bit device.
  std::uint16_t operator()(std::uint16_t raw) const {
    return raw < table_.size() ? table_[raw] : kDepthInvalidMm;
  }
  // Converts n raw counts into n millimetre values (in and out may not overlap).
  void convert(const std::uint16_t* raw, std::uint16_t* millimetres, std::size_t n) const;

 private:
  std::array<std::uint16_t, 2048> table_{};
};

}  // namespace ajar::camera
