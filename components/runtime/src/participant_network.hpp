// Internal to ajar_runtime: the network plan on a participant's QoS (see ajar/runtime/network.hpp).
#pragma once

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

#include "ajar/runtime/network.hpp"

namespace ajar::runtime {

/// UDPv4 only (the profile's UDPv4 descriptors kept) and the discovery server clients, as planned.
void apply_network(const NetworkPlan& plan, eprosima::fastdds::dds::DomainParticipantQos& qos);

}  // namespace ajar::runtime
