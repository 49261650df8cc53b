// TactileParameters -> TactileConfig: defaults for fields left at 0, clear errors for bad values.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "ajar/tactile/config.hpp"

namespace ajar::tactile {
namespace {

std::string error_of(const ajar::config::TactileParameters& p) {
  try {
    tactile_config_from_parameters(p);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(TactileConfig, EmptyParametersGiveTheIssueDefaults) {
  const TactileConfig c = tactile_config_from_parameters({});
  EXPECT_DOUBLE_EQ(c.calibration.gain_kpa_per_count, 250.0 / 4095.0);
  EXPECT_EQ(c.calibration.saturation_counts, 4095u);
  EXPECT_EQ(c.calibration.cell_offset[0], 0);
  EXPECT_FLOAT_EQ(c.calibration.cell_gain[111], 1.0f);
  EXPECT_DOUBLE_EQ(c.moments.pitch_mm, 3.8);
  EXPECT_DOUBLE_EQ(c.moments.contact_threshold_n, 0.2);
  EXPECT_DOUBLE_EQ(c.moments.cell_threshold_kpa, 1.0);
  EXPECT_FALSE(c.finger_b_columns_mirrored);
}

TEST(TactileConfig, GivenValuesAreKept) {
  ajar::config::TactileParameters p;
  p.set_gain_kpa_per_count(0.1);
  p.set_zero_offset_counts(30);
  p.set_contact_threshold(1.5);
  p.set_finger_b_columns_mirrored(true);
  for (int i = 0; i < 112; ++i) p.add_per_cell_gain(i == 7 ? 1.2f : 1.0f);
  const TactileConfig c = tactile_config_from_parameters(p);
  EXPECT_DOUBLE_EQ(c.calibration.gain_kpa_per_count, 0.1);
  EXPECT_EQ(c.calibration.cell_offset[50], 30);
  EXPECT_FLOAT_EQ(c.calibration.cell_gain[7], 1.2f);
  EXPECT_DOUBLE_EQ(c.moments.contact_threshold_n, 1.5);
  EXPECT_TRUE(c.finger_b_columns_mirrored);
}

TEST(TactileConfig, BadValuesNameTheFieldAndTheExpectation) {
  ajar::config::TactileParameters p;
  p.add_per_cell_gain(1.0f);
  EXPECT_NE(error_of(p).find("per_cell_gain has 1 values; expected none or 112"), std::string::npos)
      << error_of(p);

  ajar::config::TactileParameters q;
  q.set_gain_kpa_per_count(-1.0);
  EXPECT_NE(error_of(q).find("gain_kpa_per_count"), std::string::npos);

  ajar::config::TactileParameters r;
  r.set_zero_offset_counts(4095);
  EXPECT_NE(error_of(r).find("zero_offset_counts"), std::string::npos);

  ajar::config::TactileParameters s;
  for (int i = 0; i < 112; ++i) s.add_per_cell_offset(i == 3 ? 5000 : 0);
  EXPECT_NE(error_of(s).find("per_cell_offset[3]"), std::string::npos);
}

}  // namespace
}  // namespace ajar::tactile
