// Image moments of one tactile pad (seed 000, section IV-B, eq. 1-9).
// f(x, y) is the normal force of a cell [N] = pressure [kPa] x cell area [mm^2] x 1e-3, so m00 is
// the total normal force on the pad. Only cells above the cell threshold enter the sums (the
// unloaded polymer reads a few counts of noise, which would pull the centroid to the pad centre).
// Coordinates in module frame [mm]: x = column * pitch, y = row * pitch (layout.hpp).
// Undefined cases give defined, flagged values, never NaN:
//   no loaded cell: m00 = 0, centroid 0, moments 0, contact = false;
//   one loaded cell (or all on one point): mu = 0, eccentricity = theta = 0, shape_valid = false.
#pragma once

#include <cstddef>
#include <cstdint>

#include "ajar/tactile/layout.hpp"

namespace ajar::tactile {

struct MomentConfig {
  double pitch_mm = 3.8;
  double cell_threshold_kpa = 1.0;   // a cell is loaded above this
  double contact_threshold_n = 0.2;  // a pad is in contact when m00 is above this
};

struct ModuleFeatures {
  double m00 = 0.0;                          // [N] eq. 1
  double x_c = 0.0, y_c = 0.0;               // [mm] eq. 2, 3
  double mu20 = 0.0, mu02 = 0.0, mu11 = 0.0;  // [N mm^2] eq. 5-7
  double eccentricity = 0.0;                 // eq. 8, [0, 1]
  double theta = 0.0;                        // [rad] eq. 9 via atan2, (-pi/2, pi/2]
  bool contact = false;
  bool shape_valid = false;                  // contact and >= 2 loaded cells with spread
  std::uint16_t loaded_cells = 0;
  std::uint16_t saturated_cells = 0;
};

// pressure_kpa / saturated: the 28 cells of one module, index row * 4 + column. When
// mirror_columns is set, column c is read as column 3 - c (finger B mounted mirrored).
ModuleFeatures compute_module_features(const float* pressure_kpa, const bool* saturated,
                                       const MomentConfig& config, bool mirror_columns = false);

// Eq. 8 and 9 from central moments; exposed for tests. Return 0 when mu20 + mu02 is not positive.
double eccentricity_from_moments(double mu20, double mu02, double mu11);
double theta_from_moments(double mu20, double mu02, double mu11);

}  // namespace ajar::tactile
