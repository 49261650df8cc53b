#include "ajar/sim/tactile_model.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace ajar::sim {
namespace {
constexpr int kRows = 7, kCols = 4, kCells = 28;

void spread(std::array<double, 112>& force_N, int module, double u, double v, double f, double sigma) {
  double w[kCells];
  double sum = 0;
  for (int r = 0; r < kRows; ++r) {
    for (int c = 0; c < kCols; ++c) {
      const double d2 = (c - u) * (c - u) + (r - v) * (r - v);
      w[r * kCols + c] = std::exp(-d2 / (2 * sigma * sigma));
      sum += w[r * kCols + c];
    }
  }
  if (sum < 1e-12) {
    // Far outside the module (should not happen for a contact on the pad): nearest cell.
    const int c = std::clamp(static_cast<int>(std::lround(u)), 0, kCols - 1);
    const int r = std::clamp(static_cast<int>(std::lround(v)), 0, kRows - 1);
    force_N[module * kCells + r * kCols + c] += f;
    return;
  }
  for (int k = 0; k < kCells; ++k) force_N[module * kCells + k] += f * w[k] / sum;
}
}  // namespace

std::array<double, 112> TactileModel::pressures_kpa(const std::vector<PadContact>& contacts) const {
  std::array<double, 112> force{};
  std::map<std::pair<int, int>, std::vector<const PadContact*>> groups;
  for (const auto& c : contacts) {
    if (c.module < 0 || c.module > 3 || !(c.force > 0)) continue;
    groups[{c.module, c.group}].push_back(&c);
  }
  for (const auto& [key, g] : groups) {
    if (g.size() == 1) {
      spread(force, key.first, g[0]->u, g[0]->v, g[0]->force, spread_cells);
      continue;
    }
    // Line load: samples along consecutive segments, forces interpolated between the ends.
    constexpr int kSamples = 9;
    double total = 0;
    for (const auto* c : g) total += c->force;
    std::vector<std::array<double, 3>> samples;  // u, v, weight
    double wsum = 0;
    for (size_t i = 0; i + 1 < g.size(); ++i) {
      for (int s = 0; s < kSamples; ++s) {
        const double t = s / double(kSamples - 1);
        const double w = (1 - t) * g[i]->force + t * g[i + 1]->force;
        samples.push_back({g[i]->u + t * (g[i + 1]->u - g[i]->u), g[i]->v + t * (g[i + 1]->v - g[i]->v), w});
        wsum += w;
      }
    }
    for (const auto& s : samples) spread(force, key.first, s[0], s[1], total * s[2] / wsum, spread_cells);
  }
  std::array<double, 112> kpa{};
  const double area = pitch * pitch;
  for (int k = 0; k < 112; ++k) kpa[k] = force[k] / area * 1e-3;
  return kpa;
}

uint16_t TactileModel::counts(double pressure_kpa, double noise_counts) const {
  const double c = std::round(pressure_kpa / kpa_per_count + noise_counts);
  return static_cast<uint16_t>(std::clamp(c, 0.0, static_cast<double>(saturation)));
}

double TactileModel::total_force(const std::array<double, 112>& kpa, int first_module, int modules) const {
  double s = 0;
  for (int k = first_module * kCells; k < (first_module + modules) * kCells; ++k) s += kpa[k];
  return s * 1e3 * pitch * pitch;
}

}  // namespace ajar::sim
