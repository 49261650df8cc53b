#include "talker_node.hpp"

#include <spdlog/spdlog.h>

namespace ajar::demo {

TalkerNode::TalkerNode(runtime::NodeContext& ctx) : runtime::Node(ctx) {
  const auto& p = ctx.component().demo();
  const double rate = p.rate_hz() > 0 ? p.rate_hz() : 10.0;
  count_ = p.count();
  writer_ = ctx.make_writer<geometry_msgs::msg::WrenchStampedPubSubType>("demo/wrench", "sensor");
  ctx.add_periodic("talk", runtime::from_seconds(1.0 / rate), [this](runtime::Time now, runtime::Duration) {
    if (count_ != 0 && sent_ >= count_) return;
    // Publish only once matched, so a fixed count is not lost to discovery.
    if (writer_->matched() == 0) return;
    geometry_msgs::msg::WrenchStamped m;
    m.header().stamp(runtime::to_msg(now));
    m.header().frame_id("demo");
    m.wrench().force().x(static_cast<double>(sent_));
    writer_->publish(m);
    ++sent_;
    if (count_ != 0 && sent_ == count_) ctx_.log().info("sent {} samples", sent_);
  });
}

}  // namespace ajar::demo
