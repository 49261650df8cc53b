// Gripper command clamping and the base velocity limiter (speed, ramp, deadline).
#include "ajar/arm/command_limits.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace ajar::arm {
namespace {

TEST(GripperLimits, ClampsWidthForceAndSpeed) {
  std::string why;
  const auto out = limit_gripper_command({1, 0.5, 2.0, 500}, {0.1, 80, 0.1}, &why);
  ASSERT_TRUE(out);
  EXPECT_DOUBLE_EQ(out->width, 0.1);
  EXPECT_DOUBLE_EQ(out->speed, 0.1);
  EXPECT_DOUBLE_EQ(out->max_force, 80);
  EXPECT_EQ(out->mode, 1);
  const auto neg = limit_gripper_command({0, -0.01, 0.0, -3}, {0.1, 80, 0.1}, &why);
  ASSERT_TRUE(neg);
  EXPECT_DOUBLE_EQ(neg->width, 0.0);
  EXPECT_DOUBLE_EQ(neg->speed, 0.1);  // 0 = default speed
  EXPECT_DOUBLE_EQ(neg->max_force, 0.0);
}

TEST(GripperLimits, RejectsUnknownModeAndNaN) {
  std::string why;
  EXPECT_FALSE(limit_gripper_command({7, 0.05, 0.05, 10}, {}, &why));
  EXPECT_NE(why.find("mode"), std::string::npos);
  EXPECT_FALSE(limit_gripper_command({0, std::nan(""), 0.05, 10}, {}, &why));
}

TEST(BaseLimiter, ClampsRampsAndStopsAfterTheDeadline) {
  BaseLimits l;
  l.max_linear_speed = 0.5;
  l.max_angular_speed = 1.0;
  l.max_linear_accel = 1.0;
  l.timeout = 0.25;
  BaseCommandLimiter b(l);
  EXPECT_TRUE(b.timed_out());
  ASSERT_TRUE(b.on_command({3.0, 4.0, 5.0}, 0.0));
  BaseVelocityValues v = b.update(0.0, 0.02);
  EXPECT_NEAR(std::hypot(v.vx, v.vy), 0.02, 1e-12);  // 1 m/s^2 * 20 ms
  for (int i = 1; i <= 30; ++i) {  // planner at 50 Hz
    b.on_command({3.0, 4.0, 5.0}, i * 0.02);
    v = b.update(i * 0.02, 0.02);
  }
  EXPECT_NEAR(std::hypot(v.vx, v.vy), 0.5, 1e-9);    // clamped to 0.5 m/s, direction kept
  EXPECT_NEAR(v.vy / v.vx, 4.0 / 3.0, 1e-9);
  EXPECT_NEAR(v.wz, 1.0, 1e-9);
  EXPECT_FALSE(b.timed_out());
  v = b.update(31 * 0.02, 0.02);
  EXPECT_FALSE(b.timed_out());
  for (int i = 32; i <= 100; ++i) v = b.update(i * 0.02, 0.02);  // 1.4 s without a command
  EXPECT_TRUE(b.timed_out());
  EXPECT_NEAR(v.vx, 0.0, 1e-12);
  EXPECT_NEAR(v.wz, 0.0, 1e-12);
  EXPECT_FALSE(b.on_command({std::nan(""), 0, 0}, 2.0));
}

}  // namespace
}  // namespace ajar::arm
