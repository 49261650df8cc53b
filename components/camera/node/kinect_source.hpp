#pragma once
// Where the camera's device frames come from, chosen by the deployment's Component.source:
//   SOURCE_BUS, SOURCE_REPLAY  device::msg::KinectFrame on `hw/kinect/frame` (QoS "camera_frame":
//                              data sharing, read in place), from the emulated world, a trace
//                              player or a bridge
//   SOURCE_HARDWARE            a Kinect v1 through libfreenect (depth registered to RGB, in mm)
// Both hand each frame to the same callback, on their own thread (a DDS listener or the USB event
// loop); the frame is only valid during the call.
#include <functional>
#include <memory>

#include "ajar/runtime/node.hpp"
#include "device/KinectFrame.h"

namespace ajar::camera {

class KinectSource {
 public:
  using FrameCallback = std::function<void(const device::msg::KinectFrame&)>;
  virtual ~KinectSource() = default;
  virtual void start() {}  // on activation
  virtual void stop() {}   // on deactivation; no callback runs after it returns
};

std::unique_ptr<KinectSource> make_bus_source(runtime::NodeContext& ctx, KinectSource::FrameCallback cb);

// Throws std::runtime_error "no Kinect found (freenect_num_devices = 0): connect one or use
// source: bus" when no device is attached (the component then exits non-zero).
std::unique_ptr<KinectSource> make_freenect_source(runtime::NodeContext& ctx, KinectSource::FrameCallback cb);

}  // namespace ajar::camera
