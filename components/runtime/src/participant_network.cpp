// The deployment's network plan (ajar/runtime/network.hpp) applied to Fast DDS participant QoS.
#include "participant_network.hpp"

#include <fastdds/rtps/attributes/ServerAttributes.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>

#include <memory>
#include <stdexcept>

namespace ajar::runtime {

namespace dds = eprosima::fastdds::dds;

// The deployment's network over the profile's participant QoS (network.hpp says why).
void apply_network(const NetworkPlan& plan, dds::DomainParticipantQos& qos) {
  namespace rtps = eprosima::fastrtps::rtps;
  if (plan.udp_only) {
    // Keep the profile's own UDPv4 descriptors (their buffer sizes, whitelists), drop the rest
    // (shared memory); one default UDPv4 transport when none is left.
    auto& user = qos.transport().user_transports;
    std::vector<std::shared_ptr<eprosima::fastdds::rtps::TransportDescriptorInterface>> udp;
    for (const auto& t : user) {
      if (std::dynamic_pointer_cast<eprosima::fastdds::rtps::UDPv4TransportDescriptor>(t)) udp.push_back(t);
    }
    if (udp.empty()) udp.push_back(std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>());
    user = std::move(udp);
    qos.transport().use_builtin_transports = false;
  }
  for (const auto& [name, value] : security_properties(plan.security)) qos.properties().properties().emplace_back(name, value);
  if (plan.discovery == NetworkPlan::Discovery::kSimple) return;
  auto& dc = qos.wire_protocol().builtin.discovery_config;
  dc.discoveryProtocol = plan.discovery == NetworkPlan::Discovery::kSuperClient ? rtps::DiscoveryProtocol_t::SUPER_CLIENT
                                                                                : rtps::DiscoveryProtocol_t::CLIENT;
  dc.m_DiscoveryServers.clear();
  for (const auto& server : plan.servers) {
    eprosima::fastdds::rtps::RemoteServerAttributes remote;
    if (!eprosima::fastdds::rtps::get_server_client_default_guidPrefix(server.id, remote.guidPrefix)) {
      throw std::runtime_error("discovery server id " + std::to_string(server.id) + " has no default GUID prefix");
    }
    rtps::Locator_t locator;
    rtps::IPLocator::setIPv4(locator, server.ip);
    rtps::IPLocator::setPhysicalPort(locator, server.port);
    remote.metatrafficUnicastLocatorList.push_back(locator);
    dc.m_DiscoveryServers.push_back(remote);
  }
}


}  // namespace ajar::runtime
