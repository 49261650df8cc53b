#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "ajar/runtime/config.hpp"
#include "ajar/runtime/participant.hpp"
#include "ajar/runtime/time.hpp"
#include "../../support/domains.hpp"

namespace {

std::string write_file(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

}  // namespace

TEST(RuntimeConfig, TypoIsReportedWithFileLineAndColumn) {
  const auto path = write_file("typo.pbtxt", "name: \"x\"\ncomponents {\n  name: \"a\"\n  knid: \"talker\"\n}\n");
  try {
    ajar::runtime::load_deployment(path);
    FAIL() << "a typo must not load";
  } catch (const ajar::runtime::ConfigError& e) {
    // FILE:LINE:COLUMN of the start of the unknown field name.
    EXPECT_NE(std::string(e.what()).find(path + ":4:3:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("knid"), std::string::npos) << e.what();
  }
}

TEST(RuntimeConfig, MissingFileNamesThePath) {
  EXPECT_THROW(ajar::runtime::load_deployment("/nonexistent/deployment.pbtxt"), ajar::runtime::ConfigError);
}

TEST(RuntimeConfig, DuplicateComponentNamesAreRejected) {
  const auto path = write_file("dup.pbtxt",
      "components { name: \"a\" kind: \"talker\" }\ncomponents { name: \"a\" kind: \"listener\" }\n");
  EXPECT_THROW(ajar::runtime::load_deployment(path), ajar::runtime::ConfigError);
}

TEST(RuntimeConfig, UnknownHostIsRejected) {
  const auto path = write_file("host.pbtxt", "hosts { name: \"robot\" }\ncomponents { name: \"a\" kind: \"talker\" host: \"desk\" }\n");
  EXPECT_THROW(ajar::runtime::load_deployment(path), ajar::runtime::ConfigError);
}

TEST(RuntimeConfig, ParametersOfTheComponentKindParse) {
  const auto path = write_file("ok.pbtxt",
      "name: \"ok\"\ndomain_id: " + std::to_string(ajar::test::domain::kRuntimeConfigParse) +
          "\ncomponents { name: \"t\" kind: \"talker\" demo { rate_hz: 5 count: 3 } }\n");
  const auto d = ajar::runtime::load_deployment(path);
  EXPECT_EQ(d.domain_id(), static_cast<uint32_t>(ajar::test::domain::kRuntimeConfigParse));
  const auto& c = ajar::runtime::find_component(d, "t", path);
  EXPECT_DOUBLE_EQ(c.demo().rate_hz(), 5.0);
  EXPECT_EQ(c.demo().count(), 3u);
  EXPECT_THROW(ajar::runtime::find_component(d, "nope", path), ajar::runtime::ConfigError);
}

TEST(RuntimeConfig, RelativePathsResolveAgainstTheDeploymentFile) {
  EXPECT_EQ(ajar::runtime::resolve_relative_to("/a/b/dep.pbtxt", "qos/x.xml"), "/a/b/qos/x.xml");
  EXPECT_EQ(ajar::runtime::resolve_relative_to("/a/b/dep.pbtxt", "../w.pbtxt"), "/a/w.pbtxt");
  EXPECT_EQ(ajar::runtime::resolve_relative_to("/a/b/dep.pbtxt", "/abs.xml"), "/abs.xml");
}

TEST(RuntimeNames, WireTopicNamesCarryTheRos2Prefix) {
  EXPECT_EQ(ajar::runtime::wire_topic_name("ft/wrench"), "rt/ft/wrench");
  EXPECT_EQ(ajar::runtime::wire_topic_name("/ft/wrench"), "rt/ft/wrench");
  EXPECT_EQ(ajar::runtime::wire_topic_name("rt/ft/wrench"), "rt/ft/wrench");
}

TEST(RuntimeTime, MessageRoundTrip) {
  const auto t = ajar::runtime::time_from_seconds(1234.000000567);
  const auto m = ajar::runtime::to_msg(t);
  EXPECT_EQ(m.sec(), 1234);
  EXPECT_NEAR(m.nanosec(), 567u, 1u);
  EXPECT_EQ(ajar::runtime::from_msg(m), t);
}

// Standby drivers and spares (README "Swapping components and standby drivers"): what the loader
// refuses, each with the component and what to do.
TEST(RuntimeConfig, StandbysAndSparesThatCannotWorkAreRefusedSayingWhy) {
  auto refused = [](const std::string& name, const std::string& text, const std::string& says) {
    const auto path = write_file(name, text);
    try {
      ajar::runtime::load_deployment(path);
      ADD_FAILURE() << name << ": loaded";
    } catch (const ajar::runtime::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
    }
  };
  const std::string primary = "components { name: \"ft\" kind: \"ft_sensor\" ownership_strength: 10 }\n";
  refused("standby_unknown.pbtxt", primary + "components { name: \"s\" kind: \"ft_sensor\" standby_for: \"nope\" }\n",
          "is not a component");
  refused("standby_kind.pbtxt", primary + "components { name: \"s\" kind: \"tactile\" standby_for: \"ft\" }\n",
          "a standby runs the same binary");
  refused("standby_strong.pbtxt",
          primary + "components { name: \"s\" kind: \"ft_sensor\" ownership_strength: 10 standby_for: \"ft\" }\n",
          "must be lower than its primary's (10)");
  refused("spare_end.pbtxt", primary + "components { name: \"p\" kind: \"planner\" spare: true }\nuntil_exit_of: \"p\"\n",
          "the run would never end");
  const auto ok = write_file("standby_ok.pbtxt",
      primary + "components { name: \"s\" kind: \"ft_sensor\" ownership_strength: 5 standby_for: \"ft\" }\n"
                "components { name: \"q\" kind: \"ft_sensor\" spare: true }\n");
  const auto d = ajar::runtime::load_deployment(ok);
  EXPECT_EQ(ajar::runtime::find_component(d, "s", ok).standby_for(), "ft");
}
