// Kinect v1 raw 11-bit disparity to millimetres: z = 1 / (-0.00307 raw + 3.3309), 2047 invalid.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ajar/camera/depth_conversion.hpp"

namespace ajar::camera {
namespace {

TEST(DepthConversion, HandComputedCounts) {
  // raw 0: 1 / 3.3309 = 0.300219 m; raw 600: 1 / 1.4889 = 0.671637 m; raw 1000: 1 / 0.2609 = 3.83289 m.
  EXPECT_NEAR(raw11_to_metres(0), 0.300219, 1e-6);
  EXPECT_NEAR(raw11_to_metres(600), 0.671637, 1e-6);
  EXPECT_NEAR(raw11_to_metres(1000), 3.832886, 1e-6);
  const Raw11ToMillimetres to_mm;
  EXPECT_EQ(to_mm(0), 300);
  EXPECT_EQ(to_mm(600), 672);
  EXPECT_EQ(to_mm(1000), 3833);
}

TEST(DepthConversion, InvalidCountsStayInvalid) {
  const Raw11ToMillimetres to_mm;
  EXPECT_TRUE(std::isnan(raw11_to_metres(kRaw11Invalid)));
  EXPECT_EQ(to_mm(kRaw11Invalid), kDepthInvalidMm);
  // raw 1080: 1 / 0.0153 = 65.36 m still fits in mm; raw 1081: 81.8 m does not; raw 1085 and up
  // give a negative model depth.
  EXPECT_EQ(to_mm(1080), 65359);
  EXPECT_EQ(to_mm(1081), kDepthInvalidMm);
  EXPECT_EQ(to_mm(1085), kDepthInvalidMm);
  EXPECT_EQ(to_mm(2046), kDepthInvalidMm);
  EXPECT_EQ(to_mm(4095), kDepthInvalidMm);  // not an 11-bit count
}

TEST(DepthConversion, ConvertsABufferAndNeverYieldsZeroForValidCounts) {
  const Raw11ToMillimetres to_mm;
  std::vector<std::uint16_t> raw(2048), mm(2048);
  for (std::size_t i = 0; i < raw.size(); ++i) raw[i] = static_cast<std::uint16_t>(i);
  to_mm.convert(raw.data(), mm.data(), raw.size());
  for (std::size_t i = 0; i < raw.size(); ++i) {
    EXPECT_EQ(mm[i], to_mm(raw[i]));
    EXPECT_EQ(mm[i] == kDepthInvalidMm, std::isnan(raw11_to_metres(raw[i]))) << "raw " << i;
  }
  // Depth grows with the count over the valid span (a disparity model).
  for (std::size_t i = 1; i <= 1080; ++i) EXPECT_GE(mm[i], mm[i - 1]);
}

}  // namespace
}  // namespace ajar::camera
