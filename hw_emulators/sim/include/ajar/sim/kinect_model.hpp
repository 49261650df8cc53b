// Kinect v1 depth model (no MuJoCo): turns a rendered true depth image into what the device
// delivers. Axial noise sigma_z = 1.2 mm + 1.9 mm (z - 0.4 m)^2 (Nguyen et al. 2012), 11-bit
// disparity quantisation z = 1 / (3.3309 - 0.00307 raw), out-of-range (0.4 - 4 m) and depth-edge
// pixels invalid (0), as the projector's shadow leaves the far side of an edge without return.
// Frame: optical C (x right, y down, z forward); depth is z in C, not range along the ray.
#pragma once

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
  /// depth_m: 640 x 480 true z [m], 0 = no surface. Output [mm], 0 = invalid. The noise is drawn
  /// from a generator seeded with `seed` (deterministic per frame).
  void apply(const std::vector<float>& depth_m, std::vector<uint16_t>& depth_mm, uint64_t seed) const;
};

}  // namespace ajar::sim
