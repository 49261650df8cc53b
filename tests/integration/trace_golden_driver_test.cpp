// Golden-trace tests of the drivers (issue 5): each shipped trace (hw_emulators/traces/*.mcap,
// recorded from the emulated world by ajar_trace_world) holds the raw device samples AND the
// outputs the drivers published from them in that run. Here the REAL driver binary (ajar_tactile,
// ajar_ft_sensor) runs as a separate process with a deployment; the test replays the trace's
// recorded inputs into it through the Player (rate 0, every channel reliable) and compares what
// the driver publishes with the recorded outputs, sample by sample, matched by header stamp (the
// drivers stamp each output with its raw sample's stamp, sim time of the recorded run).
//
//   tactile:   in hw/tactile/raw, hw/gripper/state   out tactile/frame, tactile/features
//   ft_sensor: in hw/ft/raw, arm/gripper_pose        out ft/wrench, ft/wrench_world, ft/status
//              (parameters of the recording: tare_on_start)
//
// Replay is in stamp order (sim time of the golden run: golden::retime_inputs) and in lockstep
// with the driver: after each raw sample the player waits for its output, after each width/pose
// sample for the driver's acknowledgement, so every raw sample meets the width or pose stamped
// before it, on any machine load.
//
// Tolerances (trace_golden_compare.hpp, per field): what is a pure function of one raw sample must
// agree to 1e-3 kPa (pressure) and 1e-6 (+1e-6 relative) for the pad moments, totals and force
// difference; flags and counts exactly. What also depends on the second input gets: finger
// distance 2e-3 m and phi/rho 0.02 rad (a width update meets a raw sample one frame apart), wrench
// and bias 0.05 N / 5e-3 N m (the pose a raw sample meets can be one 10 ms pose update apart: the
// 9 N gripper weight turns by far less than that; the tare averages a window that can start one
// sample apart), pose_age 0.1 s (a timing diagnostic). F/T wrenches are compared where the
// recorded and replayed ft/status say the same pose was used (pose_age equal): the golden run's
// driver sometimes met a pose late (its two readers run on their own threads on a loaded
// machine), which no replay can know; at most 35 % of the samples may be left out so (measured per trace:
// door 29 %, drawer 20 %, slip 32 %, locked 22 %; the same on every replay: a property of the
// recorded run). The traces hold the F/T outputs at 100 Hz (golden_sampling.hpp): those are compared. The same holds for ft/status (its pose_age, tare and bias follow the pose). Counts: at
// least 99 % of the recorded outputs whose raw sample the trace holds are found in the replay, and
// at most 1 % of the compared ones exceed a tolerance (the first ~20 ms, before the first pose,
// can differ in when the pose arrived). Measured on the shipped traces: tactile/frame bitwise equal, the rest see the
// per-field counts printed by the test (GOLDEN lines).
//
// AJAR_REGENERATE_GOLDEN=1 writes the replayed outputs into the trace in place of the recorded
// ones (inputs and everything else kept), for a driver change that is meant to change outputs.
// Run then with -j1: the two drivers' tests of one trace rewrite the same file.
// One domain per trace and driver (tests/support/domains.hpp: kTraceGoldenFirst, kTraceGoldenCount); no sleeps: every wait is on a condition.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <vector>

#include <gtest/gtest.h>

#include "../support/domains.hpp"
#include "../support/process.hpp"
#include "ajar/GripperPosePubSubTypes.h"
#include "ajar/TactileFeaturesPubSubTypes.h"
#include "ajar/TactileFramePubSubTypes.h"
#include "ajar/WrenchStatusPubSubTypes.h"
#include "ajar/runtime/participant.hpp"
#include "ajar/trace/mcap_reader.hpp"
#include "ajar/trace/mcap_writer.hpp"
#include "ajar/trace/player.hpp"
#include "geometry_msgs/WrenchStampedPubSubTypes.h"
#include "tactile_ft_sensor_child.hpp"
#include "trace_golden_compare.hpp"

namespace {

using namespace std::chrono_literals;
using ajar::test::bin;
using ajar::test::source_dir;
namespace tr = ajar::trace;
namespace golden = ajar::trace::golden;

struct Case {
  std::string trace;   // stem under hw_emulators/traces/
  std::string driver;  // tactile, ft_sensor
  int domain;
};

struct DriverSpec {
  std::vector<std::string> inputs;   // channel topics replayed into the driver; the first is the raw one
  std::vector<std::string> bound;    // the driver's input topics, bound to the "golden" profile
  std::vector<std::string> outputs;  // its output topics, bound to "golden_out" (transient local)
  std::string parameters;            // as in the recording's deployment (ajar_trace_world)
};

DriverSpec spec_of(const std::string& driver) {
  if (driver == "tactile") {
    return {{"/hw/tactile/raw", "/hw/gripper/state"},
            {"hw/tactile/raw", "hw/gripper/state"},
            {"tactile/frame", "tactile/features"},
            "tactile { }"};
  }
  return {{"/hw/ft/raw", "/arm/gripper_pose"},
          {"hw/ft/raw", "arm/gripper_pose", "ft/tare"},
          {"ft/wrench", "ft/wrench_world", "ft/status"},
          "ft_sensor { tare_on_start: true }"};
}

// AJAR_GOLDEN_TRACES=DIR takes the traces from DIR (a fresh ajar_trace_world run) instead.
std::string trace_path(const Case& c) {
  const char* dir = std::getenv("AJAR_GOLDEN_TRACES");
  return (dir ? std::string(dir) : source_dir() + "/hw_emulators/traces") + "/" + c.trace + ".mcap";
}

class GoldenDriverTest : public ::testing::TestWithParam<Case> {
 protected:
  void SetUp() override {
    const Case& c = GetParam();
    ASSERT_GE(c.domain, ajar::test::domain::kTraceGoldenFirst);
    ASSERT_LT(c.domain, ajar::test::domain::kTraceGoldenFirst + ajar::test::domain::kTraceGoldenCount);
    claim_ = std::make_unique<ajar::test::domain::Claim>(c.domain);
    ASSERT_TRUE(claim_->ok()) << claim_->error();
    spec_ = spec_of(c.driver);
    ASSERT_TRUE(std::filesystem::exists(trace_path(c))) << trace_path(c) << " missing (hw_emulators/traces/regenerate.sh)";
    trace_ = std::make_unique<tr::McapReader>(trace_path(c));
    deployment_ = testing::TempDir() + "ajar_golden_" + c.trace + "_" + c.driver + ".pbtxt";
    std::ofstream f(deployment_);
    f << "name: \"golden_" << c.driver << "\"\ndomain_id: " << c.domain << "\n"
      << "qos_file: \"" << std::filesystem::absolute(source_dir()).string() << "/tests/integration/trace_golden_qos.xml\"\n"
      << "components {\n  name: \"" << c.driver << "\"\n  kind: \"" << c.driver << "\"\n  source: SOURCE_BUS\n";
    for (const auto& t : spec_.bound) f << "  topics { name: \"" << t << "\" qos_profile: \"golden\" }\n";
    for (const auto& t : spec_.outputs) f << "  topics { name: \"" << t << "\" qos_profile: \"golden_out\" }\n";
    f << "  " << spec_.parameters << "\n}\n";
    f.close();

    ajar::runtime::ParticipantOptions po;
    po.domain_id = static_cast<uint32_t>(c.domain);
    po.qos_file = source_dir() + "/tests/integration/trace_golden_qos.xml";
    po.name = "golden_outputs";
    outputs_participant_ = std::make_unique<ajar::runtime::Participant>(po);
    po.name = "golden_player";
    player_participant_ = std::make_unique<ajar::runtime::Participant>(po);  // raw types only
    make_output_readers(c.driver);
    driver_ = std::make_unique<ajar::test::ChildProcess>(
        std::vector<std::string>{bin("ajar_" + c.driver), "--deployment", deployment_, "--component", c.driver},
        testing::TempDir() + "ajar_golden_" + c.trace + "_" + c.driver + ".log");
    ASSERT_TRUE(driver_->started());
  }

  // Stop the driver, then drop every DDS entity while the state their callbacks fill still exists.
  void TearDown() override {
    if (driver_) driver_->stop(10s);
    driver_.reset();
    player_.reset();
    inputs_.reset();
    readers_.clear();
    outputs_participant_.reset();
    player_participant_.reset();
    std::filesystem::remove(deployment_);
  }

  template <class PubSubT>
  void reader_on(const std::string& topic) {
    readers_.push_back(outputs_participant_->make_reader<PubSubT>(
        topic, "golden_out", [this, topic](const typename PubSubT::type& m) { got_.add("/" + topic, m); }));
  }

  void make_output_readers(const std::string& driver) {
    if (driver == "tactile") {
      reader_on<ajar::msg::TactileFramePubSubType>("tactile/frame");
      reader_on<ajar::msg::TactileFeaturesPubSubType>("tactile/features");
    } else {
      reader_on<geometry_msgs::msg::WrenchStampedPubSubType>("ft/wrench");
      reader_on<geometry_msgs::msg::WrenchStampedPubSubType>("ft/wrench_world");
      reader_on<ajar::msg::WrenchStatusPubSubType>("ft/status");
    }
  }

  // The driver's topics the trace recorded outputs on, with their expected samples.
  std::vector<std::string> output_topics() const {
    return GetParam().driver == "tactile" ? std::vector<std::string>{"/tactile/frame", "/tactile/features"}
                                          : std::vector<std::string>{"/ft/wrench", "/ft/wrench_world", "/ft/status"};
  }

  // The domain's claim, then the state the callbacks fill: declared before the entities (destroyed
  // after them).
  std::unique_ptr<ajar::test::domain::Claim> claim_;
  golden::Received got_;
  DriverSpec spec_;
  std::string deployment_;
  std::unique_ptr<tr::McapReader> trace_;
  std::unique_ptr<tr::McapReader> inputs_;  // the inputs in stamp order (golden::retime_inputs)
  std::unique_ptr<ajar::runtime::Participant> outputs_participant_;
  std::unique_ptr<ajar::runtime::Participant> player_participant_;
  std::vector<std::shared_ptr<ajar::runtime::ReaderBase>> readers_;
  std::unique_ptr<tr::Player> player_;
  std::unique_ptr<ajar::test::ChildProcess> driver_;
};

TEST_P(GoldenDriverTest, ReplayedInputsGiveTheRecordedOutputs) {
  const Case& c = GetParam();
  tr::PlayOptions o;
  o.rate = 0;
  o.reliable = true;
  for (const auto& t : spec_.inputs) o.topics.insert(t);
  // Lockstep replay: after a raw sample, wait for its output; after a sample of the second input
  // (width, pose), wait until the driver acknowledged it. So every raw sample meets the width or
  // pose recorded before it, as in the recorded run, however fast or loaded the machine is.
  const std::string raw = spec_.inputs.front();
  const std::string first = output_topics().front();  // one output per raw sample (tactile/frame, ft/wrench)
  std::map<uint64_t, size_t> raw_index;  // raw stamp -> its position in the replay (filled below)
  size_t raw_sent = 0;
  size_t warmup = 0;  // raw samples the driver took before its first output (F/T: filter windows)
  bool outputs_started = false;
  size_t stalls = 0;
  o.after_write = [&](const std::string& topic) {
    if (topic == raw) {
      ++raw_sent;
      if (!outputs_started) {
        // Until the first output is seen (the driver's writer may find the test's reader after
        // it wrote: transient local brings those later), pace on acknowledgements; the first
        // output's stamp then says how many raw samples came before it.
        if (!player_->wait_for_acknowledgments(topic, 5s)) ++stalls;
        const std::vector<golden::Flat> seen = got_.samples(first);
        if (!seen.empty()) {
          outputs_started = true;
          auto it = raw_index.find(seen.front().stamp_ns);
          warmup = it == raw_index.end() ? 0 : it->second;
        }
      } else if (!got_.wait_for_count(first, raw_sent - warmup, 5s)) {
        ++stalls;
      }
    } else if (!player_->wait_for_acknowledgments(topic, 5s)) {
      ++stalls;
    }
  };
  const std::string inputs_path = testing::TempDir() + "ajar_golden_" + c.trace + "_" + c.driver + "_inputs.mcap";
  golden::retime_inputs(*trace_, spec_.inputs, inputs_path);
  inputs_ = std::make_unique<tr::McapReader>(inputs_path);
  std::filesystem::remove(inputs_path);  // the map stays valid
  {
    tr::MessageFilter rf;
    rf.topics = {raw};
    auto cur = inputs_->messages(rf);
    tr::MessageView v;
    for (size_t i = 0; cur.next(v); ++i) raw_index.emplace(golden::raw_stamp_ns(v.data, v.size), i);
  }
  player_ = std::make_unique<tr::Player>(*player_participant_, *inputs_, o);
  ASSERT_EQ(player_->topics().size(), spec_.inputs.size()) << c.trace << " lacks an input of " << c.driver;
  ASSERT_TRUE(player_->wait_for_readers(20s)) << "the driver did not subscribe to its inputs:\n" << driver_->log();
  for (const auto& r : readers_) ASSERT_TRUE(r->wait_for_matched(1, 20s)) << r->topic() << " has no writer:\n" << driver_->log();

  std::atomic<bool> stop{false};
  const tr::PlayStats played = player_->run(stop);
  const uint64_t raw_count = played.messages_per_topic.at(raw);
  ASSERT_GT(raw_count, 100u);
  ASSERT_TRUE(outputs_started) << "no output on " << first << ":\n" << driver_->log();
  EXPECT_LT(warmup, 100u) << "raw samples before the first output";
  ASSERT_TRUE(got_.wait_for_count(first, raw_count - warmup, 60s))
      << "the driver published " << got_.count(first) << " of " << raw_count - warmup << " outputs on " << first
      << ":\n" << driver_->log();
  EXPECT_EQ(stalls, 0u) << "replay waits that timed out (5 s each)";
  std::printf("GOLDEN %s %s: replayed %llu messages in %.1f s (%zu raw samples before the first output)\n",
              c.trace.c_str(), c.driver.c_str(), static_cast<unsigned long long>(played.messages), played.seconds, warmup);

  // Expected: the recorded outputs of raw samples the trace holds (the golden run's recorder took
  // best-effort samples; the driver may have processed a raw sample the recorder missed).
  std::map<std::string, golden::Expected> expected =
      golden::expected_outputs(*trace_, output_topics(), golden::raw_stamps(*trace_, raw));
  if (std::getenv("AJAR_REGENERATE_GOLDEN") && std::string(std::getenv("AJAR_REGENERATE_GOLDEN")) == "1") {
    driver_->stop(10s);
    golden::rewrite_outputs(trace_path(c), *trace_, spec_.inputs.front(), got_, output_topics());
    GTEST_SKIP() << "AJAR_REGENERATE_GOLDEN=1: rewrote the outputs of " << trace_path(c);
  }
  std::set<uint64_t> same_pose;
  if (c.driver == "ft_sensor") same_pose = golden::same_pose_stamps(expected["/ft/status"], got_);
  for (const auto& topic : output_topics()) {
    const bool pose_dependent = c.driver == "ft_sensor";  // wrenches, and the status's pose, tare, bias
    const golden::Report r = golden::compare(topic, expected[topic], got_, pose_dependent ? &same_pose : nullptr);
    std::printf("GOLDEN %s %s %s: recorded %zu, matched %zu, other pose %zu, over tolerance %zu (fields:%s), worst %s\n",
                c.trace.c_str(), c.driver.c_str(), topic.c_str(), r.recorded, r.matched, r.other_input, r.over,
                r.over_fields().c_str(), r.worst.c_str());
    ASSERT_GT(r.recorded, 50u) << topic << ": the trace holds too few outputs to compare";
    EXPECT_LE(r.other_input, r.recorded * 35 / 100) << topic << ": too many samples computed from another pose";
    EXPECT_GE(r.matched, (r.recorded - r.other_input) * 99 / 100) << topic << ": recorded outputs missing from the replay";
    EXPECT_LE(r.over, r.matched / 100) << topic << ": over tolerance, worst " << r.worst;
  }
}

constexpr int kD = ajar::test::domain::kTraceGoldenFirst;
static_assert(ajar::test::domain::kTraceGoldenCount == 8, "one domain per case below");
INSTANTIATE_TEST_SUITE_P(Traces, GoldenDriverTest,
                         ::testing::Values(Case{"door", "tactile", kD}, Case{"door", "ft_sensor", kD + 1},
                                           Case{"drawer", "tactile", kD + 2}, Case{"drawer", "ft_sensor", kD + 3},
                                           Case{"slip", "tactile", kD + 4}, Case{"slip", "ft_sensor", kD + 5},
                                           Case{"locked", "tactile", kD + 6}, Case{"locked", "ft_sensor", kD + 7}),
                         [](const ::testing::TestParamInfo<Case>& i) { return i.param.trace + "_" + i.param.driver; });

}  // namespace
