// How a component's participant reaches the others, from the deployment's hosts and discovery
// (idl/config/deployment.proto: Host, Discovery). No DDS here: Participant applies the plan.
//
// One host (or none listed): Fast DDS as the QoS file configures it (ajar's default participant
// profile is UDPv4; data-sharing profiles go zero-copy between the components).
// Two or more hosts:
//   - every participant UDPv4 only, whatever its profile says: Fast DDS's shared-memory
//     transport talks to any participant it believes is on the same machine, and network
//     namespaces or containers share /dev/shm, so "hosts" could bypass the network;
//   - data sharing only within a host: every endpoint whose profile turns it on gets the
//     host's own data-sharing domain (its index in hosts { } + 1), and Fast DDS shares memory
//     only between endpoints with a common domain; the others get their samples over UDP;
//   - discovery: SIMPLE (multicast), or SERVER: each participant is a client of the Fast DDS
//     Discovery Server at the server host's address (or Discovery.server_address), so the
//     network needs no multicast. Tools that must see every topic take kSuperClient.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "ajar/runtime/security.hpp"
#include "config/deployment.pb.h"

namespace ajar::runtime {

inline constexpr uint16_t kDefaultDiscoveryServerPort = 11811;  // Fast DDS's (and ROS 2's) default

struct DiscoveryServerLocator {
  std::string ip;  // IPv4, dotted
  uint16_t port = kDefaultDiscoveryServerPort;
  uint8_t id = 0;  // the server's GUID prefix is Fast DDS's default for this id
};

struct NetworkPlan {
  enum class Discovery { kSimple, kClient, kSuperClient };
  bool udp_only = false;           // replace the participant's transports by one UDPv4 transport
  int data_sharing_domain = -1;    // >= 0: data-sharing domain of every endpoint that shares memory
  // false: every endpoint's data sharing is OFF, whatever its profile says. For a participant
  // that outlives the processes it talks to (an external component: a test, `ajar eval`'s
  // observer): a peer killed while holding a mutex of a shared segment makes Fast DDS 2.9 throw
  // boost's "Interprocess mutex timeout" in this process, which aborts it.
  bool share_memory = true;
  Discovery discovery = Discovery::kSimple;
  std::vector<DiscoveryServerLocator> servers;  // for kClient / kSuperClient
  // DDS-Security of this participant (security.hpp): not from the hosts but from the deployment's
  // security block and the participant's identity, set by whoever knows the identity (NodeContext).
  SecurityPlan security;
  std::string describe() const;    // one line for the log
};

/// True when the deployment lists two or more hosts.
bool is_multi_host(const ajar::config::Deployment& deployment);

/// The plan for a participant on `host` (a name in hosts { }; empty on a single-host deployment).
/// Throws ConfigError (naming `path`) when the deployment's discovery cannot be resolved.
NetworkPlan network_plan(const ajar::config::Deployment& deployment, const std::string& host, const std::string& path);

/// The discovery server, when the deployment has ajar start one: "where" it listens. Empty ip
/// when the deployment uses simple discovery or an external server (Discovery.server_address).
DiscoveryServerLocator discovery_server_to_start(const ajar::config::Deployment& deployment, const std::string& path);

/// The checks of hosts and discovery (load_deployment calls it): unique host names, a valid
/// IPv4 address where one is needed, a host on every component of a multi-host deployment, a
/// known server host. Throws ConfigError("PATH: what (what to do)").
void check_network(const ajar::config::Deployment& deployment, const std::string& path);

/// "a.b.c.d" -> true when it is a dotted IPv4 address.
bool is_ipv4(const std::string& text);

}  // namespace ajar::runtime
