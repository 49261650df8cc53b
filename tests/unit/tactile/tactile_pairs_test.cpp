// Seed 000 eq. 10-11 (phi, rho from opposing pad centroids and the finger distance h), the force
// difference of VII-C and the finger totals of seed 002 Procedure 1, through TactileProcessor.
#include <gtest/gtest.h>

#include <cmath>

#include "ajar/tactile/features.hpp"

namespace ajar::tactile {
namespace {

constexpr double kGain = 250.0 / 4095.0;
constexpr double kNewtonPerKpa = 3.8 * 3.8 * 1e-3;

// Counts as the emulated world writes them for a pressure in kPa.
std::uint16_t counts_for(double kpa) { return static_cast<std::uint16_t>(std::lround(kpa / kGain)); }

TEST(TactilePairs, KnownPadOffsetsGivePhiAndRho) {
  ModuleFeatures a, b;
  a.contact = b.contact = true;
  a.x_c = 7.6;  a.y_c = 11.4;
  b.x_c = 3.8;  b.y_c = 15.2;
  a.m00 = 5.0;  b.m00 = 3.5;
  const PairFeatures p = compute_pair_features(a, b, 50.0);  // h = 50 mm
  EXPECT_TRUE(p.valid);
  EXPECT_NEAR(p.phi, std::atan(3.8 / 50.0), 1e-12);
  EXPECT_NEAR(p.rho, std::atan(-3.8 / 50.0), 1e-12);
  EXPECT_NEAR(p.force_difference, 1.5, 1e-12);
}

TEST(TactilePairs, AlignedPadsGiveZeroAngles) {
  ModuleFeatures a, b;
  a.contact = b.contact = true;
  a.x_c = b.x_c = 5.7;
  a.y_c = b.y_c = 11.4;
  const PairFeatures p = compute_pair_features(a, b, 30.0);
  EXPECT_TRUE(p.valid);
  EXPECT_EQ(p.phi, 0.0);
  EXPECT_EQ(p.rho, 0.0);
}

TEST(TactilePairs, UnknownFingerDistanceOrMissingContactIsInvalidAndZero) {
  ModuleFeatures a, b;
  a.contact = b.contact = true;
  a.x_c = 10.0;
  a.m00 = 2.0;
  for (double h : {0.0, -1.0, std::nan("")}) {
    const PairFeatures p = compute_pair_features(a, b, h);
    EXPECT_FALSE(p.valid) << h;
    EXPECT_EQ(p.phi, 0.0);
    EXPECT_EQ(p.rho, 0.0);
    EXPECT_NEAR(p.force_difference, 2.0, 1e-12);  // defined regardless
  }
  b.contact = false;
  EXPECT_FALSE(compute_pair_features(a, b, 40.0).valid);
}

// Finger A upper pressed at (row 2, column 2), finger B upper at (row 1, column 1), 100 kPa each;
// lower pads: A at (5, 0) 50 kPa, B empty. h = 0.04 m = 40 mm.
TEST(TactilePairs, ProcessorFromCountsGivesPairsAndTotals) {
  TactileProcessor proc{TactileConfig{}};
  std::array<std::uint16_t, kCells> counts{};
  counts[cell_index(kFingerAUpper, 2, 2)] = counts_for(100.0);
  counts[cell_index(kFingerBUpper, 1, 1)] = counts_for(100.0);
  counts[cell_index(kFingerALower, 5, 0)] = counts_for(50.0);
  CalibratedFrame frame;
  Features f;
  proc.process(counts, 0.04, frame, f);

  const double tol_n = kGain * kNewtonPerKpa;  // one count
  EXPECT_NEAR(f.modules[kFingerAUpper].m00, 100.0 * kNewtonPerKpa, tol_n);
  EXPECT_NEAR(f.modules[kFingerAUpper].x_c, 7.6, 1e-9);
  EXPECT_NEAR(f.modules[kFingerBUpper].y_c, 3.8, 1e-9);
  EXPECT_TRUE(f.pairs[0].valid);
  EXPECT_NEAR(f.pairs[0].phi, std::atan(3.8 / 40.0), 1e-9);
  EXPECT_NEAR(f.pairs[0].rho, std::atan(3.8 / 40.0), 1e-9);
  EXPECT_NEAR(f.pairs[0].force_difference, 0.0, tol_n);
  EXPECT_FALSE(f.pairs[1].valid);  // B lower has no contact
  EXPECT_NEAR(f.pairs[1].force_difference, 50.0 * kNewtonPerKpa, tol_n);
  EXPECT_NEAR(f.total_force_a, 150.0 * kNewtonPerKpa, 2 * tol_n);
  EXPECT_NEAR(f.total_force_b, 100.0 * kNewtonPerKpa, tol_n);
  EXPECT_DOUBLE_EQ(f.finger_distance_m, 0.04);
  EXPECT_NEAR(frame.pressure_kpa[cell_index(kFingerALower, 5, 0)], 50.0, kGain);
}

TEST(TactilePairs, MirroredFingerBColumnsAreFlippedBeforeThePair) {
  TactileConfig config;
  config.finger_b_columns_mirrored = true;
  TactileProcessor proc{config};
  std::array<std::uint16_t, kCells> counts{};
  // Same physical spot on both pads: A reports column 3, mirrored B reports column 0.
  counts[cell_index(kFingerAUpper, 4, 3)] = counts_for(80.0);
  counts[cell_index(kFingerBUpper, 4, 0)] = counts_for(80.0);
  CalibratedFrame frame;
  Features f;
  proc.process(counts, 0.03, frame, f);
  EXPECT_NEAR(f.modules[kFingerBUpper].x_c, 3 * 3.8, 1e-9);
  EXPECT_TRUE(f.pairs[0].valid);
  EXPECT_NEAR(f.pairs[0].phi, 0.0, 1e-12);
}

TEST(TactilePairs, NoGripperWidthYetLeavesPairsInvalid) {
  TactileProcessor proc{TactileConfig{}};
  std::array<std::uint16_t, kCells> counts;
  counts.fill(counts_for(20.0));
  CalibratedFrame frame;
  Features f;
  proc.process(counts, std::nan(""), frame, f);
  EXPECT_EQ(f.finger_distance_m, 0.0);
  EXPECT_FALSE(f.pairs[0].valid);
  EXPECT_FALSE(f.pairs[1].valid);
  EXPECT_TRUE(f.modules[0].contact);
}

}  // namespace
}  // namespace ajar::tactile
