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
