#include "ajar/tactile/features.hpp"

#include <cmath>

namespace ajar::tactile {

PairFeatures compute_pair_features(const ModuleFeatures& a, const ModuleFeatures& b, double h_mm) {
  PairFeatures out;
  out.force_difference = a.m00 - b.m00;
  out.valid = a.contact && b.contact && h_mm > 0.0 && std::isfinite(h_mm);
  if (out.valid) {
    // atan, not atan2: h > 0, and eq. 10-11 are angles within (-pi/2, pi/2).
    out.phi = std::atan((a.x_c - b.x_c) / h_mm);
    out.rho = std::atan((a.y_c - b.y_c) / h_mm);
  }
  return out;
}

TactileProcessor::TactileProcessor(const TactileConfig& config)
    : config_(config), calibration_(config.calibration) {}

void TactileProcessor::process(const std::array<std::uint16_t, kCells>& counts,
                               double finger_distance_m, CalibratedFrame& frame,
                               Features& features) const {
  calibration_.apply(counts, frame);
  compute_features(frame, finger_distance_m, features);
}

void TactileProcessor::compute_features(const CalibratedFrame& frame, double finger_distance_m,
                                        Features& features) const {
  for (std::size_t m = 0; m < kModules; ++m) {
    const bool mirror = config_.finger_b_columns_mirrored && is_finger_b(m);
    features.modules[m] = compute_module_features(&frame.pressure_kpa[m * kCellsPerModule],
                                                  &frame.saturated[m * kCellsPerModule],
                                                  config_.moments, mirror);
  }
  const bool h_known = finger_distance_m > 0.0 && std::isfinite(finger_distance_m);
  features.finger_distance_m = h_known ? finger_distance_m : 0.0;
  const double h_mm = features.finger_distance_m * 1000.0;
  for (std::size_t p = 0; p < kPairs; ++p) {
    features.pairs[p] = compute_pair_features(features.modules[kPairFingerA[p]],
                                              features.modules[kPairFingerB[p]], h_mm);
  }
  features.total_force_a = features.modules[kFingerAUpper].m00 + features.modules[kFingerALower].m00;
  features.total_force_b = features.modules[kFingerBUpper].m00 + features.modules[kFingerBLower].m00;
}

}  // namespace ajar::tactile
