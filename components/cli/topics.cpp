#include <iomanip>
#include <iostream>
#include <map>
#include <set>
#include <thread>

#include "ajar/runtime/config.hpp"
#include "ajar/runtime/graph.hpp"
#include "ajar/runtime/network.hpp"
#include "inspect.hpp"

namespace ajar::cli {

int join_plan(BusOptions& bus, runtime::NetworkPlan& plan) {
  if (!bus.deployment.empty()) {
    try {
      const auto d = runtime::load_deployment(bus.deployment);
      if (runtime::is_multi_host(d) && bus.host.empty()) {
        std::cerr << bus.deployment << ": a multi-host deployment: name the host this runs on (--host NAME)\n";
        return 2;
      }
      plan = runtime::network_plan(d, bus.host, bus.deployment);
      plan.security = runtime::security_plan(d, runtime::kToolsIdentity, bus.deployment);
      if (!bus.domain_given) bus.domain = static_cast<int>(d.domain_id());
    } catch (const runtime::ConfigError& e) {
      std::cerr << e.what() << (std::string(e.what()).back() == '\n' ? "" : "\n");
      return 2;
    }
    if (plan.discovery == runtime::NetworkPlan::Discovery::kClient) plan.discovery = runtime::NetworkPlan::Discovery::kSuperClient;
  }
  return 0;
}

int list_topics(const BusOptions& options) {
  BusOptions bus = options;
  runtime::NetworkPlan plan;
  if (const int error = join_plan(bus, plan); error != 0) return error;
  runtime::GraphMonitor graph(static_cast<uint32_t>(bus.domain), "ajar_topics", plan);
  // Discovery has no "done" event: listen for a fixed time, as `ros2 topic list` does.
  std::this_thread::sleep_for(std::chrono::duration<double>(bus.wait_s));
  struct Row {
    std::set<std::string> types, writers, readers, qos;
  };
  std::map<std::string, Row> rows;
  for (const auto& e : graph.endpoints()) {
    if (e.participant == "ajar_topics") continue;
    auto& r = rows[e.topic];
    r.types.insert(e.type);
    (e.is_writer ? r.writers : r.readers).insert(e.participant.empty() ? "?" : e.participant);
    if (e.is_writer) {
      std::ostringstream q;
      q << e.reliability << ' ' << e.durability;
      if (e.deadline_s >= 0) q << " deadline " << e.deadline_s << "s";
      if (e.lease_s >= 0) q << " lease " << e.lease_s << "s";
      if (e.ownership == "EXCLUSIVE") q << " exclusive(" << e.ownership_strength << ")";
      if (e.data_sharing) q << " data-sharing";
      r.qos.insert(q.str());
    }
  }
  auto join = [](const std::set<std::string>& s) {
    std::string out;
    for (const auto& x : s) out += (out.empty() ? "" : ",") + x;
    return out.empty() ? std::string("-") : out;
  };
  std::cout << std::left << std::setw(32) << "TOPIC" << std::setw(48) << "TYPE" << std::setw(24) << "WRITERS"
            << std::setw(24) << "READERS" << "QOS (writers)\n";
  for (const auto& [topic, r] : rows) {
    std::cout << std::left << std::setw(32) << topic << std::setw(48) << join(r.types) << std::setw(24)
              << join(r.writers) << std::setw(24) << join(r.readers) << join(r.qos) << '\n';
  }
  if (rows.empty()) std::cout << "(nothing discovered on domain " << bus.domain << " within " << bus.wait_s << " s)\n";
  return 0;
}

}  // namespace ajar::cli
