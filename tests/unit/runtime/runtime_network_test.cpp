// The network plan of a deployment (ajar/runtime/network.hpp): hosts, discovery and the errors a
// wrong deployment gets (what, where, what to do). No DDS.
#include <gtest/gtest.h>

#include <fstream>

#include "ajar/runtime/config.hpp"
#include "ajar/runtime/network.hpp"

namespace {

using ajar::runtime::ConfigError;
using ajar::runtime::NetworkPlan;

std::string write_file(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

const char kTwoHosts[] =
    "hosts { name: \"a\" address: \"10.1.0.1\" }\nhosts { name: \"b\" address: \"10.1.0.2\" }\n"
    "components { name: \"t\" kind: \"talker\" host: \"a\" }\ncomponents { name: \"l\" kind: \"listener\" host: \"b\" }\n";

// The message of the ConfigError that loading `text` throws, or "" when it loads.
std::string load_error(const std::string& name, const std::string& text) {
  try {
    ajar::runtime::load_deployment(write_file(name, text));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(RuntimeNetwork, OneHostKeepsTheQosFilesTransports) {
  const auto path = write_file("one.pbtxt", "components { name: \"t\" kind: \"talker\" }\n");
  const auto plan = ajar::runtime::network_plan(ajar::runtime::load_deployment(path), "", path);
  EXPECT_FALSE(plan.udp_only);
  EXPECT_EQ(plan.data_sharing_domain, -1);
  EXPECT_EQ(plan.discovery, NetworkPlan::Discovery::kSimple);
}

TEST(RuntimeNetwork, SeveralHostsGoUdpOnlyWithDataSharingPerHost) {
  const auto path = write_file("two.pbtxt", kTwoHosts);
  const auto d = ajar::runtime::load_deployment(path);
  const auto a = ajar::runtime::network_plan(d, "a", path);
  const auto b = ajar::runtime::network_plan(d, "b", path);
  EXPECT_TRUE(a.udp_only);
  EXPECT_TRUE(b.udp_only);
  EXPECT_EQ(a.data_sharing_domain, 1);
  EXPECT_EQ(b.data_sharing_domain, 2);  // never the same as another host's: no memory shared across
  EXPECT_EQ(a.discovery, NetworkPlan::Discovery::kSimple);
  EXPECT_THROW(ajar::runtime::network_plan(d, "c", path), ConfigError);
}

TEST(RuntimeNetwork, AComponentWithoutAHostOnSeveralHostsIsAnError) {
  const std::string e = load_error("nohost.pbtxt", std::string(kTwoHosts) + "components { name: \"x\" kind: \"talker\" }\n");
  EXPECT_NE(e.find("nohost.pbtxt: component #3 'x' has no host"), std::string::npos) << e;
  EXPECT_NE(e.find("(a, b)"), std::string::npos) << e;
  EXPECT_NE(e.find("add host: \"NAME\""), std::string::npos) << e;
}

TEST(RuntimeNetwork, DiscoveryServerOnAHostMakesEveryParticipantItsClient) {
  const auto path = write_file("ds.pbtxt", std::string(kTwoHosts) + "discovery { mode: SERVER server_host: \"b\" server_id: 2 }\n");
  const auto d = ajar::runtime::load_deployment(path);
  const auto server = ajar::runtime::discovery_server_to_start(d, path);
  EXPECT_EQ(server.ip, "10.1.0.2");
  EXPECT_EQ(server.port, ajar::runtime::kDefaultDiscoveryServerPort);
  EXPECT_EQ(server.id, 2);
  for (const char* host : {"a", "b"}) {
    const auto plan = ajar::runtime::network_plan(d, host, path);
    EXPECT_EQ(plan.discovery, NetworkPlan::Discovery::kClient);
    ASSERT_EQ(plan.servers.size(), 1u);
    EXPECT_EQ(plan.servers[0].ip, "10.1.0.2");
    EXPECT_EQ(plan.servers[0].id, 2);
    EXPECT_NE(plan.describe().find("discovery server client of 10.1.0.2:11811"), std::string::npos) << plan.describe();
  }
}

TEST(RuntimeNetwork, AnExternalServerIsNotStartedButUsed) {
  const auto path = write_file("dsx.pbtxt", std::string(kTwoHosts) + "discovery { mode: SERVER server_address: \"10.1.0.9:12000\" }\n");
  const auto d = ajar::runtime::load_deployment(path);
  EXPECT_EQ(ajar::runtime::discovery_server_to_start(d, path).ip, "");
  const auto plan = ajar::runtime::network_plan(d, "a", path);
  ASSERT_EQ(plan.servers.size(), 1u);
  EXPECT_EQ(plan.servers[0].ip, "10.1.0.9");
  EXPECT_EQ(plan.servers[0].port, 12000);
}

TEST(RuntimeNetwork, BadDiscoveryAndHostsAreRefusedWithWhatToDo) {
  const std::string two = kTwoHosts;
  EXPECT_NE(load_error("e1.pbtxt", two + "discovery { mode: SERVER server_host: \"z\" }\n").find("\"z\""), std::string::npos);
  EXPECT_NE(load_error("e1.pbtxt", two + "discovery { mode: SERVER server_host: \"z\" }\n").find("is not in hosts"),
            std::string::npos);
  EXPECT_NE(load_error("e2.pbtxt", two + "discovery { mode: SERVER }\n").find("needs exactly one of server_host"),
            std::string::npos);
  EXPECT_NE(load_error("e3.pbtxt", two + "discovery { mode: SERVER server_address: \"10.1.0.9:x\" }\n").find("not a UDP port"),
            std::string::npos);
  EXPECT_NE(load_error("e4.pbtxt", two + "discovery { server_host: \"a\" }\n").find("mode is SIMPLE"), std::string::npos);
  EXPECT_NE(load_error("e5.pbtxt", "hosts { name: \"a\" address: \"ten.one\" }\ncomponents { name: \"t\" kind: \"talker\" }\n")
                .find("address 'ten.one' is not an IPv4 address"),
            std::string::npos);
  EXPECT_NE(load_error("e6.pbtxt", "hosts { name: \"a\" }\nhosts { name: \"a\" }\n").find("duplicate host name 'a'"),
            std::string::npos);
  EXPECT_NE(load_error("e7.pbtxt", "hosts { name: \"a\" }\nhosts { name: \"b\" }\n"
                                   "components { name: \"t\" kind: \"talker\" host: \"a\" }\n"
                                   "discovery { mode: SERVER server_host: \"a\" }\n")
                .find("has no address"),
            std::string::npos);
}
