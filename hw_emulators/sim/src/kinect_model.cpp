#include "ajar/sim/kinect_model.hpp"

#include <array>
#include <cmath>

namespace ajar::sim {
namespace {

// Standard normal draws for 307200 pixels a frame, 30 times a second of sim time: a sequential
// generator with std::normal_distribution cost about 8 ms a frame (the render itself about 5).
// Here each pixel's draw is a pure function of (seed, pixel): a 64-bit hash (splitmix64's
// finaliser) picks one of 4096 equiprobable quantiles of N(0, 1) (inverse-CDF sampling; tails
// to +-3.5 sigma; a 16 KB table stays in the L1 cache, a 65536-entry one cost a cache miss per
// pixel). No pixel's draw depends on another's, so invalid pixels are simply skipped.
constexpr int kQuantileBits = 12;
constexpr int kQuantiles = 1 << kQuantileBits;

uint64_t mix64(uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

double normal_cdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

const std::array<float, kQuantiles>& normal_quantiles() {
  static const std::array<float, kQuantiles> table = [] {
    std::array<float, kQuantiles> q{};  // q[j] = Phi^-1((j + 0.5) / kQuantiles)
    const double inv_sqrt_2pi = 1.0 / std::sqrt(2.0 * M_PI);
    double x = -4.0;
    for (int j = 0; j < kQuantiles; ++j) {
      const double p = (j + 0.5) / kQuantiles;
      // Newton on Phi(x) = p from the previous quantile (the table is monotone, steps are small).
      for (int it = 0; it < 6; ++it) {
        const double dx = (normal_cdf(x) - p) / (inv_sqrt_2pi * std::exp(-0.5 * x * x));
        x -= dx;
        if (std::abs(dx) < 1e-12) break;
      }
      q[static_cast<size_t>(j)] = static_cast<float>(x);
    }
    return q;
  }();
  return table;
}

}  // namespace

double KinectNoiseModel::standard_normal(uint64_t seed, uint64_t pixel) {
  const uint64_t h = mix64(seed * 0x9E3779B97F4A7C15ull + mix64(pixel + 0x632BE59BD9B4E019ull));
  return normal_quantiles()[static_cast<size_t>(h >> (64 - kQuantileBits))];
}

double KinectNoiseModel::quantise(double z) {
  constexpr double a = -0.00307, b = 3.3309, inv_a = 1.0 / a;  // a multiply, not a second divide
  const double raw = std::nearbyint((1.0 / z - b) * inv_a);
  return 1.0 / (a * raw + b);
}

void KinectNoiseModel::apply(const std::vector<float>& depth_m, std::vector<uint16_t>& out, uint64_t seed, int W,
                             int H) const {
  out.assign(static_cast<size_t>(W) * H, 0);
  if (depth_m.size() != out.size()) return;
  const auto& quantiles = normal_quantiles();
  const uint64_t frame_key = seed * 0x9E3779B97F4A7C15ull;
  for (int v = 0; v < H; ++v) {
    for (int u = 0; u < W; ++u) {
      const size_t i = static_cast<size_t>(v) * W + u;
      const double z = depth_m[i];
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
      double zm = z;
      if (noise) {
        // standard_normal(seed, i), inlined.
        const uint64_t h = mix64(frame_key + mix64(i + 0x632BE59BD9B4E019ull));
        zm += sigma_z(z) * quantiles[static_cast<size_t>(h >> (64 - kQuantileBits))];
      }
      if (quantise_disparity) zm = quantise(zm);
      if (!(zm >= min_range && zm <= max_range)) continue;
      out[i] = static_cast<uint16_t>(zm * 1000.0 + 0.5);  // zm > 0: rounds to nearest, no libm call
    }
  }
}

}  // namespace ajar::sim
