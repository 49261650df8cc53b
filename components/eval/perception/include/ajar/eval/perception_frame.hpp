// The Kinect frame the robot sees in an emulated world, made without DDS: the world's renderer
// (hw_emulators/sim, EGL or mj_ray), the Kinect v1 depth model, and the upsampling the sim node
// applies to a downsampled render, so perception gets what `camera/frame` would carry.
// Depth in mm (0 = invalid), 640 x 480, row-major, row 0 at the top; X_WC is the Kinect's optical
// frame C (x right, y down, z forward) in W (the robot base at start).
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "ajar/perception/frame.hpp"

namespace ajar::sim { class World; class KinectRenderer; }

namespace ajar::eval {

/// Renders frames of one world's current state. Thread affinity: as KinectRenderer (an EGL
/// context is current on the thread that made it): construct and render on one thread.
class WorldCamera {
 public:
  /// `downsample` 1, 2 or 4 (render at 640 / downsample, then spread as the sim node does).
  /// Throws std::runtime_error when no renderer can be made (says which and why).
  WorldCamera(const ajar::sim::World& world, int downsample);
  ~WorldCamera();
  /// The frame of the world's current state; `noise_seed` keys the depth noise (the same seed,
  /// the same frame).
  ajar::perception::Frame render(uint64_t noise_seed);
  std::string backend() const;  // "egl" or "mj_ray"

 private:
  const ajar::sim::World& world_;
  int downsample_;
  std::unique_ptr<ajar::sim::KinectRenderer> renderer_;
};

}  // namespace ajar::eval
