// Raw counts -> pressure per cell. Contract with the emulated world (issue 3): 12-bit counts,
// counts = round(pressure_kPa / gain) + offset, saturating at 4095; default gain 250/4095 kPa per
// count (DSA 9335-like full scale about 250 kPa), default offset 0.
//   pressure[i] = max(0, counts[i] - offset[i]) * gain * cell_gain[i]   [kPa]
//   saturated[i] = counts[i] >= saturation_counts
// No DDS here: the node converts device::msg::TactileRaw to and from these arrays.
#pragma once

#include <array>
#include <cstdint>

#include "ajar/tactile/layout.hpp"

namespace ajar::tactile {

struct CalibrationConfig {
  double gain_kpa_per_count = 250.0 / 4095.0;
  std::uint32_t saturation_counts = 4095;
  std::array<float, kCells> cell_gain;            // multiplies gain; 1 = nominal cell
  std::array<std::uint16_t, kCells> cell_offset;  // [counts] at no load

  CalibrationConfig() {
    cell_gain.fill(1.0f);
    cell_offset.fill(0);
  }
};

struct CalibratedFrame {
  std::array<float, kCells> pressure_kpa{};
  std::array<bool, kCells> saturated{};
};

class Calibration {
 public:
  explicit Calibration(const CalibrationConfig& config);

  // counts: kCells raw values in TactileRaw order. Any uint16 is accepted (a value above 4095
  // from a broken bus is clamped by the saturation flag, never read out of bounds).
  void apply(const std::array<std::uint16_t, kCells>& counts, CalibratedFrame& out) const;

  const CalibrationConfig& config() const { return config_; }

 private:
  CalibrationConfig config_;
  std::array<float, kCells> kpa_per_count_;  // gain * cell_gain, precomputed
};

}  // namespace ajar::tactile
