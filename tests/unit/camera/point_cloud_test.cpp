// Organised XYZRGB cloud: a plane at a known depth gives hand-computed points; invalid is NaN.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "ajar/camera/point_cloud.hpp"

namespace ajar::camera {
namespace {

struct Point {
  float x, y, z;
  std::uint32_t rgb;
};

Point point_at(const std::vector<std::uint8_t>& cloud, int u, int v, int width = 640) {
  Point p;
  const std::uint8_t* base = cloud.data() + (static_cast<std::size_t>(v) * width + u) * kPointStep;
  std::memcpy(&p.x, base + kOffsetX, 4);
  std::memcpy(&p.y, base + kOffsetY, 4);
  std::memcpy(&p.z, base + kOffsetZ, 4);
  std::memcpy(&p.rgb, base + kOffsetRgb, 4);
  return p;
}

class PointCloudTest : public ::testing::Test {
 protected:
  // A fronto-parallel plane 2 m away, colour (10, 20, 30), with one invalid pixel (10, 20) and
  // one beyond the 4 m range limit (11, 20).
  void SetUp() override {
    depth.assign(640 * 480, 2000);
    rgb.assign(640 * 480 * 3, 0);
    for (std::size_t i = 0; i < 640 * 480; ++i) {
      rgb[3 * i] = 10;
      rgb[3 * i + 1] = 20;
      rgb[3 * i + 2] = 30;
    }
    depth[20 * 640 + 10] = kDepthInvalidMm;
    depth[20 * 640 + 11] = 5000;
    cloud.assign(organised_cloud_bytes(k), 0xAB);
  }
  Intrinsics k;  // Kinect v1 defaults: fx = fy = 594.2, cx = 319.5, cy = 239.5
  std::vector<std::uint16_t> depth;
  std::vector<std::uint8_t> rgb;
  std::vector<std::uint8_t> cloud;
};

TEST_F(PointCloudTest, PlaneAtKnownDepthGivesHandComputedPoints) {
  const std::size_t valid = fill_organised_xyzrgb({depth.data(), rgb.data(), 640, 480}, k, {}, cloud.data());
  EXPECT_EQ(valid, 640u * 480u - 2u);
  EXPECT_EQ(cloud.size(), 640u * 480u * 16u);
  // Corner (0, 0): x = -319.5 * 2 / 594.2 = -1.075395, y = -239.5 * 2 / 594.2 = -0.806126.
  const Point top_left = point_at(cloud, 0, 0);
  EXPECT_NEAR(top_left.x, -1.075395f, 1e-5);
  EXPECT_NEAR(top_left.y, -0.806126f, 1e-5);
  EXPECT_FLOAT_EQ(top_left.z, 2.0f);
  const Point bottom_right = point_at(cloud, 639, 479);
  EXPECT_NEAR(bottom_right.x, 1.075395f, 1e-5);
  EXPECT_NEAR(bottom_right.y, 0.806126f, 1e-5);
  // (419, 239): x = 99.5 * 2 / 594.2 = 0.334904, y = -0.5 * 2 / 594.2 = -0.001683.
  const Point p = point_at(cloud, 419, 239);
  EXPECT_NEAR(p.x, 0.334904f, 1e-5);
  EXPECT_NEAR(p.y, -0.001683f, 1e-5);
  EXPECT_EQ(p.rgb, 0x000A141Eu);  // packed 0x00RRGGBB
}

TEST_F(PointCloudTest, InvalidAndOutOfRangePixelsAreNaNAndKeepTheirSlot) {
  fill_organised_xyzrgb({depth.data(), rgb.data(), 640, 480}, k, {}, cloud.data());
  for (int u : {10, 11}) {
    const Point p = point_at(cloud, u, 20);
    EXPECT_TRUE(std::isnan(p.x) && std::isnan(p.y) && std::isnan(p.z)) << "pixel " << u;
    EXPECT_EQ(p.rgb, 0x000A141Eu);
  }
  // Neighbours are untouched by the invalid ones (organised layout, pixel order).
  EXPECT_FLOAT_EQ(point_at(cloud, 12, 20).z, 2.0f);
  EXPECT_FLOAT_EQ(point_at(cloud, 9, 20).z, 2.0f);
}

TEST_F(PointCloudTest, AllInvalidFrameGivesNoFinitePointAndNeverZero) {
  std::fill(depth.begin(), depth.end(), kDepthInvalidMm);
  const std::size_t valid = fill_organised_xyzrgb({depth.data(), nullptr, 640, 480}, k, {}, cloud.data());
  EXPECT_EQ(valid, 0u);
  for (int v = 0; v < 480; v += 7) {
    for (int u = 0; u < 640; u += 13) {
      const Point p = point_at(cloud, u, v);
      ASSERT_TRUE(std::isnan(p.z)) << u << "," << v;
      EXPECT_EQ(p.rgb, 0u);  // no colour given: black
    }
  }
}

TEST_F(PointCloudTest, RangeLimitsAreConfigurable) {
  // With a 1.5 m maximum the whole 2 m plane is out of range.
  EXPECT_EQ(fill_organised_xyzrgb({depth.data(), rgb.data(), 640, 480}, k, {0.4, 1.5}, cloud.data()), 0u);
  // With 6 m the 5 m pixel is valid: z = 5.
  fill_organised_xyzrgb({depth.data(), rgb.data(), 640, 480}, k, {0.4, 6.0}, cloud.data());
  EXPECT_FLOAT_EQ(point_at(cloud, 11, 20).z, 5.0f);
}

TEST_F(PointCloudTest, SizeMismatchIsAnErrorNotAnOverrun) {
  EXPECT_THROW(fill_organised_xyzrgb({depth.data(), rgb.data(), 320, 240}, k, {}, cloud.data()),
               std::invalid_argument);
}

}  // namespace
}  // namespace ajar::camera
