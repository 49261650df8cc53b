#include "bridge_node.hpp"

#include <spdlog/spdlog.h>

#include "ajar/bridge/options.hpp"
#include "ajar/runtime/config.hpp"

namespace ajar::bridge {

BridgeNode::BridgeNode(runtime::NodeContext& ctx) : Node(ctx) {
  const config::Component& c = ctx.component();
  if (ctx.deployment().clock() == config::CLOCK_SIM && !c.outside_lockstep()) {
    throw runtime::ConfigError(ctx.deployment_path() + ": component '" + c.name() +
                               "' (bridge) needs `outside_lockstep: true` in a CLOCK_SIM deployment: the "
                               "lockstep world must not wait for a window for people");
  }
  BridgeOptions o;
  o.domain_id = ctx.participant().domain_id();
  o.qos_file = ctx.participant().qos_file();
  o.network = ctx.participant().network();
  o.name = c.name();
  apply_parameters(c.bridge(), o);
  auto logger = ctx.logger();
  o.log = [logger](const std::string& line) { logger->info("{}", line); };
  try {
    bridge_ = std::make_unique<Bridge>(std::move(o));
  } catch (const std::invalid_argument& e) {
    throw runtime::ConfigError(ctx.deployment_path() + ": component '" + c.name() + "': " + e.what());
  }
}

BridgeNode::~BridgeNode() { on_deactivate(); }

void BridgeNode::on_activate() {
  if (thread_.joinable()) return;
  stop_ = false;
  thread_ = std::thread([this] {
    try {
      bridge_->run(stop_);
    } catch (const std::exception& e) {
      ctx_.log().error("bridge failed: {}", e.what());
      ctx_.request_exit(1);
    }
  });
}

void BridgeNode::on_deactivate() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
  if (bridge_ && !stats_logged_) {
    stats_logged_ = true;
    const BridgeStats s = bridge_->stats();
    ctx_.log().info("bridge stopped: {} frames forwarded, {} dropped, {} client samples published, {} refused, {} bad inputs",
                    s.forwarded, s.dropped, s.published, s.refused, s.bad_input);
  }
}

}  // namespace ajar::bridge
