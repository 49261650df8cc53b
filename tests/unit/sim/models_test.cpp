// Pure sensor models: tactile spreading and counts, Kinect depth noise and quantisation.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "ajar/sim/kinect_model.hpp"
#include "ajar/sim/tactile_model.hpp"

namespace ajar::sim {
namespace {

TEST(TactileModel, PointContactConservesForceAndPeaksUnderIt) {
  TactileModel m;
  const auto kpa = m.pressures_kpa({{1, 2.0, 4.0, 3.0, 7}});
  EXPECT_NEAR(m.total_force(kpa), 3.0, 1e-9);
  EXPECT_NEAR(m.total_force(kpa, 1, 1), 3.0, 1e-9) << "all on module 1";
  const int peak = static_cast<int>(std::max_element(kpa.begin(), kpa.end()) - kpa.begin());
  EXPECT_EQ(peak, 28 + 4 * 4 + 2);
}

TEST(TactileModel, ContactAtTheEdgeStaysInItsModule) {
  TactileModel m;
  const auto kpa = m.pressures_kpa({{2, -0.5, 6.5, 2.0, 1}});
  EXPECT_NEAR(m.total_force(kpa, 2, 1), 2.0, 1e-9);
  EXPECT_EQ(m.total_force(kpa, 3, 1), 0.0);
}

TEST(TactileModel, TwoContactsOfOneBodyMakeALineLoad) {
  TactileModel m;
  const auto kpa = m.pressures_kpa({{0, 0.0, 3.0, 2.0, 5}, {0, 3.0, 3.0, 2.0, 5}});
  EXPECT_NEAR(m.total_force(kpa), 4.0, 1e-9);
  // The middle columns get as much as the ends: a line, not two blobs.
  EXPECT_GT(kpa[3 * 4 + 1], 0.8 * kpa[3 * 4 + 0]);
  EXPECT_GT(kpa[3 * 4 + 1], 5 * kpa[0 * 4 + 1]);
}

TEST(TactileModel, CountsAreTwelveBitAndSaturate) {
  TactileModel m;
  EXPECT_EQ(m.counts(0.0, 0.0), 0);
  EXPECT_EQ(m.counts(125.0, 0.0), 2048);  // half of 250 kPa full scale: round(2047.5)
  EXPECT_EQ(m.counts(1000.0, 0.0), 4095);
  EXPECT_EQ(m.counts(0.0, -5.0), 0);
}

TEST(KinectModel, NoiseSigmaFollowsNguyen) {
  EXPECT_NEAR(KinectNoiseModel::sigma_z(0.4), 0.0012, 1e-12);
  EXPECT_NEAR(KinectNoiseModel::sigma_z(2.4), 0.0012 + 0.0019 * 4, 1e-12);
}

TEST(KinectModel, QuantisationStepGrowsWithTheSquareOfDepth) {
  // One disparity step is about 3.07e-3 z^2 m: 3 mm at 1 m, 12 mm at 2 m.
  auto step_at = [](double z) {
    const double q = KinectNoiseModel::quantise(z);
    double next = z;
    while (KinectNoiseModel::quantise(next) == q) next += 1e-4;
    double prev = z;
    while (KinectNoiseModel::quantise(prev) == q) prev -= 1e-4;
    return next - prev;
  };
  EXPECT_NEAR(step_at(1.0), 3.07e-3, 0.5e-3);
  EXPECT_NEAR(step_at(2.0), 12.3e-3, 1.0e-3);
}

std::vector<float> plane(float z) {
  return std::vector<float>(static_cast<size_t>(KinectIntrinsics::kWidth) * KinectIntrinsics::kHeight, z);
}

TEST(KinectModel, NoisyPlaneHasTheRightMeanAndSpread) {
  KinectNoiseModel m;
  m.quantise_disparity = false;
  std::vector<uint16_t> mm;
  m.apply(plane(2.0f), mm, 42);
  double mean = 0, sq = 0;
  for (uint16_t v : mm) {
    mean += v / double(mm.size());
    sq += double(v) * v / double(mm.size());
  }
  const double sd = std::sqrt(sq - mean * mean);
  EXPECT_NEAR(mean, 2000.0, 0.1);
  EXPECT_NEAR(sd, KinectNoiseModel::sigma_z(2.0) * 1000, 0.1 * KinectNoiseModel::sigma_z(2.0) * 1000);
  std::vector<uint16_t> again;
  m.apply(plane(2.0f), again, 42);
  EXPECT_EQ(mm, again) << "same seed, same frame";
}

TEST(KinectModel, PixelDrawsAreStandardNormalIndependentAndKeyedByFrame) {
  constexpr int N = 200000;
  double mean = 0, sq = 0, lag1 = 0, cross = 0, beyond3 = 0;
  double prev = KinectNoiseModel::standard_normal(5, 0);
  for (int i = 1; i <= N; ++i) {
    const double x = KinectNoiseModel::standard_normal(5, static_cast<uint64_t>(i));
    mean += x / N;
    sq += x * x / N;
    lag1 += x * prev / N;  // neighbouring pixels
    cross += x * KinectNoiseModel::standard_normal(6, static_cast<uint64_t>(i)) / N;  // next frame
    beyond3 += std::abs(x) > 3.0 ? 1.0 / N : 0.0;
    prev = x;
  }
  EXPECT_NEAR(mean, 0.0, 0.01);
  EXPECT_NEAR(std::sqrt(sq - mean * mean), 1.0, 0.01);
  EXPECT_NEAR(lag1, 0.0, 0.01) << "neighbouring pixels correlated";
  EXPECT_NEAR(cross, 0.0, 0.01) << "the same pixel in two frames correlated";
  EXPECT_NEAR(beyond3, 0.0027, 0.0006) << "Gaussian tails (P(|x| > 3) = 0.27 %)";
  EXPECT_EQ(KinectNoiseModel::standard_normal(5, 17), KinectNoiseModel::standard_normal(5, 17));
}

TEST(KinectModel, UpsampleSpreadsEachValueOverAFactorSquare) {
  const std::vector<uint16_t> in = {1, 2, 3, 4, 5, 6};  // 3 x 2
  std::vector<uint16_t> out;
  upsample(in, 3, 2, 1, 2, out);
  ASSERT_EQ(out.size(), 24u);
  const std::vector<uint16_t> want = {1, 1, 2, 2, 3, 3, 1, 1, 2, 2, 3, 3, 4, 4, 5, 5, 6, 6, 4, 4, 5, 5, 6, 6};
  EXPECT_EQ(out, want);
  const std::vector<uint8_t> rgb = {10, 20, 30, 40, 50, 60};  // 2 x 1, 3 channels
  std::vector<uint8_t> big;
  upsample(rgb, 2, 1, 3, 2, big);
  const std::vector<uint8_t> want_rgb = {10, 20, 30, 10, 20, 30, 40, 50, 60, 40, 50, 60,
                                         10, 20, 30, 10, 20, 30, 40, 50, 60, 40, 50, 60};
  EXPECT_EQ(big, want_rgb);
}

TEST(KinectModel, OutOfRangeAndFarSideOfEdgesAreInvalid) {
  KinectNoiseModel m;
  m.noise = false;
  auto depth = plane(1.0f);
  constexpr int W = KinectIntrinsics::kWidth;
  for (int v = 100; v < 200; ++v)
    for (int u = 100; u < 200; ++u) depth[v * W + u] = 0.8f;  // a box 20 cm in front
  depth[5] = 0.3f;   // too near
  depth[6] = 4.5f;   // too far
  depth[7] = 0.0f;   // nothing
  std::vector<uint16_t> mm;
  m.apply(depth, mm, 1);
  EXPECT_EQ(mm[5], 0);
  EXPECT_EQ(mm[6], 0);
  EXPECT_EQ(mm[7], 0);
  EXPECT_NEAR(mm[150 * W + 150], 800, 2);
  EXPECT_NE(mm[150 * W + 100], 0) << "the near side of the edge is kept";
  EXPECT_EQ(mm[150 * W + 99], 0) << "the far side (shadow) is invalid";
  EXPECT_NEAR(mm[150 * W + 50], 1000, 3);
}

}  // namespace
}  // namespace ajar::sim
