#include "ajar/sim/kinect_model.hpp"

#include <cmath>
#include <random>

namespace ajar::sim {

double KinectNoiseModel::quantise(double z) {
  constexpr double a = -0.00307, b = 3.3309;
  const double raw = std::round((1.0 / z - b) / a);
  return 1.0 / (a * raw + b);
}

void KinectNoiseModel::apply(const std::vector<float>& depth_m, std::vector<uint16_t>& out, uint64_t seed) const {
  constexpr int W = KinectIntrinsics::kWidth, H = KinectIntrinsics::kHeight;
  out.assign(static_cast<size_t>(W) * H, 0);
  if (depth_m.size() != out.size()) return;
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int v = 0; v < H; ++v) {
    for (int u = 0; u < W; ++u) {
      const size_t i = static_cast<size_t>(v) * W + u;
      const double z = depth_m[i];
      // Draw for every pixel, valid or not, so one pixel's noise does not depend on the others.
      const double n = normal(rng);
      if (!(z >= min_range && z <= max_range)) continue;
      const double jump = edge_jump_m + edge_jump_rel * z;
      const int du[4] = {1, -1, 0, 0}, dv[4] = {0, 0, 1, -1};
      bool edge = false;
      for (int k = 0; k < 4 && !edge; ++k) {
        const int uu = u + du[k], vv = v + dv[k];
        if (uu < 0 || uu >= W || vv < 0 || vv >= H) continue;
        const double zn = depth_m[static_cast<size_t>(vv) * W + uu];
        edge = zn > 0 && z - zn > jump;  // this pixel lies behind a nearer neighbour
      }
      if (edge) continue;
      double zm = noise ? z + sigma_z(z) * n : z;
      if (quantise_disparity) zm = quantise(zm);
      if (!(zm >= min_range && zm <= max_range)) continue;
      out[i] = static_cast<uint16_t>(std::lround(zm * 1000.0));
    }
  }
}

}  // namespace ajar::sim
