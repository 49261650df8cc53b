#include "ajar/eval/perception_frame.hpp"

#include <stdexcept>

#include "ajar/sim/kinect_model.hpp"
#include "ajar/sim/kinect_renderer.hpp"
#include "ajar/sim/world.hpp"

namespace ajar::eval {

WorldCamera::WorldCamera(const ajar::sim::World& world, int downsample) : world_(world), downsample_(downsample) {
  if (downsample != 1 && downsample != 2 && downsample != 4) {
    throw std::runtime_error("--kinect-downsample " + std::to_string(downsample) + ": use 1 (640 x 480), 2 or 4");
  }
  auto choice = world.config().kinect().renderer();
  if (choice == ajar::config::RENDER_OFF) choice = ajar::config::RENDER_AUTO;  // the campaign needs a frame
  renderer_ = std::make_unique<ajar::sim::KinectRenderer>(world, choice, 2, downsample);
}

WorldCamera::~WorldCamera() = default;

std::string WorldCamera::backend() const { return renderer_->backend_name(); }

ajar::perception::Frame WorldCamera::render(uint64_t noise_seed) {
  using ajar::sim::KinectIntrinsics;
  std::vector<float> depth_m;
  std::vector<uint16_t> depth_mm;
  std::vector<uint8_t> rgb;
  renderer_->render(world_.qpos(), depth_m, rgb);
  ajar::sim::KinectNoiseModel model;
  model.noise = !world_.config().noise().kinect_noise_off();
  model.apply(depth_m, depth_mm, noise_seed, renderer_->width(), renderer_->height());

  ajar::perception::Frame f;
  f.width = KinectIntrinsics::kWidth;
  f.height = KinectIntrinsics::kHeight;
  const KinectIntrinsics K;
  f.K.fx = K.fx;
  f.K.fy = K.fy;
  f.K.cx = K.cx;
  f.K.cy = K.cy;
  const int factor = KinectIntrinsics::kWidth / renderer_->width();
  if (factor == 1) {
    f.depth_mm = std::move(depth_mm);
    f.rgb = std::move(rgb);
  } else {  // what the sim node publishes for a downsampled render (kinect_publisher.cpp)
    ajar::sim::upsample(depth_mm, renderer_->width(), renderer_->height(), 1, factor, f.depth_mm);
    ajar::sim::upsample(rgb, renderer_->width(), renderer_->height(), 3, factor, f.rgb);
  }
  const ajar::sim::Pose X_WC = world_.camera_pose();
  Eigen::Matrix3d R;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) R(r, c) = X_WC.R[3 * r + c];
  f.X_WC = Eigen::Isometry3d::Identity();
  f.X_WC.linear() = R;
  f.X_WC.translation() = Eigen::Vector3d(X_WC.p[0], X_WC.p[1], X_WC.p[2]);
  return f;
}

}  // namespace ajar::eval
