// Renders the Kinect's view of a world state: true depth [m] (z in the optical frame C, 0 = no
// surface) and RGB from the geoms' colours, 640 x 480 (or downsampled), row-major, row 0 at the top.
//
// Backends: MuJoCo's OpenGL renderer in an offscreen EGL context (EGL_PLATFORM=surfaceless, no
// display, Mesa's llvmpipe without a GPU), or mj_ray per pixel (no OpenGL, slower, flat colours).
// RENDER_AUTO tries EGL and falls back to mj_ray, saying why in note().
// Thread affinity: an EGL context is current on one thread, so construct and render() on the
// same thread (the node's render thread).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "ajar/sim/world.hpp"
#include "config/world.pb.h"

namespace ajar::sim {

class KinectRenderer {
 public:
  enum class Backend { kEgl, kRay };
  /// `downsample` (1, 2, 4): render at 640 / downsample x 480 / downsample, same field of view.
  KinectRenderer(const World& world, ajar::config::Renderer choice, int ray_threads = 2, int downsample = 1);
  ~KinectRenderer();
  Backend backend() const { return backend_; }
  const char* backend_name() const { return backend_ == Backend::kEgl ? "egl" : "mj_ray"; }
  const std::string& note() const { return note_; }
  int width() const;   // of the rendered images [px]
  int height() const;
  /// Renders the state `qpos` (World::qpos()) at width() x height().
  void render(const std::vector<double>& qpos, std::vector<float>& depth_m, std::vector<uint8_t>& rgb);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  Backend backend_ = Backend::kRay;
  std::string note_;
};

}  // namespace ajar::sim
