// Kinect rendering: the EGL renderer and mj_ray agree on depth; depth matches the geometry (the
// floor and the door face); both backends' frame times are printed.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "ajar/sim/kinect_model.hpp"
#include "ajar/sim/kinect_renderer.hpp"
#include "sim_test_util.hpp"

namespace ajar::sim {
namespace {

constexpr int W = KinectIntrinsics::kWidth, H = KinectIntrinsics::kHeight;

double render_ms(KinectRenderer& r, const World& w, std::vector<float>& depth, std::vector<uint8_t>& rgb) {
  r.render(w.qpos(), depth, rgb);  // warm-up (shader compilation, caches)
  const auto t0 = std::chrono::steady_clock::now();
  constexpr int kFrames = 3;
  for (int i = 0; i < kFrames; ++i) r.render(w.qpos(), depth, rgb);
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() / kFrames;
}

// The optical ray of pixel (u, v) hits the plane x = x_door (the closed door face, in W) at
// depth z = (x_door - p_x) / d_x where d is the ray direction for optical z = 1.
double door_face_depth(const World& w, int u, int v) {
  const Pose C = w.camera_pose();
  const KinectIntrinsics K;
  const double c[3] = {(u - K.cx) / K.fx, (v - K.cy) / K.fy, 1.0};
  const double dx = C.R[0] * c[0] + C.R[1] * c[1] + C.R[2] * c[2];
  const double x_door = w.body_pose("fixture_frame").p[0];
  return (x_door - C.p[0]) / dx;
}

TEST(KinectRender, RayBackendSeesTheDoorFaceAtItsDepth) {
  auto w = test::load("default");
  KinectRenderer r(*w, ajar::config::RENDER_RAY, 2);
  std::vector<float> depth;
  std::vector<uint8_t> rgb;
  const double ms = render_ms(r, *w, depth, rgb);
  std::printf("[ figures ] mj_ray 640x480 depth+rgb, 2 threads: %.1f ms per frame\n", ms);
  ASSERT_EQ(depth.size(), static_cast<size_t>(W * H));
  // Upper middle of the image looks at the door leaf or the wall, both in the plane x = x_door.
  for (int u : {200, 320, 440}) {
    const int v = 40;
    EXPECT_NEAR(depth[v * W + u], door_face_depth(*w, u, v), 0.005) << "pixel " << u << "," << v;
  }
  int coloured = 0;
  for (size_t i = 0; i < rgb.size(); i += 3) coloured += (rgb[i] | rgb[i + 1] | rgb[i + 2]) != 0;
  EXPECT_GT(coloured, W * H / 2);
}

TEST(KinectRender, EglAndRayAgreeOnDepth) {
  auto w = test::load("default");
  std::unique_ptr<KinectRenderer> egl;
  try {
    egl = std::make_unique<KinectRenderer>(*w, ajar::config::RENDER_EGL);
  } catch (const std::exception& e) {
    GTEST_SKIP() << "EGL not usable here: " << e.what();
  }
  KinectRenderer ray(*w, ajar::config::RENDER_RAY, 2);
  std::vector<float> d_egl, d_ray;
  std::vector<uint8_t> rgb_egl, rgb_ray;
  const double ms_egl = render_ms(*egl, *w, d_egl, rgb_egl);
  ray.render(w->qpos(), d_ray, rgb_ray);
  std::printf("[ figures ] EGL (%s) 640x480 colour+depth: %.1f ms per frame\n", egl->note().c_str(), ms_egl);
  std::vector<double> diff;
  for (size_t i = 0; i < d_egl.size(); ++i) {
    if (d_egl[i] > 0 && d_ray[i] > 0) diff.push_back(std::abs(d_egl[i] - d_ray[i]));
  }
  ASSERT_GT(diff.size(), d_egl.size() * 9 / 10) << "both see surfaces almost everywhere";
  std::nth_element(diff.begin(), diff.begin() + diff.size() / 2, diff.end());
  EXPECT_LT(diff[diff.size() / 2], 0.002) << "median depth difference [m]";
  std::nth_element(diff.begin(), diff.begin() + diff.size() * 95 / 100, diff.end());
  EXPECT_LT(diff[diff.size() * 95 / 100], 0.01) << "95th percentile [m] (edges differ by a pixel)";
}

TEST(KinectRender, DownsampledRenderSeesTheSameSceneCoarser) {
  auto w = test::load("default");
  KinectRenderer full(*w, ajar::config::RENDER_AUTO);
  KinectRenderer half(*w, ajar::config::RENDER_AUTO, 2, 2);
  ASSERT_EQ(half.width(), W / 2);
  ASSERT_EQ(half.height(), H / 2);
  std::vector<float> d_full, d_half;
  std::vector<uint8_t> rgb_full, rgb_half;
  full.render(w->qpos(), d_full, rgb_full);
  half.render(w->qpos(), d_half, rgb_half);
  ASSERT_EQ(d_half.size(), static_cast<size_t>(W * H / 4));
  ASSERT_EQ(rgb_half.size(), d_half.size() * 3);
  // The coarse pixel (u, v) covers full pixels 2u..2u+1, 2v..2v+1: same depth on smooth surfaces.
  std::vector<double> diff;
  for (int v = 0; v < H / 2; ++v) {
    for (int u = 0; u < W / 2; ++u) {
      const float a = d_half[static_cast<size_t>(v) * (W / 2) + u], b = d_full[static_cast<size_t>(2 * v) * W + 2 * u];
      if (a > 0 && b > 0) diff.push_back(std::abs(a - b));
    }
  }
  ASSERT_GT(diff.size(), d_half.size() * 9 / 10);
  std::nth_element(diff.begin(), diff.begin() + diff.size() / 2, diff.end());
  EXPECT_LT(diff[diff.size() / 2], 0.01) << "median depth difference [m]";
  EXPECT_NEAR(d_half[20 * (W / 2) + 160], door_face_depth(*w, 320, 40), 0.02) << "the door face";
  EXPECT_THROW(KinectRenderer(*w, ajar::config::RENDER_RAY, 2, 3), std::invalid_argument);
}

TEST(KinectRender, FrameThroughTheNoiseModelIsValidOnTheDoor) {
  auto w = test::load("default");
  KinectRenderer r(*w, ajar::config::RENDER_AUTO);
  std::printf("[ figures ] auto backend: %s (%s)\n", r.backend_name(), r.note().c_str());
  std::vector<float> depth;
  std::vector<uint8_t> rgb;
  r.render(w->qpos(), depth, rgb);
  std::vector<uint16_t> mm;
  KinectNoiseModel().apply(depth, mm, 7);
  const double z = door_face_depth(*w, 320, 40);
  EXPECT_NEAR(mm[40 * W + 320] / 1000.0, z, 5 * KinectNoiseModel::sigma_z(z) + 0.02);
}

}  // namespace
}  // namespace ajar::sim
