#include "remote_end.hpp"

#include <iostream>

#include "ajar/runtime/network.hpp"

namespace ajar::cli {

RemoteEnd::RemoteEnd(const ajar::config::Deployment& d, const LaunchOptions& options) {
  if (options.host.empty()) return;
  for (const auto& name : d.until_exit_of()) {
    for (const auto& c : d.components()) {
      if (c.name() == name && !c.host().empty() && c.host() != options.host) watched_[name] = {c.host(), false};
    }
  }
  if (watched_.empty()) return;
  auto plan = ajar::runtime::network_plan(d, options.host, options.deployment);
  // A Discovery Server tells a plain client only of participants it shares topics with.
  if (plan.discovery == ajar::runtime::NetworkPlan::Discovery::kClient) {
    plan.discovery = ajar::runtime::NetworkPlan::Discovery::kSuperClient;
  }
  const uint32_t domain = options.domain >= 0 ? static_cast<uint32_t>(options.domain) : d.domain_id();
  try {
    graph_ = std::make_unique<ajar::runtime::GraphMonitor>(domain, "launch@" + options.host, plan);
  } catch (const std::exception& e) {
    std::cout << "[launch] cannot watch the components on other hosts (" << e.what()
              << "): stop this launch by hand when the run is over\n";
    watched_.clear();
  }
}

std::string RemoteEnd::ended() {
  using Presence = ajar::runtime::GraphMonitor::Presence;
  for (auto& [name, w] : watched_) {
    const Presence p = graph_->presence(name);
    if (p == Presence::kLeft) return name + " on host " + w.host;
    if (p == Presence::kLost && !w.lost_reported) {
      std::cout << "[launch] lost " << name << " on host " << w.host
                << " (no word from it within its lease: it died or the network is cut)\n";
    }
    w.lost_reported = p == Presence::kLost;
  }
  return "";
}

}  // namespace ajar::cli
