// resolve_settings: the fractions that used to be inline factors in Monitor::step.
#include <gtest/gtest.h>

#include "ajar/monitor/settings.hpp"

namespace ajar::monitor {
namespace {

TEST(MonitorSettingsFractions, DefaultsAreTheFormerInlineFactors) {
  MonitorSettings s;
  std::string err;
  ASSERT_TRUE(resolve_settings(config::MonitorParameters{}, s, err)) << err;
  EXPECT_DOUBLE_EQ(s.wrong_direction_force_fraction, 0.9);
  EXPECT_DOUBLE_EQ(s.blocked_window_fill, 0.9);
  EXPECT_DOUBLE_EQ(s.success_fraction, 0.95);
  EXPECT_DOUBLE_EQ(s.push_success_fraction, 0.8);
}

TEST(MonitorSettingsFractions, TakenFromTheParameters) {
  config::MonitorParameters p;
  p.set_wrong_direction_force_fraction(0.8);
  p.set_blocked_window_fill(1.0);
  p.set_success_fraction(0.9);
  p.set_push_success_fraction(0.7);
  MonitorSettings s;
  std::string err;
  ASSERT_TRUE(resolve_settings(p, s, err)) << err;
  EXPECT_DOUBLE_EQ(s.wrong_direction_force_fraction, 0.8);
  EXPECT_DOUBLE_EQ(s.blocked_window_fill, 1.0);
  EXPECT_DOUBLE_EQ(s.success_fraction, 0.9);
  EXPECT_DOUBLE_EQ(s.push_success_fraction, 0.7);
}

TEST(MonitorSettingsFractions, AboveOneOrNegativeIsRejectedWithTheField) {
  MonitorSettings s;
  std::string err;
  config::MonitorParameters p;
  p.set_success_fraction(1.05);
  EXPECT_FALSE(resolve_settings(p, s, err));
  EXPECT_NE(err.find("success_fraction"), std::string::npos);
  p = {};
  p.set_blocked_window_fill(-0.5);
  EXPECT_FALSE(resolve_settings(p, s, err));
  EXPECT_NE(err.find("blocked_window_fill"), std::string::npos);
}

}  // namespace
}  // namespace ajar::monitor
