// Planar scan from the depth image: a wall at a known distance gives hand-computed ranges;
// invalid depth gives out-of-range (+Inf) beams, never 0 m.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ajar/camera/planar_scan.hpp"

namespace ajar::camera {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A level camera at 0.9 m looking along +x of W: optical x = -y_W, y = -z_W, z = +x_W.
Eigen::Isometry3d level_camera(double height) {
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  X_WC.linear().col(0) = Eigen::Vector3d(0, -1, 0);
  X_WC.linear().col(1) = Eigen::Vector3d(0, 0, -1);
  X_WC.linear().col(2) = Eigen::Vector3d(1, 0, 0);
  X_WC.translation() = Eigen::Vector3d(0, 0, height);
  return X_WC;
}

// Depth [mm] of the vertical wall x_W = wall_x seen from X_WC, by ray casting each pixel.
std::vector<std::uint16_t> render_wall(const Intrinsics& k, const Eigen::Isometry3d& X_WC, double wall_x) {
  std::vector<std::uint16_t> depth(static_cast<std::size_t>(k.width) * k.height, kDepthInvalidMm);
  for (int v = 0; v < k.height; ++v) {
    for (int u = 0; u < k.width; ++u) {
      const Eigen::Vector3d r_W = X_WC.linear() * pixel_ray(k, u, v);
      if (r_W.x() <= 0) continue;
      const double z = (wall_x - X_WC.translation().x()) / r_W.x();  // depth: ray has z_C = 1
      depth[static_cast<std::size_t>(v) * k.width + u] = static_cast<std::uint16_t>(std::lround(z * 1000));
    }
  }
  return depth;
}

float beam_bearing(const PlanarScan& s, int i) { return s.angle_min + i * s.angle_increment; }

TEST(PlanarScan, LevelCameraFacingAWallTwoMetresAway) {
  const Intrinsics k;
  std::vector<std::uint16_t> depth(640 * 480, 2000);  // fronto-parallel wall: depth 2 m everywhere
  PlanarScanExtractor extractor(k, PlanarScanConfig{});  // 0.9 m, band +-1 cm, 320 beams
  const PlanarScan scan = extractor.extract({depth.data(), nullptr, 640, 480}, level_camera(0.9));

  // Frame S: right under the camera (here: at it), heading +x.
  EXPECT_NEAR(scan.X_WS.translation().z(), 0.9, 1e-12);
  EXPECT_TRUE(scan.X_WS.linear().isApprox(Eigen::Matrix3d::Identity(), 1e-12));
  // View extent: +-atan(319.5 / 594.2) = +-0.493349 rad; 320 beams.
  EXPECT_NEAR(scan.angle_min, -0.493349f, 1e-5);
  EXPECT_NEAR(scan.angle_max, 0.493349f, 1e-5);
  EXPECT_NEAR(scan.angle_increment, 2 * 0.493349f / 319, 1e-7);
  ASSERT_EQ(scan.ranges.size(), 320u);
  // Rows within the +-1 cm slab: |v - 239.5| * 2 / 594.2 <= 0.01 -> v = 237 .. 242, 6 rows.
  EXPECT_EQ(scan.points_in_band, 6u * 640u);
  // Every beam sees the wall at 2 / cos(bearing); a beam spans half an increment either side,
  // which moves the range by at most 1.9 mm at the edge of the view.
  for (int i = 0; i < 320; ++i) {
    EXPECT_NEAR(scan.ranges[i], 2.0 / std::cos(beam_bearing(scan, i)), 2.5e-3) << "beam " << i;
  }
  EXPECT_FLOAT_EQ(scan.range_min, 0.4f);
  EXPECT_FLOAT_EQ(scan.range_max, 4.0f);
}

TEST(PlanarScan, RobotCameraTiltedDownSeesAWallAtTheScanHeight) {
  // The robot model's Kinect: 1.45 m up, 5 cm ahead of the base, 30 deg down. Wall at x_W = 1.5 m.
  const Intrinsics k;
  const Eigen::Isometry3d X_WC = pose_from_xyz_rpy({0.05, 0.0, 1.45}, {-2.0944, 0.0, -1.5708});
  const std::vector<std::uint16_t> depth = render_wall(k, X_WC, 1.5);
  PlanarScanExtractor extractor(k, PlanarScanConfig{});
  const PlanarScan scan = extractor.extract({depth.data(), nullptr, 640, 480}, X_WC);

  // S is at (0.05, 0, 0.9), heading +x: the wall is 1.45 m ahead, at 1.45 / cos(bearing).
  EXPECT_NEAR((scan.X_WS.translation() - Eigen::Vector3d(0.05, 0, 0.9)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(std::atan2(scan.X_WS.linear()(1, 0), scan.X_WS.linear()(0, 0)), 0.0, 1e-4);
  int returns = 0;
  for (int i = 0; i < 320; ++i) {
    if (std::isinf(scan.ranges[i])) continue;
    ++returns;
    EXPECT_NEAR(scan.ranges[i], 1.45 / std::cos(beam_bearing(scan, i)), 3e-3) << "beam " << i;
  }
  // View extent from the bottom corners (ray (-+0.5377, 0.4031, 1)): forward 0.866 - 0.5 * 0.4031
  // = 0.6645, bearing +-atan(0.5377 / 0.6645) = +-0.680 rad. The slab at 0.9 m is seen on row
  // 239.5 - 594.2 tan(30 deg - atan(0.55 / 1.45)) = 143, whose edge bearing is
  // atan(0.5377 / (0.866 + 0.5 * 0.1624)) = 0.516 rad: 320 * 0.516 / 0.680 = 243 beams return.
  EXPECT_NEAR(scan.angle_max, 0.680, 2e-3);
  EXPECT_NEAR(returns, 243, 3);
  EXPECT_FALSE(std::isinf(scan.ranges[160]));
  EXPECT_GT(scan.points_in_band, 0u);
}

TEST(PlanarScan, InvalidDepthGivesOutOfRangeNeverZero) {
  const Intrinsics k;
  PlanarScanExtractor extractor(k, PlanarScanConfig{});
  std::vector<std::uint16_t> depth(640 * 480, kDepthInvalidMm);
  PlanarScan scan = extractor.extract({depth.data(), nullptr, 640, 480}, level_camera(0.9));
  EXPECT_EQ(scan.points_in_band, 0u);
  for (float r : scan.ranges) EXPECT_TRUE(std::isinf(r) && r > 0) << r;

  // Beyond the depth limit (5 m > 4 m): out of range too.
  std::fill(depth.begin(), depth.end(), 5000);
  scan = extractor.extract({depth.data(), nullptr, 640, 480}, level_camera(0.9));
  for (float r : scan.ranges) EXPECT_TRUE(std::isinf(r)) << r;

}

TEST(PlanarScan, RangesBelowTheMinimumAreOutOfRange) {
  const Intrinsics k;
  // A wall 0.45 m ahead: in range with a 0.42 m minimum, out of range with 0.46 m.
  std::vector<std::uint16_t> depth(640 * 480, 450);
  PlanarScanConfig config;
  config.limits = {0.42, 4.0};
  PlanarScanExtractor tight(k, config);
  PlanarScan scan = tight.extract({depth.data(), nullptr, 640, 480}, level_camera(0.9));
  EXPECT_FALSE(std::isinf(scan.ranges[160]));
  EXPECT_NEAR(scan.ranges[160], 0.45, 1e-3);
  config.limits = {0.46, 4.0};
  PlanarScanExtractor tighter(k, config);
  scan = tighter.extract({depth.data(), nullptr, 640, 480}, level_camera(0.9));
  for (float r : scan.ranges) EXPECT_TRUE(std::isinf(r)) << r;
}

TEST(PlanarScan, MedianIgnoresAThinObjectNearestSeesIt) {
  // Rows 237, 238 (2 of the 6 slab rows) at 1.9 m, the others at 2 m: an object 10 cm proud.
  const Intrinsics k;
  std::vector<std::uint16_t> depth(640 * 480, 2000);
  for (int v = 237; v <= 238; ++v) std::fill_n(depth.begin() + v * 640, 640, 1900);
  PlanarScanConfig config;
  PlanarScanExtractor median(k, config);
  config.reduction = PlanarScanConfig::Reduction::kNearest;
  PlanarScanExtractor nearest(k, config);
  const auto X_WC = level_camera(0.9);
  const PlanarScan m = median.extract({depth.data(), nullptr, 640, 480}, X_WC);
  const PlanarScan n = nearest.extract({depth.data(), nullptr, 640, 480}, X_WC);
  EXPECT_NEAR(m.ranges[160], 2.0, 3e-3);
  EXPECT_NEAR(n.ranges[160], 1.9, 3e-3);
}

TEST(PlanarScan, ExplicitAnglesAndBeams) {
  const Intrinsics k;
  PlanarScanConfig config;
  config.angle_min = -0.2;
  config.angle_max = 0.2;
  config.beams = 5;
  PlanarScanExtractor extractor(k, config);
  std::vector<std::uint16_t> depth(640 * 480, 2000);
  const PlanarScan scan = extractor.extract({depth.data(), nullptr, 640, 480}, level_camera(0.9));
  ASSERT_EQ(scan.ranges.size(), 5u);
  EXPECT_FLOAT_EQ(scan.angle_increment, 0.1f);
  // Beam 2 at bearing 0 holds the pixels within +-0.05 rad: 2 .. 2 / cos(0.05) = 2.0025 m.
  EXPECT_NEAR(scan.ranges[2], 2.0, 3e-3);
  EXPECT_NEAR(scan.ranges[0], 2.0 / std::cos(0.2), 3e-3);
}

TEST(PlanarScan, StraightDownCameraHeadsAlongTheImageUp) {
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  X_WC.linear().col(0) = Eigen::Vector3d(0, -1, 0);
  X_WC.linear().col(1) = Eigen::Vector3d(-1, 0, 0);
  X_WC.linear().col(2) = Eigen::Vector3d(0, 0, -1);
  X_WC.translation() = Eigen::Vector3d(1, 2, 2);
  const Eigen::Isometry3d X_WS = scan_frame_pose(X_WC, 0.5);
  EXPECT_TRUE(X_WS.linear().isApprox(Eigen::Matrix3d::Identity(), 1e-12));
  EXPECT_TRUE(X_WS.translation().isApprox(Eigen::Vector3d(1, 2, 0.5), 1e-12));
  // The view extent wraps: every corner ray points down, none ahead: full circle.
  PlanarScanExtractor extractor(Intrinsics{}, PlanarScanConfig{});
  std::vector<std::uint16_t> depth(640 * 480, kDepthInvalidMm);
  const PlanarScan scan = extractor.extract({depth.data(), nullptr, 640, 480}, X_WC);
  EXPECT_NEAR(scan.angle_min, -kPi, 1e-6);
  EXPECT_NEAR(scan.angle_max + scan.angle_increment, kPi, 1e-5);
}

TEST(PlanarScan, BadConfigurationIsReported) {
  PlanarScanConfig config;
  config.band = 0.0;
  try {
    PlanarScanExtractor extractor(Intrinsics{}, config);
    FAIL() << "zero band accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("band"), std::string::npos) << e.what();
  }
  config = PlanarScanConfig{};
  config.angle_min = 0.3;
  config.angle_max = -0.3;
  EXPECT_THROW(PlanarScanExtractor(Intrinsics{}, config), std::invalid_argument);
  config = PlanarScanConfig{};
  config.beams = 1;
  EXPECT_THROW(PlanarScanExtractor(Intrinsics{}, config), std::invalid_argument);
}

}  // namespace
}  // namespace ajar::camera
