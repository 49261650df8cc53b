// Demo listener: counts geometry_msgs/WrenchStamped samples on `demo/wrench` (QoS profile
// "sensor" unless the deployment binds another); exits 0 after DemoParameters.count samples in
// order, and exits with a failure when the QoS of the writer it found is incompatible.
#pragma once

#include <atomic>

#include "ajar/runtime/node.hpp"
#include "geometry_msgs/WrenchStampedPubSubTypes.h"

namespace ajar::demo {

class ListenerNode final : public runtime::Node {
 public:
  explicit ListenerNode(runtime::NodeContext& ctx);

 private:
  std::shared_ptr<runtime::Reader<geometry_msgs::msg::WrenchStampedPubSubType>> reader_;
  std::atomic<uint32_t> received_{0};
  uint32_t count_ = 0;
};

}  // namespace ajar::demo
