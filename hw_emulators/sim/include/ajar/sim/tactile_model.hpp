// Tactile emulation (no MuJoCo): contact normal forces on a pad spread over the taxels under the
// contact, as pressures per cell, and the device's counts.
//
// Layout (device::msg::TactileRaw): module m 0..3, cell = row * 4 + column, index m * 28 + cell.
// A contact is given in cell coordinates of its module: u = column (0..3 at cell centres), v = row
// (0..6, row 0 at the fingertip end). Pressure [kPa] = cell force / cell area, area = pitch^2.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace ajar::sim {

struct PadContact {
  int module = 0;      // 0..3
  double u = 0, v = 0; // [cells] column, row coordinates of the contact point
  double force = 0;    // [N] normal force
  int group = 0;       // contacts with the same (module, group) come from one touching body
};

struct TactileModel {
  double pitch = 0.0038;         // [m]
  double spread_cells = 0.6;     // Gaussian footprint sigma [cells] (the elastomer spreads load)
  double kpa_per_count = 250.0 / 4095.0;
  uint16_t saturation = 4095;

  /// Noise-free pressures [kPa]. Each contact's force is spread with the footprint over its
  /// module's 28 cells and renormalised inside the module, so the force is conserved. Two or more
  /// contacts of one group (a cylinder lying on the pad gives one at each end of its line of
  /// contact) are spread along the segments between them, as a line load.
  std::array<double, 112> pressures_kpa(const std::vector<PadContact>& contacts) const;
  /// counts = round(pressure / kpa_per_count + noise), clamped to 0..saturation.
  uint16_t counts(double pressure_kpa, double noise_counts) const;
  /// Total normal force [N] the pressures stand for (sum of pressure times cell area).
  double total_force(const std::array<double, 112>& kpa, int first_module = 0, int modules = 4) const;
};

}  // namespace ajar::sim
