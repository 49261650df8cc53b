// Seed 000 eq. 1-9 on hand-computed pads. Cell force f = p [kPa] * 3.8^2 mm^2 * 1e-3 = p * 0.01444 N;
// coordinates x = column * 3.8 mm, y = row * 3.8 mm.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "ajar/tactile/moments.hpp"

namespace ajar::tactile {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kPitch = 3.8;
constexpr double kNewtonPerKpa = kPitch * kPitch * 1e-3;  // per cell

struct Pad {
  std::array<float, kCellsPerModule> p{};
  std::array<bool, kCellsPerModule> sat{};
  void set(std::size_t row, std::size_t col, float kpa) { p[row * kColumns + col] = kpa; }
};

ModuleFeatures features(const Pad& pad, bool mirror = false) {
  return compute_module_features(pad.p.data(), pad.sat.data(), MomentConfig{}, mirror);
}

void expect_all_finite(const ModuleFeatures& f) {
  for (double v : {f.m00, f.x_c, f.y_c, f.mu20, f.mu02, f.mu11, f.eccentricity, f.theta}) {
    EXPECT_TRUE(std::isfinite(v));
  }
}

TEST(TactileMoments, EmptyPadGivesZerosAndNoContactNeverNaN) {
  const ModuleFeatures f = features(Pad{});
  expect_all_finite(f);
  EXPECT_EQ(f.m00, 0.0);
  EXPECT_EQ(f.x_c, 0.0);
  EXPECT_EQ(f.y_c, 0.0);
  EXPECT_EQ(f.eccentricity, 0.0);
  EXPECT_EQ(f.theta, 0.0);
  EXPECT_FALSE(f.contact);
  EXPECT_FALSE(f.shape_valid);
  EXPECT_EQ(f.loaded_cells, 0);
}

TEST(TactileMoments, SingleCellGivesItsPositionAndAFlaggedShape) {
  Pad pad;
  pad.set(3, 2, 100.0f);  // 1.444 N at x = 7.6 mm, y = 11.4 mm
  const ModuleFeatures f = features(pad);
  expect_all_finite(f);
  EXPECT_NEAR(f.m00, 1.444, 1e-9);
  EXPECT_NEAR(f.x_c, 7.6, 1e-9);
  EXPECT_NEAR(f.y_c, 11.4, 1e-9);
  EXPECT_NEAR(f.mu20, 0.0, 1e-12);
  EXPECT_NEAR(f.mu02, 0.0, 1e-12);
  EXPECT_NEAR(f.mu11, 0.0, 1e-12);
  EXPECT_TRUE(f.contact);
  EXPECT_FALSE(f.shape_valid);
  EXPECT_EQ(f.eccentricity, 0.0);
  EXPECT_EQ(f.theta, 0.0);
  EXPECT_EQ(f.loaded_cells, 1);
}

TEST(TactileMoments, UniformPadIsTotalForceAtThePadCentre) {
  Pad pad;
  pad.p.fill(100.0f);
  const ModuleFeatures f = features(pad);
  EXPECT_NEAR(f.m00, 28 * 100 * kNewtonPerKpa, 1e-9);  // 40.432 N
  EXPECT_NEAR(f.x_c, 1.5 * kPitch, 1e-9);
  EXPECT_NEAR(f.y_c, 3.0 * kPitch, 1e-9);
  EXPECT_NEAR(f.mu11, 0.0, 1e-9);
}

// Blob elongated along y (along the finger), centred on cell (row 3, column 1), P = 10 kPa:
//   row 1: P; row 2: 2P; row 3: P 4P P (columns 0 1 2); row 4: 2P; row 5: P   (all column 1)
// In cell units: sum = 12P, centroid (x, y) = (1, 3); mu20 = 1*P + 1*P = 2P;
// mu02 = 2*(1*2P) + 2*(4*P) = 12P; mu11 = 0.
// eps = (12 - 2)^2 / (12 + 2)^2 = 100/196; theta = 1/2 atan2(0, 2 - 12) = pi/2 (major axis y).
TEST(TactileMoments, EllipticalBlobAlongYGivesHandComputedMoments) {
  const float P = 10.0f;
  Pad pad;
  pad.set(1, 1, P);
  pad.set(2, 1, 2 * P);
  pad.set(3, 0, P);
  pad.set(3, 1, 4 * P);
  pad.set(3, 2, P);
  pad.set(4, 1, 2 * P);
  pad.set(5, 1, P);
  const ModuleFeatures f = features(pad);
  const double unit = P * kNewtonPerKpa * kPitch * kPitch;  // P cell^2 -> N mm^2
  EXPECT_NEAR(f.m00, 12 * P * kNewtonPerKpa, 1e-9);
  EXPECT_NEAR(f.x_c, 1.0 * kPitch, 1e-9);
  EXPECT_NEAR(f.y_c, 3.0 * kPitch, 1e-9);
  EXPECT_NEAR(f.mu20, 2 * unit, 1e-9);
  EXPECT_NEAR(f.mu02, 12 * unit, 1e-9);
  EXPECT_NEAR(f.mu11, 0.0, 1e-9);
  EXPECT_NEAR(f.eccentricity, 100.0 / 196.0, 1e-9);
  EXPECT_NEAR(f.theta, kPi / 2, 1e-9);
  EXPECT_TRUE(f.shape_valid);
  EXPECT_EQ(f.loaded_cells, 7);
}

// Diagonal blob centred on (row 3, column 1), where mu20 = mu02 so eq. 9 without atan2 divides
// by zero: (3,1) 4P; (2,0) 2P; (4,2) 2P; (2,2) P; (4,0) P.
// Cell units: sum 10P, centroid (1, 3); offsets (dx, dy): (-1,-1) 2P, (1,1) 2P, (1,-1) P, (-1,1) P
// mu20 = mu02 = 6P; mu11 = 2 + 2 - 1 - 1 = 2P; eps = (0 + 4*4) / 12^2 = 1/9; theta = pi/4.
TEST(TactileMoments, DiagonalBlobWithEqualSecondMomentsGivesPiOverFour) {
  const float P = 20.0f;
  Pad pad;
  pad.set(3, 1, 4 * P);
  pad.set(2, 0, 2 * P);
  pad.set(4, 2, 2 * P);
  pad.set(2, 2, P);
  pad.set(4, 0, P);
  const ModuleFeatures f = features(pad);
  const double unit = P * kNewtonPerKpa * kPitch * kPitch;
  EXPECT_NEAR(f.x_c, kPitch, 1e-9);
  EXPECT_NEAR(f.y_c, 3 * kPitch, 1e-9);
  EXPECT_NEAR(f.mu20, 6 * unit, 1e-9);
  EXPECT_NEAR(f.mu02, 6 * unit, 1e-9);
  EXPECT_NEAR(f.mu11, 2 * unit, 1e-9);
  EXPECT_NEAR(f.eccentricity, 1.0 / 9.0, 1e-9);
  EXPECT_NEAR(f.theta, kPi / 4, 1e-9);

  // Read mirrored (column c as 3 - c) the same blob leans the other way: mu11 = -2P, theta = -pi/4,
  // centroid x = (3 - 1) * pitch.
  const ModuleFeatures m = features(pad, /*mirror=*/true);
  EXPECT_NEAR(m.x_c, 2 * kPitch, 1e-9);
  EXPECT_NEAR(m.mu11, -2 * unit, 1e-9);
  EXPECT_NEAR(m.theta, -kPi / 4, 1e-9);
  EXPECT_NEAR(m.eccentricity, 1.0 / 9.0, 1e-9);
}

TEST(TactileMoments, LineOfCellsAlongXHasEccentricityOneAndThetaZero) {
  Pad pad;
  for (std::size_t c = 0; c < kColumns; ++c) pad.set(6, c, 50.0f);
  const ModuleFeatures f = features(pad);
  EXPECT_NEAR(f.eccentricity, 1.0, 1e-12);
  EXPECT_NEAR(f.theta, 0.0, 1e-12);
  EXPECT_NEAR(f.y_c, 6 * kPitch, 1e-9);
  EXPECT_NEAR(f.mu02, 0.0, 1e-9);
}

TEST(TactileMoments, SymmetricPlusHasNoPrincipalAxisButIsDefined) {
  Pad pad;  // mu20 = mu02, mu11 = 0: atan2(0, 0) = 0
  pad.set(3, 1, 40.0f);
  pad.set(2, 1, 10.0f);
  pad.set(4, 1, 10.0f);
  pad.set(3, 0, 10.0f);
  pad.set(3, 2, 10.0f);
  const ModuleFeatures f = features(pad);
  expect_all_finite(f);
  EXPECT_TRUE(f.shape_valid);
  EXPECT_NEAR(f.eccentricity, 0.0, 1e-12);
  EXPECT_NEAR(f.theta, 0.0, 1e-12);
}

// A sampled rotated elliptical Gaussian: the discrete moments approach the continuous ones
// (sigma_major 1.0 cell, sigma_minor 0.6 cell, major axis 1.2 rad from x so the 4-column pad does
// not cut it), so theta and eccentricity match ((a^2 - b^2) / (a^2 + b^2))^2 = (0.64 / 1.36)^2
// = 0.2215 within the sampling error (0.2166 computed offline).
TEST(TactileMoments, SampledRotatedGaussianMatchesItsAxes) {
  const double theta0 = 1.2, a = 1.0, b = 0.6, xc = 1.5, yc = 3.0;
  Pad pad;
  for (std::size_t r = 0; r < kRows; ++r) {
    for (std::size_t c = 0; c < kColumns; ++c) {
      const double dx = c - xc, dy = r - yc;
      const double u = std::cos(theta0) * dx + std::sin(theta0) * dy;
      const double v = -std::sin(theta0) * dx + std::cos(theta0) * dy;
      pad.set(r, c, static_cast<float>(200.0 * std::exp(-0.5 * (u * u / (a * a) + v * v / (b * b)))));
    }
  }
  const ModuleFeatures f = features(pad);
  EXPECT_NEAR(f.x_c, xc * kPitch, 0.05);
  EXPECT_NEAR(f.y_c, yc * kPitch, 0.05);
  EXPECT_NEAR(f.theta, theta0, 0.01);
  EXPECT_NEAR(f.eccentricity, std::pow(0.64 / 1.36, 2), 0.01);
}

TEST(TactileMoments, CellsBelowTheCellThresholdAndNaNAreIgnored) {
  Pad pad;
  pad.set(0, 0, 0.5f);  // below the 1 kPa default threshold
  pad.set(6, 3, std::nanf(""));
  pad.set(2, 2, 30.0f);
  const ModuleFeatures f = features(pad);
  expect_all_finite(f);
  EXPECT_EQ(f.loaded_cells, 1);
  EXPECT_NEAR(f.x_c, 2 * kPitch, 1e-9);
  EXPECT_NEAR(f.y_c, 2 * kPitch, 1e-9);
}

TEST(TactileMoments, ContactNeedsTheForceThresholdInNewtons) {
  Pad pad;
  pad.set(1, 1, 10.0f);  // 0.1444 N < 0.2 N default
  EXPECT_FALSE(features(pad).contact);
  pad.set(1, 2, 10.0f);  // 0.2888 N
  EXPECT_TRUE(features(pad).contact);
}

TEST(TactileMoments, SaturatedCellsAreCounted) {
  Pad pad;
  pad.set(1, 1, 250.0f);
  pad.sat[1 * kColumns + 1] = true;
  pad.sat[0] = true;
  EXPECT_EQ(features(pad).saturated_cells, 2);
}

TEST(TactileMoments, EquationHelpersAreDefinedWithoutSpread) {
  EXPECT_EQ(eccentricity_from_moments(0, 0, 0), 0.0);
  EXPECT_EQ(theta_from_moments(0, 0, 0), 0.0);
  EXPECT_NEAR(theta_from_moments(1, 1, 0.5), kPi / 4, 1e-12);
  EXPECT_NEAR(theta_from_moments(1, 1, -0.5), -kPi / 4, 1e-12);
  EXPECT_NEAR(theta_from_moments(1, 3, 0), kPi / 2, 1e-12);  // never -pi/2
}

}  // namespace
}  // namespace ajar::tactile
