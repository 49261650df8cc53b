// The `bridge` component: `ajar bridge` as a deployment component (parameters:
// idl/config/bridge.proto). It serves the deployment's domain over the Foxglove WebSocket
// protocol on a participant of its own (raw CDR types cannot share a participant with the
// compiled ones), with the deployment's QoS file and this host's transports. In a CLOCK_SIM
// deployment it must be `outside_lockstep: true` (refused otherwise): the world does not wait for
// a window for people.
#pragma once

#include <atomic>
#include <memory>
#include <thread>

#include "ajar/bridge/bridge.hpp"
#include "ajar/runtime/node.hpp"

namespace ajar::bridge {

class BridgeNode : public runtime::Node {
 public:
  explicit BridgeNode(runtime::NodeContext& ctx);
  ~BridgeNode() override;
  void on_activate() override;
  void on_deactivate() override;

 private:
  std::unique_ptr<Bridge> bridge_;
  std::atomic<bool> stop_{false};
  bool stats_logged_ = false;
  std::thread thread_;
};

}  // namespace ajar::bridge
