#include <gtest/gtest.h>

#include "ajar/trace/qos_yaml.hpp"
#include "ajar/trace/topic_names.hpp"

namespace ajar::trace {
namespace {

TEST(QosYaml, RoundTripsEveryField) {
  OfferedQos a;
  a.reliable = true;
  a.transient_local = true;
  a.history = OfferedQos::History::kKeepLast;
  a.depth = 7;
  a.deadline_s = 0.05;
  a.liveliness = OfferedQos::Liveliness::kManualByTopic;
  a.lease_s = 1.25;
  a.exclusive = true;
  a.strength = 20;
  a.data_sharing = true;
  OfferedQos b;  // defaults: best effort, volatile, infinite durations
  auto parsed = qos_from_yaml(qos_to_yaml({a, b}));
  ASSERT_EQ(parsed.size(), 2u);
  EXPECT_EQ(parsed[0], a);
  EXPECT_EQ(parsed[1], b);
  EXPECT_NE(qos_to_yaml({b}).find("sec: 2147483647"), std::string::npos);  // rosbag2's infinity
}

TEST(QosYaml, ReadsRosbag2HumbleOutputAndRejectsGarbage) {
  const std::string humble =
      "- history: 3\n  depth: 0\n  reliability: 1\n  durability: 2\n  deadline:\n    sec: 2147483647\n"
      "    nsec: 4294967295\n  lifespan:\n    sec: 2147483647\n    nsec: 4294967295\n  liveliness: 1\n"
      "  liveliness_lease_duration:\n    sec: 2147483647\n    nsec: 4294967295\n"
      "  avoid_ros_namespace_conventions: false\n";
  auto p = qos_from_yaml(humble);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_TRUE(p[0].reliable);
  EXPECT_EQ(p[0].deadline_s, -1);
  EXPECT_THROW(qos_from_yaml("history: 1\n"), std::invalid_argument);
  EXPECT_THROW(qos_from_yaml("- depth: lots\n"), std::invalid_argument);
}

// Flow style is the same YAML: a writer other than ajar or rosbag2 may put it in a channel.
TEST(QosYaml, ReadsFlowStyle) {
  const std::string flow =
      "[{history: 1, depth: 5, reliability: 1, durability: 1, deadline: {sec: 0, nsec: 50000000},\n"
      "  lifespan: {sec: 2147483647, nsec: 4294967295}, liveliness: 3,\n"
      "  liveliness_lease_duration: {sec: 1, nsec: 250000000}, ajar_ownership: exclusive,\n"
      "  ajar_ownership_strength: 20, ajar_data_sharing: true},\n"
      " {history: 3, depth: 0, reliability: 2, durability: 2}]";
  const auto p = qos_from_yaml(flow);
  ASSERT_EQ(p.size(), 2u);
  OfferedQos want;
  want.reliable = true;
  want.transient_local = true;
  want.history = OfferedQos::History::kKeepLast;
  want.depth = 5;
  want.deadline_s = 0.05;
  want.liveliness = OfferedQos::Liveliness::kManualByTopic;
  want.lease_s = 1.25;
  want.exclusive = true;
  want.strength = 20;
  want.data_sharing = true;
  EXPECT_EQ(p[0], want);
  EXPECT_EQ(p[1], OfferedQos{});
  EXPECT_TRUE(qos_from_yaml("[]").empty());
  EXPECT_TRUE(qos_from_yaml("").empty());
}

// What is wrong, and where: the line and column of the offending value.
TEST(QosYaml, ErrorsNameTheLineAndTheKey) {
  try {
    qos_from_yaml("- history: 1\n  depth: lots\n");
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("line 2"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("depth: expected an integer ('lots')"), std::string::npos) << e.what();
  }
  EXPECT_THROW(qos_from_yaml("- deadline: 5\n"), std::invalid_argument);       // not {sec, nsec}
  EXPECT_THROW(qos_from_yaml("[{history: 1}"), std::invalid_argument);          // unclosed flow list
  EXPECT_THROW(qos_from_yaml("- [1, 2]\n"), std::invalid_argument);             // an entry that is no map
  EXPECT_THROW(qos_from_yaml("- depth: 99999999999999999999\n"), std::invalid_argument);
}

TEST(TopicNames, AllSpellingsMeetOnTheChannelName) {
  EXPECT_EQ(normalize_topic("hw/ft/raw"), "/hw/ft/raw");
  EXPECT_EQ(normalize_topic("/hw/ft/raw"), "/hw/ft/raw");
  EXPECT_EQ(normalize_topic("rt/hw/ft/raw"), "/hw/ft/raw");
  EXPECT_EQ(channel_topic_from_wire("rt/clock"), "/clock");
  EXPECT_EQ(channel_topic_from_wire("custom_topic"), "custom_topic");
  EXPECT_EQ(wire_topic_from_name("/hw/ft/raw"), "rt/hw/ft/raw");
  EXPECT_EQ(wire_topic_from_name("hw/ft/raw"), "rt/hw/ft/raw");
}

}  // namespace
}  // namespace ajar::trace
