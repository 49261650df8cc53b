#include "launch_bus.hpp"

#include <chrono>

#include "ajar/runtime/config.hpp"
#include "ajar/runtime/network.hpp"
#include "ajar/runtime/standby.hpp"

namespace ajar::cli {
namespace K = ajar::msg::LaunchEvent_Constants;

LaunchBus::LaunchBus(const ajar::config::Deployment& d, const LaunchOptions& options) : host_(options.host) {
  ajar::runtime::ParticipantOptions po;
  po.domain_id = options.domain >= 0 ? static_cast<uint32_t>(options.domain) : d.domain_id();
  po.qos_file = d.qos_file().empty() ? "" : ajar::runtime::resolve_relative_to(options.deployment, d.qos_file());
  po.name = options.host.empty() ? "launch" : "launch@" + options.host;
  po.network = ajar::runtime::network_plan(d, options.host, options.deployment);
  // The launch outlives every component it runs: it shares no memory with them (a component
  // killed while it held a data-sharing mutex would abort the launch, as Component.external says).
  po.network.share_memory = false;
  participant_ = std::make_unique<ajar::runtime::Participant>(po);
  events_ = participant_->make_writer<ajar::msg::LaunchEventPubSubType>(ajar::runtime::kLaunchEventsTopic, "event");
  control_ = participant_->make_reader<ajar::msg::LaunchEventPubSubType>(
      ajar::runtime::kLaunchControlTopic, "trigger", [this](const ajar::msg::LaunchEvent& e) {
        if (e.kind() != K::SWAP_REQUEST) return;
        std::lock_guard<std::mutex> lock(mutex_);
        requests_.push_back(e);
      });
}

void LaunchBus::announce(uint8_t kind, const std::string& component, const std::string& other, const std::string& detail,
                         uint64_t request_id, bool wait_acked) {
  ajar::msg::LaunchEvent e;
  const auto now = std::chrono::system_clock::now().time_since_epoch();
  const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(now).count();
  e.header().stamp().sec(static_cast<int32_t>(ns / 1000000000));
  e.header().stamp().nanosec(static_cast<uint32_t>(ns % 1000000000));
  e.header().frame_id("launch");
  e.kind(kind);
  e.name(component.substr(0, 64));
  e.other(other.substr(0, 64));
  e.host(host_.substr(0, 64));
  e.request_id(request_id);
  e.detail(detail.substr(0, 256));
  events_->publish(e);
  if (wait_acked) events_->raw()->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(2, 0));
}

bool LaunchBus::next_request(ajar::msg::LaunchEvent& out) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (requests_.empty()) return false;
  out = requests_.front();
  requests_.pop_front();
  return true;
}

}  // namespace ajar::cli
