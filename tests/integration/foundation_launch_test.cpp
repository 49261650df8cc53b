// Foundation: components as separate processes started by `ajar launch`, exchanging samples
// with QoS from the profile file; QoS mismatches and deployment typos are reported.
#include <gtest/gtest.h>

#include "../support/domains.hpp"
#include "../support/process.hpp"

using ajar::test::bin;
using ajar::test::run_command;
using ajar::test::source_dir;

TEST(FoundationLaunch, TwoProcessesExchangeSamplesWithProfileQos) {
  ajar::test::domain::Claim claim(ajar::test::domain::kFoundationTalk);
  ASSERT_TRUE(claim.ok()) << claim.error();
  const auto r = run_command(bin("ajar") + " launch " + source_dir() + "/tests/integration/data/foundation_talk.pbtxt", 60);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("[listener]"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("received all 20 samples"), std::string::npos) << r.output;
  // Samples arrive in order: each force.x (the talker's sample index) is larger than the last.
  double last = -1;
  int seen = 0;
  for (size_t at = r.output.find("force.x="); at != std::string::npos; at = r.output.find("force.x=", at + 1)) {
    const double x = std::stod(r.output.substr(at + 8));
    EXPECT_GT(x, last) << r.output;
    last = x;
    ++seen;
  }
  EXPECT_EQ(seen, 20) << r.output;
}

TEST(FoundationLaunch, QosMismatchIsReportedNotSilent) {
  ajar::test::domain::Claim claim(ajar::test::domain::kFoundationQosMismatch);
  ASSERT_TRUE(claim.ok()) << claim.error();
  const auto r = run_command(bin("ajar") + " launch " + source_dir() + "/tests/integration/data/foundation_qos_mismatch.pbtxt", 60);
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("incompatible QoS on 'demo/wrench'"), std::string::npos) << r.output;
  EXPECT_TRUE(r.output.find("RELIABILITY") != std::string::npos || r.output.find("DURABILITY") != std::string::npos)
      << r.output;
}

TEST(FoundationLaunch, TypoInDeploymentExitsNonZeroWithFileLineColumn) {
  ajar::test::domain::Claim claim(ajar::test::domain::kFoundationTypo);
  ASSERT_TRUE(claim.ok()) << claim.error();
  const std::string file = source_dir() + "/tests/integration/data/foundation_typo.pbtxt";
  const auto r = run_command(bin("ajar") + " launch " + file, 30);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(file + ":5:3:"), std::string::npos) << r.output;  // FILE:LINE:COLUMN
  EXPECT_NE(r.output.find("kidn"), std::string::npos) << r.output;
}

TEST(FoundationLaunch, UnknownKindIsReported) {
  const std::string file = ajar::test::build_dir() + "/foundation_unknown_kind.pbtxt";
  FILE* f = std::fopen(file.c_str(), "w");
  ASSERT_NE(f, nullptr);
  std::fputs("name: \"x\"\ncomponents { name: \"a\" kind: \"no_such_kind\" }\n", f);
  std::fclose(f);
  const auto r = run_command(bin("ajar") + " launch " + file, 30);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("no_such_kind"), std::string::npos) << r.output;
}

// A multi-host deployment (issue 15) is refused, before anything starts, where a host is unclear:
// a component without a host, a launch without --host, an unknown --host. No DDS domain is
// joined: every case stops at the file.
TEST(FoundationLaunch, MultiHostDeploymentNeedsHostsNamed) {
  const std::string dir = ajar::test::build_dir();
  auto write = [&](const std::string& name, const std::string& text) {
    const std::string file = dir + "/" + name;
    FILE* f = std::fopen(file.c_str(), "w");
    std::fputs(text.c_str(), f);
    std::fclose(f);
    return file;
  };
  const std::string hosts = "hosts { name: \"a\" address: \"10.9.0.1\" }\nhosts { name: \"b\" address: \"10.9.0.2\" }\n";
  const std::string hostless = write("foundation_hostless.pbtxt", hosts +
      "components { name: \"t\" kind: \"talker\" host: \"a\" }\ncomponents { name: \"l\" kind: \"listener\" }\n");
  auto r = run_command(bin("ajar") + " launch " + hostless + " --host a", 30);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("component #2 'l' has no host"), std::string::npos) << r.output;

  const std::string two = write("foundation_two_hosts.pbtxt", hosts +
      "components { name: \"t\" kind: \"talker\" host: \"a\" }\ncomponents { name: \"l\" kind: \"listener\" host: \"b\" }\n");
  r = run_command(bin("ajar") + " launch " + two, 30);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("spreads over 2 hosts (a, b)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--host NAME"), std::string::npos) << r.output;
  r = run_command(bin("ajar") + " launch " + two + " --host c", 30);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("host 'c' is not in the deployment's hosts (a, b)"), std::string::npos) << r.output;
}

TEST(FoundationLaunch, HelpListsTheVerbs) {
  const auto r = run_command(bin("ajar") + " --help", 10);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  for (const char* verb : {"launch", "topics", "echo"}) {
    EXPECT_NE(r.output.find(verb), std::string::npos) << verb << "\n" << r.output;
  }
  for (const char* verb : {"launch", "topics", "echo"}) {
    const auto h = run_command(bin("ajar") + " " + verb + " --help", 10);
    EXPECT_EQ(h.exit_code, 0) << verb << "\n" << h.output;
  }
}

TEST(FoundationLaunch, ComponentStopsCleanlyOnDuration) {
  // The talker alone never ends by itself: the launch's --duration stops it with SIGTERM, and a
  // clean stop is exit 0.
  ajar::test::domain::Claim claim(ajar::test::domain::kFoundationDuration);
  ASSERT_TRUE(claim.ok()) << claim.error();
  const std::string file = ajar::test::build_dir() + "/foundation_duration.pbtxt";
  FILE* f = std::fopen(file.c_str(), "w");
  ASSERT_NE(f, nullptr);
  std::fputs(("name: \"d\"\ndomain_id: " + std::to_string(ajar::test::domain::kFoundationDuration) +
              "\nqos_file: \"" + source_dir() +
              "/deployments/qos/ajar_qos.xml\"\ncomponents { name: \"talker\" kind: \"talker\" }\n").c_str(), f);
  std::fclose(f);
  const auto r = run_command(bin("ajar") + " launch " + file + " --duration 1", 30);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("[talker]"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("finalized (exit 0)"), std::string::npos) << r.output;
}
