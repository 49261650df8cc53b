// Kinect v1 depth model (no MuJoCo): turns a rendered true depth image into what the device
// delivers. Axial noise sigma_z = 1.2 mm + 1.9 mm (z - 0.4 m)^2 (Nguyen et al. 2012), 11-bit
// disparity quantisation z = 1 / (3.3309 - 0.00307 raw), out-of-range (0.4 - 4 m) and depth-edge
// pixels invalid (0), as the projector's shadow leaves the far side of an edge without return.
// Frame: optical C (x right, y down, z forward); depth is z in C, not range along the ray.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

namespace ajar::sim {

struct KinectIntrinsics {
  static constexpr int kWidth = 640, kHeight = 480;
  double fx = 594.2, fy = 594.2;  // [px]
  double cx = 319.5, cy = 239.5;  // [px] principal point, pixel centres at integers
};

struct KinectNoiseModel {
  double min_range = 0.4, max_range = 4.0;  // [m]
  bool noise = true;                        // false: ideal depth, still quantised to 1 mm
  bool quantise_disparity = true;
  /// A pixel whose 4-neighbour is nearer by more than edge_jump_m + edge_jump_rel * z is invalid.
  double edge_jump_m = 0.03, edge_jump_rel = 0.01;

  static double sigma_z(double z_m) { return 0.0012 + 0.0019 * (z_m - 0.4) * (z_m - 0.4); }
  /// Nearest depth the 11-bit disparity can represent.
  static double quantise(double z_m);
  /// The N(0, 1) draw of `pixel` in the frame keyed by `seed`: a function of both only (a hash
  /// picking one of 65536 equiprobable quantiles), so frames repeat exactly and pixels are
  /// independent.
  static double standard_normal(uint64_t seed, uint64_t pixel);
  /// depth_m: 640 x 480 true z [m], 0 = no surface. Output [mm], 0 = invalid. The noise of pixel
  /// i is standard_normal(seed, i) (deterministic per frame).
  void apply(const std::vector<float>& depth_m, std::vector<uint16_t>& depth_mm, uint64_t seed) const {
    apply(depth_m, depth_mm, seed, KinectIntrinsics::kWidth, KinectIntrinsics::kHeight);
  }
  /// The same for a width x height image (a downsampled render, KinectSettings.downsample).
  void apply(const std::vector<float>& depth_m, std::vector<uint16_t>& depth_mm, uint64_t seed, int width,
             int height) const;
};

/// Nearest-neighbour upsampling by `factor` of a width x height image of `channels` values per
/// pixel (row-major): each value covers factor x factor pixels of the output.
template <class T>
void upsample(const std::vector<T>& in, int width, int height, int channels, int factor, std::vector<T>& out) {
  const size_t ow = static_cast<size_t>(width) * factor;
  out.resize(ow * height * factor * channels);
  for (int v = 0; v < height; ++v) {
    T* row = out.data() + static_cast<size_t>(v) * factor * ow * channels;
    const T* src = in.data() + static_cast<size_t>(v) * width * channels;
    for (int u = 0; u < width; ++u) {
      for (int k = 0; k < factor; ++k) {
        for (int c = 0; c < channels; ++c) row[(static_cast<size_t>(u) * factor + k) * channels + c] = src[u * channels + c];
      }
    }
    for (int k = 1; k < factor; ++k) std::copy_n(row, ow * channels, row + k * ow * channels);
  }
}

}  // namespace ajar::sim
