// FtProcessor bookkeeping: saturation per axis (ATI Mini40 ranges), held over the filter span;
// rejected non-finite samples and stamps going back; tare waiting for settled filters and a pose; no pose yet.
#include <gtest/gtest.h>

#include <cmath>

#include "ajar/ft_sensor/processor.hpp"

namespace ajar::ft_sensor {
namespace {

FtConfig no_gravity() {
  FtConfig c;
  c.gravity_compensation = false;
  return c;
}

TEST(FtProcessor, SaturationIsPerAxisAtTheMini40RangesAndHeldForTheFilterSpan) {
  FtProcessor proc(no_gravity());
  FtOutput out;
  double t = 0;
  for (int i = 0; i < 40; ++i) proc.process(t += 1e-3, Vector6{}, out);
  EXPECT_FALSE(out.any_saturated);

  proc.process(t += 1e-3, {79.9, -79.9, 239.9, 3.99, -3.99, 3.99}, out);
  EXPECT_FALSE(out.any_saturated);
  proc.process(t += 1e-3, {0, 0, -240.0, 0, 0, 0}, out);  // Fz at its range
  EXPECT_TRUE(out.any_saturated);
  EXPECT_TRUE(out.saturated[2]);
  for (std::size_t a : {0u, 1u, 3u, 4u, 5u}) EXPECT_FALSE(out.saturated[a]) << a;
  proc.process(t += 1e-3, {0, 0, 0, 0, 4.0, 0}, out);  // Ty
  EXPECT_TRUE(out.saturated[4]);

  // Fz was last saturated 1 sample ago; it stays flagged for 31 samples in all.
  for (int i = 0; i < 29; ++i) proc.process(t += 1e-3, Vector6{}, out);
  EXPECT_TRUE(out.saturated[2]);
  proc.process(t += 1e-3, Vector6{}, out);
  EXPECT_FALSE(out.saturated[2]);
  EXPECT_TRUE(out.saturated[4]);
  proc.process(t += 1e-3, Vector6{}, out);
  EXPECT_FALSE(out.any_saturated);
}

TEST(FtProcessor, NonFiniteSamplesAreDroppedAndCounted) {
  FtProcessor proc(no_gravity());
  FtOutput out;
  ASSERT_TRUE(proc.process(0.001, {1, 1, 1, 0, 0, 0}, out));
  FtOutput untouched = out;
  EXPECT_FALSE(proc.process(0.002, {std::nan(""), 0, 0, 0, 0, 0}, out));
  EXPECT_FALSE(proc.process(0.003, {0, 0, 0, 0, INFINITY, 0}, out));
  EXPECT_EQ(out.wrench_S, untouched.wrench_S);
  ASSERT_TRUE(proc.process(0.004, {1, 1, 1, 0, 0, 0}, out));
  EXPECT_EQ(out.rejected_samples, 2u);
  EXPECT_NEAR(out.wrench_S[0], 1.0, 1e-12);  // the NaN never entered the filters
}

TEST(FtProcessor, TareWaitsForSettledFiltersThenRemovesTheOffset) {
  FtProcessor proc(no_gravity());
  FtOutput out;
  const Vector6 offset = {2, -1, 5, 0.1, 0.2, -0.3};
  proc.request_tare();
  double t = 0;
  for (int i = 0; i < 30; ++i) {
    proc.process(t += 1e-3, offset, out);
    EXPECT_TRUE(out.tare_pending) << i;
    EXPECT_FALSE(out.tared);
  }
  proc.process(t += 1e-3, offset, out);  // 31st sample: settled
  EXPECT_TRUE(out.tared);
  EXPECT_FALSE(out.tare_pending);
  for (std::size_t a = 0; a < 6; ++a) EXPECT_NEAR(out.wrench_S[a], 0.0, 1e-12);
  proc.clear_tare();
  proc.process(t += 1e-3, offset, out);
  EXPECT_FALSE(out.tared);
  EXPECT_NEAR(out.wrench_S[2], 5.0, 1e-12);
}

TEST(FtProcessor, WithoutAPoseTheWeightStaysInAndTheWorldOutputIsInvalid) {
  FtConfig c;  // gravity compensation on, 0.9 kg
  c.tare_on_start = true;
  FtProcessor proc(c);
  FtOutput out;
  for (int i = 0; i < 50; ++i) proc.process(1e-3 * i, {0, 0, -8.829, 0, 0, 0}, out);
  EXPECT_FALSE(out.gravity_compensated);
  EXPECT_FALSE(out.world_valid);
  EXPECT_TRUE(out.tare_pending);  // a bias without the weight model would be wrong later
  EXPECT_NEAR(out.wrench_S[2], -8.829, 1e-9);
  EXPECT_EQ(out.pose_age, 0.0);

  proc.set_sensor_orientation(0.040, Eigen::Matrix3d::Identity());
  proc.process(0.050, {0, 0, -0.9 * 9.81, 0, 0, 0}, out);
  EXPECT_TRUE(out.gravity_compensated);
  EXPECT_TRUE(out.tared);
  EXPECT_NEAR(out.pose_age, 0.010, 1e-12);
  EXPECT_NEAR(out.wrench_S[2], 0.0, 1e-9);
}

// Stamps going back (README "Faults"): out of order by up to 1 s is dropped and counted, the last
// output standing and the filters untouched; further back is a source that started again.
TEST(FtProcessor, StampsGoingBackAreDroppedUnlessTheSourceStartedAgain) {
  FtProcessor proc(no_gravity());
  FtOutput out;
  double t = 10.0;
  for (int i = 0; i < 40; ++i) ASSERT_TRUE(proc.process(t += 1e-3, {2, 0, 0, 0, 0, 0}, out));
  const FtOutput before = out;
  EXPECT_FALSE(proc.process(t - 0.5e-3, {50, 0, 0, 0, 0, 0}, out));
  EXPECT_EQ(proc.last_rejection(), FtProcessor::Rejection::kStampBack);
  EXPECT_FALSE(proc.process(t - 0.9, {50, 0, 0, 0, 0, 0}, out));
  EXPECT_EQ(out.wrench_S, before.wrench_S);
  EXPECT_TRUE(proc.process(t, {2, 0, 0, 0, 0, 0}, out)) << "the same stamp again is taken";
  EXPECT_NEAR(out.wrench_S[0], 2.0, 1e-12) << "the dropped 50 N never entered the filters";
  EXPECT_EQ(out.rejected_samples, 2u);
  EXPECT_EQ(proc.source_restarts(), 0u);
  // A trace played with --loop: back to its start, 10 s earlier.
  EXPECT_TRUE(proc.process(0.001, {2, 0, 0, 0, 0, 0}, out));
  EXPECT_EQ(proc.source_restarts(), 1u);
  EXPECT_EQ(proc.last_rejection(), FtProcessor::Rejection::kNone);
  EXPECT_TRUE(proc.process(0.002, {2, 0, 0, 0, 0, 0}, out));
}

}  // namespace
}  // namespace ajar::ft_sensor
