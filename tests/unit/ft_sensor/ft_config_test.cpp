// FtSensorParameters -> FtConfig: defaults for fields left at 0, clear errors for bad values.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "ajar/ft_sensor/config.hpp"

namespace ajar::ft_sensor {
namespace {

std::string error_of(const ajar::config::FtSensorParameters& p) {
  try {
    ft_config_from_parameters(p);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(FtConfig, EmptyParametersGiveTheIssueDefaults) {
  const FtConfig c = ft_config_from_parameters({});
  EXPECT_EQ(c.median_window, 7u);
  EXPECT_EQ(c.average_window, 25u);
  EXPECT_EQ(c.range, (Vector6{80, 80, 240, 4, 4, 4}));
  EXPECT_DOUBLE_EQ(c.load.mass_kg, 0.9);
  EXPECT_DOUBLE_EQ(c.load.com_S.z(), 0.055);
  EXPECT_DOUBLE_EQ(c.load.gravity, 9.81);
  EXPECT_TRUE(c.gravity_compensation);
  EXPECT_FALSE(c.tare_on_start);
  EXPECT_TRUE(c.q_GS.isApprox(Eigen::Quaterniond::Identity()));
}

TEST(FtConfig, GivenValuesAreKept) {
  ajar::config::FtSensorParameters p;
  p.set_median_window(5);
  p.set_average_window(10);
  for (double r : {150, 150, 150, 4, 4, 8}) p.add_range(r);  // SCHUNK FTC 50-40 of seed 000
  p.set_gripper_mass(1.2);
  for (double v : {0.0, 0.01, 0.07}) p.add_gripper_com_s(v);
  for (double v : {0.0, 0.0, -0.16, 0.0, 0.0, 0.70710678, 0.70710678}) p.add_x_gs(v);
  p.set_gravity_compensation_off(true);
  const FtConfig c = ft_config_from_parameters(p);
  EXPECT_EQ(c.median_window, 5u);
  EXPECT_EQ(c.range[5], 8.0);
  EXPECT_DOUBLE_EQ(c.load.mass_kg, 1.2);
  EXPECT_DOUBLE_EQ(c.load.com_S.y(), 0.01);
  EXPECT_NEAR(c.q_GS.z(), 0.70710678, 1e-6);
  EXPECT_FALSE(c.gravity_compensation);
}

TEST(FtConfig, BadValuesNameTheFieldAndTheExpectation) {
  ajar::config::FtSensorParameters p;
  p.add_range(80);
  EXPECT_NE(error_of(p).find("range has 1 values; expected 6"), std::string::npos) << error_of(p);

  ajar::config::FtSensorParameters q;
  for (double v : {0, 0, 0, 0, 0, 0, 0}) q.add_x_gs(v);
  EXPECT_NE(error_of(q).find("unit quaternion"), std::string::npos) << error_of(q);

  ajar::config::FtSensorParameters r;
  r.set_gripper_mass(-1);
  EXPECT_NE(error_of(r).find("gripper_mass"), std::string::npos);

  ajar::config::FtSensorParameters s;
  s.set_median_window(1000000);
  EXPECT_NE(error_of(s).find("median_window"), std::string::npos);

  ajar::config::FtSensorParameters u;
  u.add_gripper_com_s(0.1);
  EXPECT_NE(error_of(u).find("gripper_com_S has 1 values"), std::string::npos);
}

}  // namespace
}  // namespace ajar::ft_sensor
