#include "ajar/tactile/calibration.hpp"

namespace ajar::tactile {

Calibration::Calibration(const CalibrationConfig& config) : config_(config) {
  for (std::size_t i = 0; i < kCells; ++i) {
    kpa_per_count_[i] = static_cast<float>(config_.gain_kpa_per_count * config_.cell_gain[i]);
  }
}

void Calibration::apply(const std::array<std::uint16_t, kCells>& counts, CalibratedFrame& out) const {
  for (std::size_t i = 0; i < kCells; ++i) {
    const int above = static_cast<int>(counts[i]) - static_cast<int>(config_.cell_offset[i]);
    out.pressure_kpa[i] = above > 0 ? static_cast<float>(above) * kpa_per_count_[i] : 0.0f;
    out.saturated[i] = counts[i] >= config_.saturation_counts;
  }
}

}  // namespace ajar::tactile
