#include "listener_node.hpp"

#include <spdlog/spdlog.h>

namespace ajar::demo {

ListenerNode::ListenerNode(runtime::NodeContext& ctx) : runtime::Node(ctx) {
  count_ = ctx.component().demo().count();
  reader_ = ctx.make_reader<geometry_msgs::msg::WrenchStampedPubSubType>(
      "demo/wrench", "sensor", [this](const geometry_msgs::msg::WrenchStamped& m) {
        const uint32_t n = received_.fetch_add(1) + 1;
        ctx_.log().info("received #{} force.x={}", n, m.wrench().force().x());
        if (count_ != 0 && n == count_) {
          ctx_.log().info("received all {} samples", n);
          ctx_.request_exit(0);
        }
      });
  ctx.add_periodic("watch_qos", std::chrono::milliseconds(100), [this](runtime::Time, runtime::Duration) {
    if (reader_->incompatible_qos_count() > 0 && !ctx_.exit_requested()) {
      ctx_.log().error("giving up: the writer on '{}' offers incompatible QoS", reader_->topic());
      ctx_.request_exit(1);
    }
  });
}

}  // namespace ajar::demo
