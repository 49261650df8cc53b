// The synthetic Kinect v1 generator: noise sigma_z = 1.2 mm + 1.9 mm (z - 0.4)^2, 11-bit
// quantisation, invalid pixels, and the ground truth of door scenes.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>

#include "ajar/perception/synthetic_scene.hpp"

namespace ajar::perception::synthetic {
namespace {

TEST(KinectModel, NoiseAndQuantisation) {
  KinectNoise n;
  std::mt19937 rng(3);
  std::normal_distribution<double> g;
  for (double z : {1.0, 2.0, 3.0}) {
    double sum = 0, sum2 = 0;
    std::set<int> levels;
    const int N = 20000;
    for (int i = 0; i < N; ++i) {
      const int mm = kinect_depth_mm(z, g(rng), n);
      levels.insert(mm);
      sum += mm * 1e-3;
      sum2 += mm * 1e-3 * mm * 1e-3;
    }
    const double mean = sum / N, sd = std::sqrt(sum2 / N - mean * mean);
    const double sigma = 0.0012 + 0.0019 * (z - 0.4) * (z - 0.4);
    const double step = 0.00307 * z * z;  // one disparity count
    EXPECT_NEAR(mean, z, 0.2 * step + 0.001) << z;
    // Gaussian noise plus uniform quantisation error (step^2 / 12).
    EXPECT_NEAR(sd, std::sqrt(sigma * sigma + step * step / 12), 0.25 * sd) << z;
    // Only a few distinct depths: quantised to about one step.
    for (auto it = std::next(levels.begin()); it != levels.end(); ++it)
      EXPECT_GT(*it - *std::prev(it), 0.8 * step * 1000 - 1.5) << "levels closer than a disparity step at " << z;
  }
  EXPECT_EQ(kinect_depth_mm(0.3, 0.0, n), 0);  // nearer than the minimum range: invalid
  EXPECT_EQ(kinect_depth_mm(4.5, 0.0, n), 0);
}

TEST(DoorScene, RendersDoorWithInvalidPixelsAndTruth) {
  DoorSceneSpec s;
  s.handle = "knob_sphere_55";
  const DoorScene scene = make_door_scene(s);
  EXPECT_EQ(scene.truth.type, "knob");
  EXPECT_NEAR(scene.truth.normal_W.x(), -1.0, 1e-12);
  EXPECT_NEAR(scene.truth.p_WH.z(), 1.0, 1e-12);
  EXPECT_NEAR(scene.truth.p_WH.x(), 1.5 - 0.065, 1e-12);  // 6.5 cm in front of the door
  const Frame f = render(scene.scene, Intrinsics{}, camera_pose({0, 0, 1.3}, 0, 0.2), 640, 480, KinectNoise{});
  int invalid = 0;
  for (auto d : f.depth_mm) invalid += d == 0;
  EXPECT_GT(invalid, 300);      // dropout and shadows
  EXPECT_LT(invalid, 640 * 48);  // but far from most
  // The centre pixel sees the door at about 1.5 m / cos(pitch).
  const auto c = f.view().project(Eigen::Vector3d(1.5, 0.0, 1.3 - 1.5 * std::tan(0.2)));
  ASSERT_TRUE(c);
  const int d = f.depth_mm[static_cast<std::size_t>(c->y()) * 640 + static_cast<std::size_t>(c->x())];
  EXPECT_NEAR(d * 1e-3, c->z(), 0.03);
  EXPECT_EQ(handle_catalogue().size(), 21u);
  EXPECT_THROW(handle_model("no_such_handle"), std::invalid_argument);
}

}  // namespace
}  // namespace ajar::perception::synthetic
