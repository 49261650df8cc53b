// Demo talker: the smallest component. Publishes geometry_msgs/WrenchStamped on `demo/wrench`
// (QoS profile "sensor" unless the deployment binds another) at DemoParameters.rate_hz (default
// 10 Hz) with force.x = sample index, until `count` samples (0 = forever) have gone out.
#pragma once

#include "ajar/runtime/node.hpp"
#include "geometry_msgs/WrenchStampedPubSubTypes.h"

namespace ajar::demo {

class TalkerNode final : public runtime::Node {
 public:
  explicit TalkerNode(runtime::NodeContext& ctx);

 private:
  std::shared_ptr<runtime::Writer<geometry_msgs::msg::WrenchStampedPubSubType>> writer_;
  uint32_t sent_ = 0;
  uint32_t count_ = 0;
};

}  // namespace ajar::demo
