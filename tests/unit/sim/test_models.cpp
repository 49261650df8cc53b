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
