#include "ajar/runtime/network.hpp"

#include <arpa/inet.h>

#include <cstdlib>
#include <set>

#include "ajar/runtime/config.hpp"

namespace ajar::runtime {
namespace {

using ajar::config::Discovery;

std::string host_list(const ajar::config::Deployment& d) {
  std::string s;
  for (const auto& h : d.hosts()) s += (s.empty() ? "" : ", ") + h.name();
  return s;
}

const ajar::config::Host* find_host(const ajar::config::Deployment& d, const std::string& name) {
  for (const auto& h : d.hosts()) {
    if (h.name() == name) return &h;
  }
  return nullptr;
}

// "ip:port" of Discovery.server_address.
DiscoveryServerLocator parse_server_address(const std::string& text, const std::string& path) {
  const auto colon = text.rfind(':');
  const std::string ip = colon == std::string::npos ? text : text.substr(0, colon);
  DiscoveryServerLocator loc;
  loc.ip = ip;
  if (colon != std::string::npos) {
    const std::string port = text.substr(colon + 1);
    char* end = nullptr;
    const long p = std::strtol(port.c_str(), &end, 10);
    if (port.empty() || *end != '\0' || p <= 0 || p > 65535) {
      throw ConfigError(path + ": discovery { server_address: \"" + text + "\" }: the port '" + port +
                        "' is not a UDP port (write \"IP:PORT\", e.g. \"192.168.1.10:11811\")");
    }
    loc.port = static_cast<uint16_t>(p);
  }
  if (!is_ipv4(ip)) {
    throw ConfigError(path + ": discovery { server_address: \"" + text + "\" }: '" + ip +
                      "' is not an IPv4 address (write \"IP:PORT\", e.g. \"192.168.1.10:11811\")");
  }
  return loc;
}

}  // namespace

bool is_ipv4(const std::string& text) {
  in_addr a{};
  return inet_pton(AF_INET, text.c_str(), &a) == 1;
}

bool is_multi_host(const ajar::config::Deployment& d) { return d.hosts_size() >= 2; }

void check_network(const ajar::config::Deployment& d, const std::string& path) {
  std::set<std::string> names;
  for (int i = 0; i < d.hosts_size(); ++i) {
    const auto& h = d.hosts(i);
    const std::string where = path + ": hosts #" + std::to_string(i + 1);
    if (h.name().empty()) throw ConfigError(where + ": has no name (add name: \"...\")");
    if (!names.insert(h.name()).second) throw ConfigError(where + ": duplicate host name '" + h.name() + "'");
    if (!h.address().empty() && !is_ipv4(h.address())) {
      throw ConfigError(where + " '" + h.name() + "': address '" + h.address() +
                        "' is not an IPv4 address (write the host's address, e.g. address: \"192.168.1.10\")");
    }
  }
  if (is_multi_host(d)) {
    for (int i = 0; i < d.components_size(); ++i) {
      const auto& c = d.components(i);
      if (c.host().empty()) {
        throw ConfigError(path + ": component #" + std::to_string(i + 1) + " '" + c.name() +
                          "' has no host, and the deployment has " + std::to_string(d.hosts_size()) +
                          " (" + host_list(d) + "): add host: \"NAME\" to it, so it runs on exactly one");
      }
    }
  }
  if (!d.has_discovery() || d.discovery().mode() == Discovery::SIMPLE) {
    if (d.has_discovery() && (!d.discovery().server_host().empty() || !d.discovery().server_address().empty())) {
      throw ConfigError(path + ": discovery names a server but its mode is SIMPLE (set mode: SERVER, or drop "
                        "server_host / server_address)");
    }
    return;
  }
  const auto& disc = d.discovery();
  if (disc.server_id() > 255) {
    throw ConfigError(path + ": discovery { server_id: " + std::to_string(disc.server_id()) + " } is above 255");
  }
  if (disc.server_port() > 65535) {
    throw ConfigError(path + ": discovery { server_port: " + std::to_string(disc.server_port()) + " } is not a UDP port");
  }
  if (disc.server_host().empty() == disc.server_address().empty()) {
    throw ConfigError(path + ": discovery { mode: SERVER } needs exactly one of server_host: \"NAME\" (ajar launch "
                      "starts the server on that host) or server_address: \"IP:PORT\" (a server started by hand)");
  }
  if (!disc.server_address().empty()) {
    parse_server_address(disc.server_address(), path);
    return;
  }
  const auto* server = find_host(d, disc.server_host());
  if (server == nullptr) {
    throw ConfigError(path + ": discovery { server_host: \"" + disc.server_host() + "\" } is not in hosts { } (hosts: " +
                      (d.hosts_size() ? host_list(d) : "none") + ")");
  }
  if (server->address().empty()) {
    throw ConfigError(path + ": discovery server host '" + server->name() +
                      "' has no address: the clients must know where to find the server (add address: \"IP\" to it)");
  }
}

NetworkPlan network_plan(const ajar::config::Deployment& d, const std::string& host, const std::string& path) {
  check_network(d, path);
  NetworkPlan plan;
  if (is_multi_host(d)) {
    plan.udp_only = true;
    for (int i = 0; i < d.hosts_size(); ++i) {
      if (d.hosts(i).name() == host) plan.data_sharing_domain = i + 1;
    }
    if (plan.data_sharing_domain < 0) {
      throw ConfigError(path + ": host '" + host + "' is not in hosts { } (hosts: " + host_list(d) + ")");
    }
  }
  if (d.has_discovery() && d.discovery().mode() == Discovery::SERVER) {
    plan.discovery = NetworkPlan::Discovery::kClient;
    DiscoveryServerLocator loc;
    if (!d.discovery().server_address().empty()) {
      loc = parse_server_address(d.discovery().server_address(), path);
    } else {
      loc = discovery_server_to_start(d, path);
    }
    loc.id = static_cast<uint8_t>(d.discovery().server_id());
    plan.servers.push_back(loc);
  }
  return plan;
}

DiscoveryServerLocator discovery_server_to_start(const ajar::config::Deployment& d, const std::string& path) {
  DiscoveryServerLocator loc;
  if (!d.has_discovery() || d.discovery().mode() != Discovery::SERVER || d.discovery().server_host().empty()) return loc;
  check_network(d, path);
  loc.ip = find_host(d, d.discovery().server_host())->address();
  if (d.discovery().server_port() != 0) loc.port = static_cast<uint16_t>(d.discovery().server_port());
  loc.id = static_cast<uint8_t>(d.discovery().server_id());
  return loc;
}

std::string NetworkPlan::describe() const {
  std::string s = udp_only ? "UDPv4 only" : "transports of the QoS file";
  if (data_sharing_domain >= 0) s += ", data sharing within host (domain " + std::to_string(data_sharing_domain) + ")";
  if (!share_memory) s += ", no data sharing";
  switch (discovery) {
    case Discovery::kSimple: s += ", simple discovery"; break;
    case Discovery::kClient: s += ", discovery server client of"; break;
    case Discovery::kSuperClient: s += ", discovery server super client of"; break;
  }
  for (const auto& srv : servers) s += " " + srv.ip + ":" + std::to_string(srv.port) + " (id " + std::to_string(srv.id) + ")";
  if (security.enabled()) s += ", DDS-Security as '" + security.identity + "'";
  return s;
}

}  // namespace ajar::runtime
