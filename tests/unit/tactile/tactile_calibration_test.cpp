// Raw counts -> kPa, against the contract with the emulated world:
// counts = round(pressure_kPa / gain) + offset, 12 bit, saturating at 4095.
#include <gtest/gtest.h>

#include <cmath>

#include "ajar/tactile/calibration.hpp"

namespace ajar::tactile {
namespace {

constexpr double kGain = 250.0 / 4095.0;

TEST(TactileCalibration, DefaultsMapFullScaleTo250KpaAndFlagSaturation) {
  Calibration cal{CalibrationConfig{}};
  std::array<std::uint16_t, kCells> counts{};
  counts[0] = 4095;
  counts[1] = 4094;
  counts[2] = 0;
  counts[111] = 2048;
  CalibratedFrame out;
  cal.apply(counts, out);
  EXPECT_NEAR(out.pressure_kpa[0], 250.0, 1e-3);
  EXPECT_TRUE(out.saturated[0]);
  EXPECT_FALSE(out.saturated[1]);
  EXPECT_FLOAT_EQ(out.pressure_kpa[2], 0.0f);
  EXPECT_NEAR(out.pressure_kpa[111], 2048 * kGain, 1e-4);
}

TEST(TactileCalibration, EmulatorContractRoundTripsWithinHalfACount) {
  CalibrationConfig config;
  config.cell_offset.fill(100);
  Calibration cal{config};
  std::array<std::uint16_t, kCells> counts{};
  std::array<double, kCells> truth{};
  for (std::size_t i = 0; i < kCells; ++i) {
    truth[i] = 1.7 * static_cast<double>(i);  // 0 .. 188.7 kPa
    counts[i] = static_cast<std::uint16_t>(std::lround(truth[i] / kGain) + 100);
  }
  CalibratedFrame out;
  cal.apply(counts, out);
  for (std::size_t i = 0; i < kCells; ++i) {
    EXPECT_NEAR(out.pressure_kpa[i], truth[i], 0.5 * kGain + 1e-4) << "cell " << i;
    EXPECT_FALSE(out.saturated[i]);
  }
}

TEST(TactileCalibration, CountsBelowTheZeroOffsetReadZeroNotNegative) {
  CalibrationConfig config;
  config.cell_offset.fill(50);
  Calibration cal{config};
  std::array<std::uint16_t, kCells> counts{};
  counts[5] = 10;
  counts[6] = 50;
  counts[7] = 51;
  CalibratedFrame out;
  cal.apply(counts, out);
  EXPECT_FLOAT_EQ(out.pressure_kpa[5], 0.0f);
  EXPECT_FLOAT_EQ(out.pressure_kpa[6], 0.0f);
  EXPECT_NEAR(out.pressure_kpa[7], kGain, 1e-6);
}

TEST(TactileCalibration, PerCellGainAndOffsetApplyToTheirCellOnly) {
  CalibrationConfig config;
  config.cell_gain[cell_index(2, 3, 1)] = 2.0f;
  config.cell_offset[cell_index(3, 6, 3)] = 1000;
  Calibration cal{config};
  std::array<std::uint16_t, kCells> counts;
  counts.fill(1100);
  CalibratedFrame out;
  cal.apply(counts, out);
  EXPECT_NEAR(out.pressure_kpa[cell_index(2, 3, 1)], 2.0 * 1100 * kGain, 1e-3);
  EXPECT_NEAR(out.pressure_kpa[cell_index(3, 6, 3)], 100 * kGain, 1e-4);
  EXPECT_NEAR(out.pressure_kpa[cell_index(0, 0, 0)], 1100 * kGain, 1e-3);
}

TEST(TactileCalibration, OutOfRangeCountsFromABrokenBusAreFlaggedSaturated) {
  Calibration cal{CalibrationConfig{}};
  std::array<std::uint16_t, kCells> counts{};
  counts[9] = 65535;
  CalibratedFrame out;
  cal.apply(counts, out);
  EXPECT_TRUE(out.saturated[9]);
  EXPECT_TRUE(std::isfinite(out.pressure_kpa[9]));
}

}  // namespace
}  // namespace ajar::tactile
