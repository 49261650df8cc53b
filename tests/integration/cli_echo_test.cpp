// `ajar echo` (build/bin/ajar, a separate process) and `ajar trace cat` share one decoder: the
// same CDR bytes print the same JSON line live as recorded. This test writes a WrenchStamped
// sample's bytes (fastddsgen's serialiser) on a reliable, transient-local writer of its own, so
// echo, started after, gets it from the writer's history (no sleeps: echo waits for the writer in
// discovery, the history is delivered on matching), and writes the same bytes into a trace for
// trace_cat(). Before it, a truncated sample: echo reports the decoder's error and goes on.
// Domains kCliEchoDecode and kCliEchoUnknownType (tests/support/domains.hpp).
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <sstream>
#include <vector>

#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/rtps/common/SerializedPayload.h>

#include "../support/domains.hpp"
#include "../support/participant.hpp"
#include "../support/process.hpp"
#include "ajar/trace/cli.hpp"
#include "ajar/trace/mcap_writer.hpp"
#include "ajar/trace/raw_type.hpp"
#include "ajar/trace/schemas.hpp"
#include "geometry_msgs/WrenchStampedPubSubTypes.h"

namespace {

namespace dds = eprosima::fastdds::dds;
using ajar::test::bin;
using ajar::test::run_command;

constexpr char kWrenchType[] = "geometry_msgs::msg::dds_::WrenchStamped_";

std::vector<uint8_t> wrench_bytes() {
  geometry_msgs::msg::WrenchStamped w;
  w.header().stamp().sec(12);
  w.header().stamp().nanosec(345);
  w.header().frame_id("ft_sensor");
  w.wrench().force().x(1.5);
  w.wrench().force().z(-9.81);
  w.wrench().torque().y(0.25);
  geometry_msgs::msg::WrenchStampedPubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&w)());
  EXPECT_TRUE(type.serialize(&w, &payload));
  return std::vector<uint8_t>(payload.data, payload.data + payload.length);
}

// A reliable, transient-local raw writer of `type` on `wire` (its history: the last 10 samples).
dds::DataWriter* raw_writer(ajar::runtime::Participant& p, const std::string& wire, const std::string& type) {
  dds::TypeSupport support(new ajar::trace::RawPayloadType(type, 0));
  EXPECT_EQ(support.register_type(p.raw()), eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK);
  dds::DataWriterQos q = dds::DATAWRITER_QOS_DEFAULT;
  q.reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
  q.durability().kind = dds::TRANSIENT_LOCAL_DURABILITY_QOS;
  q.history().kind = dds::KEEP_LAST_HISTORY_QOS;
  q.history().depth = 10;
  return p.publisher()->create_datawriter(p.topic(wire, type), q);
}

bool write(dds::DataWriter* w, const std::vector<uint8_t>& bytes) {
  ajar::trace::RawSample s;
  s.data = bytes.data();
  s.size = static_cast<uint32_t>(bytes.size());
  return w->write(&s);
}

std::vector<std::string> lines_starting_with(const std::string& text, char c) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line[0] == c) out.push_back(line);
  }
  return out;
}

// The line without its times (they are when each was received): topic, sequence and data.
std::string without_times(const std::string& line) {
  const auto from = line.find(",\"log_time\":");
  const auto to = line.find(",\"sequence\":");
  if (from == std::string::npos || to == std::string::npos || to < from) return line;
  return line.substr(0, from) + line.substr(to);
}

TEST(CliEcho, PrintsTheSameLineAsTraceCatAndSkipsBytesThatDoNotDecode) {
  ajar::test::domain::Claim claim(ajar::test::domain::kCliEchoDecode);
  ASSERT_TRUE(claim.ok()) << claim.error();
  const std::vector<uint8_t> good = wrench_bytes();
  const std::vector<uint8_t> truncated(good.begin(), good.begin() + 12);  // ends inside frame_id's length

  // Recorded: the good bytes as the recorder stores them (sequence 2, as on the wire below).
  const auto file = std::filesystem::temp_directory_path() / ("ajar_cli_echo_" + std::to_string(::getpid()) + ".mcap");
  {
    const ajar::trace::KnownSchema* k = ajar::trace::find_known_schema(kWrenchType);
    ASSERT_NE(k, nullptr);
    ajar::trace::McapWriter mcap(file.string());
    const uint16_t schema = mcap.add_schema(k->idl_name, "omgidl", k->idl);
    const uint16_t channel = mcap.add_channel("/cli_echo/wrench", "cdr", schema, {{"dds_type", kWrenchType}});
    mcap.write(channel, 2, 1000, 1000, good.data(), good.size());
    mcap.close();
  }
  ajar::trace::CatOptions cat_options;
  cat_options.max_array = 8;  // echo's default --max-items
  std::ostringstream cat;
  ASSERT_EQ(ajar::trace::trace_cat(file.string(), cat_options, cat), 0);
  std::filesystem::remove(file);
  const auto cat_lines = lines_starting_with(cat.str(), '{');
  ASSERT_EQ(cat_lines.size(), 1u) << cat.str();

  // Live: the truncated sample (sequence 1), then the good one (2), before echo starts.
  auto p = ajar::test::test_participant(static_cast<uint32_t>(claim.id()), "cli_echo_writer");
  dds::DataWriter* w = raw_writer(*p, "rt/cli_echo/wrench", kWrenchType);
  ASSERT_NE(w, nullptr);
  ASSERT_TRUE(write(w, truncated));
  ASSERT_TRUE(write(w, good));
  const auto r = run_command(bin("ajar") + " echo cli_echo/wrench --count 1 --wait 30 --domain " +
                                 std::to_string(claim.id()), 60);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const auto echo_lines = lines_starting_with(r.output, '{');
  ASSERT_EQ(echo_lines.size(), 1u) << r.output;
  EXPECT_EQ(without_times(echo_lines[0]), without_times(cat_lines[0])) << r.output << "\n" << cat.str();
  EXPECT_EQ(without_times(echo_lines[0]),
            "{\"topic\":\"/cli_echo/wrench\",\"sequence\":2,\"data\":"
            "{\"header\":{\"stamp\":{\"sec\":12,\"nanosec\":345},\"frame_id\":\"ft_sensor\"},"
            "\"wrench\":{\"force\":{\"x\":1.5,\"y\":0,\"z\":-9.8100000000000005},"
            "\"torque\":{\"x\":0,\"y\":0.25,\"z\":0}}}}");
  // The truncated sample: named, the decoder's error (CdrError: "CDR byte N: ..."), skipped.
  EXPECT_NE(r.output.find("rt/cli_echo/wrench: sample 1 (12 bytes) does not decode as geometry_msgs::msg::WrenchStamped: CDR byte"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("skipped"), std::string::npos) << r.output;
}

TEST(CliEcho, TypeWithoutASchemaIsRefusedNamingTheType) {
  ajar::test::domain::Claim claim(ajar::test::domain::kCliEchoUnknownType);
  ASSERT_TRUE(claim.ok()) << claim.error();
  auto p = ajar::test::test_participant(static_cast<uint32_t>(claim.id()), "cli_echo_writer");
  dds::DataWriter* w = raw_writer(*p, "rt/cli_echo/unknown", "nobody::msg::dds_::Unknown_");
  ASSERT_NE(w, nullptr);
  ASSERT_TRUE(write(w, {0, 1, 0, 0, 42, 0, 0, 0}));
  const auto r = run_command(bin("ajar") + " echo cli_echo/unknown --count 1 --wait 30 --domain " +
                                 std::to_string(claim.id()), 60);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("type 'nobody::msg::dds_::Unknown_' of 'rt/cli_echo/unknown' has no IDL schema"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("idl/msg"), std::string::npos) << r.output;  // what to do
  EXPECT_NE(r.output.find("ajar record"), std::string::npos) << r.output;
}

}  // namespace
