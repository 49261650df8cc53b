#include "device/KinectFramePubSubTypes.h"
#include "kinect_source.hpp"

namespace ajar::camera {

namespace {
class BusSource final : public KinectSource {
 public:
  BusSource(runtime::NodeContext& ctx, FrameCallback cb)
      : reader_(ctx.make_reader<device::msg::KinectFramePubSubType>("hw/kinect/frame", "camera_frame",
                                                                   std::move(cb))) {}
  // Deliveries are gated by the node's lifecycle in the runtime: nothing to start or stop.

 private:
  std::shared_ptr<runtime::Reader<device::msg::KinectFramePubSubType>> reader_;
};
}  // namespace

std::unique_ptr<KinectSource> make_bus_source(runtime::NodeContext& ctx, KinectSource::FrameCallback cb) {
  return std::make_unique<BusSource>(ctx, std::move(cb));
}

}  // namespace ajar::camera
