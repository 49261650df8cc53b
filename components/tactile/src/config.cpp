#include "ajar/tactile/config.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace ajar::tactile {

namespace {

[[noreturn]] void fail(const std::string& what) {
  throw std::invalid_argument("tactile parameters: " + what);
}

double positive_or_default(double value, double fallback, const char* field) {
  if (!std::isfinite(value) || value < 0.0) {
    std::ostringstream s;
    s << field << " = " << value << " is invalid: expected a positive number (0 = default "
      << fallback << ")";
    fail(s.str());
  }
  return value == 0.0 ? fallback : value;
}

}  // namespace

TactileConfig tactile_config_from_parameters(const ajar::config::TactileParameters& p) {
  TactileConfig c;
  CalibrationConfig& cal = c.calibration;
  cal.gain_kpa_per_count =
      positive_or_default(p.gain_kpa_per_count(), kDefaultGainKpaPerCount, "gain_kpa_per_count");
  cal.saturation_counts = p.saturation_counts() == 0 ? kDefaultSaturationCounts : p.saturation_counts();
  if (cal.saturation_counts > 65535) {
    fail("saturation_counts = " + std::to_string(cal.saturation_counts) +
         " does not fit the 16-bit raw counts; expected at most 65535 (4095 for 12-bit cells)");
  }
  if (p.zero_offset_counts() >= cal.saturation_counts) {
    fail("zero_offset_counts = " + std::to_string(p.zero_offset_counts()) +
         " is not below saturation_counts = " + std::to_string(cal.saturation_counts));
  }
  cal.cell_offset.fill(static_cast<std::uint16_t>(p.zero_offset_counts()));

  if (p.per_cell_gain_size() != 0) {
    if (p.per_cell_gain_size() != static_cast<int>(kCells)) {
      fail("per_cell_gain has " + std::to_string(p.per_cell_gain_size()) +
           " values; expected none or 112 (index module * 28 + row * 4 + column)");
    }
    for (int i = 0; i < p.per_cell_gain_size(); ++i) {
      const float g = p.per_cell_gain(i);
      if (!std::isfinite(g) || g < 0.0f) {
        fail("per_cell_gain[" + std::to_string(i) + "] = " + std::to_string(g) +
             " is invalid; expected a finite gain >= 0 (1 = nominal, 0 = dead cell)");
      }
      cal.cell_gain[i] = g;
    }
  }
  if (p.per_cell_offset_size() != 0) {
    if (p.per_cell_offset_size() != static_cast<int>(kCells)) {
      fail("per_cell_offset has " + std::to_string(p.per_cell_offset_size()) +
           " values; expected none or 112 (index module * 28 + row * 4 + column)");
    }
    for (int i = 0; i < p.per_cell_offset_size(); ++i) {
      if (p.per_cell_offset(i) >= cal.saturation_counts) {
        fail("per_cell_offset[" + std::to_string(i) + "] = " + std::to_string(p.per_cell_offset(i)) +
             " is not below saturation_counts = " + std::to_string(cal.saturation_counts));
      }
      cal.cell_offset[i] = static_cast<std::uint16_t>(p.per_cell_offset(i));
    }
  }

  MomentConfig& m = c.moments;
  m.pitch_mm = positive_or_default(p.pitch_mm(), kDefaultPitchMm, "pitch_mm");
  m.contact_threshold_n =
      positive_or_default(p.contact_threshold(), kDefaultContactThresholdN, "contact_threshold [N]");
  m.cell_threshold_kpa =
      positive_or_default(p.cell_threshold_kpa(), kDefaultCellThresholdKpa, "cell_threshold_kpa");
  positive_or_default(p.rate_hz(), kDefaultRateHz, "rate_hz");
  c.finger_b_columns_mirrored = p.finger_b_columns_mirrored();
  return c;
}

}  // namespace ajar::tactile
