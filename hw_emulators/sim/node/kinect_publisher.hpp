// Kinect frames of the sim node on `hw/kinect/frame` (device::msg::KinectFrame, depth in mm,
// 0 = invalid; QoS "camera_frame": data sharing, loaned samples, no copy of the 1.2 MB frame).
// With the world's kinect.downsample > 1 the frame is rendered and modelled coarser and each
// value spread over downsample x downsample pixels of the 640 x 480 frame.
//
// Rendering runs on a thread of its own (which owns the EGL context). Lockstep: the physics
// thread exposes a frame at step k and publishes it, after waiting for the render if need be, at
// step k + one frame period: a fixed sim-time latency, so runs repeat exactly. Real time: the
// newest exposure replaces one not yet rendered, and frames go out as soon as they are ready.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "ajar/runtime/node.hpp"
#include "ajar/sim/world.hpp"
#include "device/KinectFramePubSubTypes.h"

namespace ajar::sim {

class KinectPublisher {
 public:
  KinectPublisher(ajar::runtime::NodeContext& ctx, const World& world, bool lockstep, uint64_t seed);
  ~KinectPublisher();
  /// Physics thread: the state to render, exposed at `stamp`.
  void expose(std::vector<double> qpos, ajar::runtime::Time stamp);
  /// Lockstep: waits for the last exposure's render and publishes it. No-op when none.
  void publish_pending();
  const std::string& backend() const { return backend_; }

 private:
  struct Job {
    std::vector<double> qpos;
    ajar::runtime::Time stamp;
    uint32_t sequence = 0;
  };
  void render_loop(const World& world);
  void publish(const Job& job);

  ajar::runtime::NodeContext& ctx_;
  bool lockstep_;
  uint64_t seed_;
  bool noise_;
  std::shared_ptr<ajar::runtime::Writer<device::msg::KinectFramePubSubType>> writer_;
  std::unique_ptr<device::msg::KinectFrame> fallback_;  // when the QoS gives no loans

  std::mutex mutex_;
  std::condition_variable cv_;
  std::optional<Job> todo_;       // waiting for the renderer
  std::optional<Job> rendering_;  // being rendered
  bool done_ = false;             // lockstep: rendered, waiting for publish_pending()
  bool stop_ = false;
  bool ready_ = false;            // the render thread is up (or failed)
  std::string backend_;
  uint32_t sequence_ = 0;
  std::vector<uint16_t> depth_mm_;
  std::vector<uint8_t> rgb_;
  std::thread thread_;
};

}  // namespace ajar::sim
