// Whole-gripper tactile features: per-module moments (moments.hpp), opposing-pad pairs (seed 000
// eq. 10-11, VII-C) and finger totals (seed 002 Procedure 1 "UP" / "DOWN").
//   phi = atan((x_c,A - x_c,B) / h),  rho = atan((y_c,A - y_c,B) / h)   [rad]
//   force_difference = m00,A - m00,B [N]
// with h the finger distance [mm here, from the gripper width in m]. A pair is valid when both
// pads are in contact and h > 0; otherwise phi = rho = 0 (force_difference is always defined).
#pragma once

#include <array>
#include <cstdint>

#include "ajar/tactile/calibration.hpp"
#include "ajar/tactile/layout.hpp"
#include "ajar/tactile/moments.hpp"

namespace ajar::tactile {

struct PairFeatures {
  double phi = 0.0;               // [rad]
  double rho = 0.0;               // [rad]
  double force_difference = 0.0;  // [N]
  bool valid = false;
};

struct Features {
  std::array<ModuleFeatures, kModules> modules{};
  std::array<PairFeatures, kPairs> pairs{};
  double finger_distance_m = 0.0;  // h used; 0 = unknown
  double total_force_a = 0.0;      // [N] both modules of finger A
  double total_force_b = 0.0;      // [N] both modules of finger B
};

// Eq. 10-11 for one pair; h_mm <= 0 or a pad without contact gives an invalid pair.
PairFeatures compute_pair_features(const ModuleFeatures& a, const ModuleFeatures& b, double h_mm);

struct TactileConfig {
  CalibrationConfig calibration;
  MomentConfig moments;
  bool finger_b_columns_mirrored = false;
};

// Counts -> calibrated frame -> features, allocation-free (>= 50,000 frames/s, see
// tests/bench/bench_tactile_features.cpp). Not thread-safe: one instance per input stream.
class TactileProcessor {
 public:
  explicit TactileProcessor(const TactileConfig& config);

  // finger_distance_m: gripper width [m]; <= 0 or NaN when not known yet.
  void process(const std::array<std::uint16_t, kCells>& counts, double finger_distance_m,
               CalibratedFrame& frame, Features& features) const;

  // Features of an already calibrated frame (used by process(); public for tests).
  void compute_features(const CalibratedFrame& frame, double finger_distance_m,
                        Features& features) const;

  const TactileConfig& config() const { return config_; }
  double cell_area_mm2() const { return config_.moments.pitch_mm * config_.moments.pitch_mm; }

 private:
  TactileConfig config_;
  Calibration calibration_;
};

}  // namespace ajar::tactile
