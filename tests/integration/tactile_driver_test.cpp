// The tactile driver as a separate process (build/bin/ajar_tactile, deployment
// data/tactile_driver.pbtxt, domain kTactileDriver): a raw device frame published on hw/tactile/raw comes out
// calibrated on tactile/frame and as features in newtons on tactile/features, with the QoS the
// deployment binds. Also: SOURCE_HARDWARE without a backend and a bad parameter stop cleanly with
// a message.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdio>

#include "ajar/TactileFeaturesPubSubTypes.h"
#include "ajar/TactileFramePubSubTypes.h"
#include "ajar/runtime/participant.hpp"
#include "device/GripperStatePubSubTypes.h"
#include "device/TactileRawPubSubTypes.h"
#include "../support/domains.hpp"
#include "../support/process.hpp"
#include "tactile_ft_sensor_child.hpp"

namespace {

using namespace std::chrono_literals;
using ajar::test::ChildProcess;
using ajar::test::Latest;

// Build and source trees: compiled in by ajar_add_gtest, overridden by AJAR_BUILD_DIR / AJAR_SOURCE_DIR.
const std::string kBuild = ajar::test::build_dir();
const std::string kSource = ajar::test::source_dir();

constexpr double kGain = 250.0 / 4095.0;
constexpr double kNewtonPerKpa = 3.8 * 3.8 * 1e-3;
std::uint16_t counts_for(double kpa) { return static_cast<std::uint16_t>(std::lround(kpa / kGain)); }
constexpr std::size_t cell(std::size_t m, std::size_t r, std::size_t c) { return m * 28 + r * 4 + c; }

ChildProcess start(const std::string& deployment, const std::string& log_name, int domain = -1) {
  std::vector<std::string> args = {kBuild + "/bin/ajar_tactile", "--deployment",
                                   kSource + "/tests/integration/data/" + deployment, "--component", "tactile"};
  if (domain >= 0) args.insert(args.end(), {"--domain", std::to_string(domain)});
  return ChildProcess(args, kBuild + "/" + log_name);
}

TEST(TactileDriver, RawFrameOnTheBusComesOutAsFeaturesInNewtons) {
  ajar::test::domain::Claim claim(ajar::test::domain::kTactileDriver);
  ASSERT_TRUE(claim.ok()) << claim.error();
  ajar::runtime::ParticipantOptions options;
  options.domain_id = ajar::test::domain::kTactileDriver;
  options.qos_file = kSource + "/deployments/qos/ajar_qos.xml";
  options.name = "tactile_driver_test";
  ajar::runtime::Participant participant(options);
  auto raw_writer = participant.make_writer<device::msg::TactileRawPubSubType>("hw/tactile/raw", "sensor");
  auto gripper_writer = participant.make_writer<device::msg::GripperStatePubSubType>("hw/gripper/state", "sensor");
  Latest<ajar::msg::TactileFeatures> features;
  Latest<ajar::msg::TactileFrame> frame;
  // Reliable reader: matches only if the driver writes with the deployment's "state" binding.
  auto features_reader = participant.make_reader<ajar::msg::TactileFeaturesPubSubType>(
      "tactile/features", "state", [&](const ajar::msg::TactileFeatures& m) { features.set(m); });
  auto frame_reader = participant.make_reader<ajar::msg::TactileFramePubSubType>(
      "tactile/frame", "sensor", [&](const ajar::msg::TactileFrame& m) { frame.set(m); });

  ChildProcess driver = start("tactile_driver.pbtxt", "tactile_driver_test.log");
  ASSERT_TRUE(driver.started());
  ASSERT_TRUE(raw_writer->wait_for_matched(1, 30s)) << driver.log();
  ASSERT_TRUE(gripper_writer->wait_for_matched(1, 10s)) << driver.log();
  ASSERT_TRUE(features_reader->wait_for_matched(1, 10s)) << driver.log();
  ASSERT_TRUE(frame_reader->wait_for_matched(1, 10s)) << driver.log();
  EXPECT_EQ(features_reader->incompatible_qos_count(), 0u);

  // Finger A upper: rows 2-3 of column 2 at 100 kPa; finger B upper: rows 1-2 of column 1;
  // finger A lower: one saturated cell; finger B lower empty. h = 40 mm.
  device::msg::TactileRaw raw;
  raw.counts()[cell(0, 2, 2)] = counts_for(100.0);
  raw.counts()[cell(0, 3, 2)] = counts_for(100.0);
  raw.counts()[cell(2, 1, 1)] = counts_for(100.0);
  raw.counts()[cell(2, 2, 1)] = counts_for(100.0);
  raw.counts()[cell(1, 6, 0)] = 4095;
  device::msg::GripperState gripper;
  gripper.width(0.04);

  // Best-effort topics: publish until both outputs of a frame processed with the gripper width
  // have arrived. tactile/frame is best effort too, so its first sample may be lost while the
  // driver's writer is still learning this reader's locators: keep publishing until it arrives.
  bool got = false;
  for (std::uint32_t seq = 1; seq <= 300 && !got; ++seq) {
    gripper_writer->publish(gripper);
    raw.sequence_number(seq);
    // A new frame every 10 ms of device time, as the device sends them (the driver drops a
    // frame stamped as the previous one: a flood, see NonsenseAndAFlood... below).
    raw.stamp().sec(12 + static_cast<int32_t>(seq / 100));
    raw.stamp().nanosec((seq % 100) * 10'000'000u + 345);
    raw_writer->publish(raw);
    got = features.wait_for(100ms, [](const ajar::msg::TactileFeatures& f) { return f.finger_distance() == 0.04; }) &&
          frame.count() > 0;
  }
  ASSERT_TRUE(got) << driver.log();

  const ajar::msg::TactileFeatures f = features.get();
  const double p = counts_for(100.0) * kGain;  // 99.99 kPa after quantisation
  EXPECT_EQ(f.header().frame_id(), "tactile");
  EXPECT_EQ(f.header().stamp().sec(), 12 + static_cast<int32_t>(f.sequence_number() / 100));  // the raw frame's stamp
  EXPECT_EQ(f.header().stamp().nanosec(), (f.sequence_number() % 100) * 10'000'000u + 345);
  const auto& a = f.modules()[0];
  EXPECT_NEAR(a.m00(), 2 * p * kNewtonPerKpa, 1e-4);  // 2.888 N
  EXPECT_NEAR(a.x_c(), 7.6, 1e-6);
  EXPECT_NEAR(a.y_c(), 9.5, 1e-6);
  EXPECT_TRUE(a.contact());
  EXPECT_TRUE(a.shape_valid());
  EXPECT_NEAR(a.eccentricity(), 1.0, 1e-9);
  const auto& b = f.modules()[2];
  EXPECT_NEAR(b.x_c(), 3.8, 1e-6);
  EXPECT_NEAR(b.y_c(), 5.7, 1e-6);
  EXPECT_EQ(f.modules()[1].saturated_cells(), 1);
  EXPECT_FALSE(f.modules()[3].contact());
  EXPECT_TRUE(f.pairs()[0].valid());
  EXPECT_NEAR(f.pairs()[0].phi(), std::atan(3.8 / 40.0), 1e-9);
  EXPECT_NEAR(f.pairs()[0].rho(), std::atan(3.8 / 40.0), 1e-9);
  EXPECT_FALSE(f.pairs()[1].valid());
  EXPECT_NEAR(f.total_force_a(), a.m00() + f.modules()[1].m00(), 1e-9);
  EXPECT_NEAR(f.total_force_b(), 2 * p * kNewtonPerKpa, 1e-4);
  for (const auto& m : f.modules()) {
    EXPECT_TRUE(std::isfinite(m.theta()) && std::isfinite(m.eccentricity()) && std::isfinite(m.x_c()));
  }

  const ajar::msg::TactileFrame fr = frame.get();
  EXPECT_NEAR(fr.pressure()[cell(0, 2, 2)], p, 1e-3);
  EXPECT_TRUE(fr.saturated()[cell(1, 6, 0)]);
  EXPECT_NEAR(fr.pressure()[cell(1, 6, 0)], 250.0, 1e-3);
  EXPECT_FLOAT_EQ(fr.cell_area(), static_cast<float>(3.8 * 3.8));

  EXPECT_EQ(driver.stop(20s), 0) << driver.log();
}

// Nonsense and a flood from the device (README "Faults"), among good frames 10 ms apart (the
// device's 100 Hz): after each, a frame with a count past the 12-bit range (5000) and one stamped
// 15 ms before it (both load finger B's lower module, which no good frame does), and nine more
// good frames stamped 1 ms apart (ten times the rate). Held: no output shows that module in
// contact and the outputs stay within 4/3 of one per 10 ms of stamps; reported: the log names each kind; no
// crash: good frames still come out and the driver stops with 0.
TEST(TactileDriver, NonsenseAndAFloodAreDroppedAndLoggedWithoutACrash) {
  constexpr int kDomain = ajar::test::domain::kTactileNonsense;
  ajar::test::domain::Claim claim(kDomain);
  ASSERT_TRUE(claim.ok()) << claim.error();
  ajar::runtime::ParticipantOptions options;
  options.domain_id = kDomain;
  options.qos_file = kSource + "/deployments/qos/ajar_qos.xml";
  options.name = "tactile_driver_test";
  ajar::runtime::Participant participant(options);
  auto raw_writer = participant.make_writer<device::msg::TactileRawPubSubType>("hw/tactile/raw", "sensor");
  std::atomic<uint64_t> outputs{0}, bad_outputs{0}, flood_outputs{0};
  Latest<ajar::msg::TactileFeatures> latest;  // its condition variable wakes the waits below on each output
  constexpr int64_t kFloodFrom = 20'000'000'000;  // [ns] device time of the first good frame among the bad ones
  auto features_reader = participant.make_reader<ajar::msg::TactileFeaturesPubSubType>(
      "tactile/features", "state", [&](const ajar::msg::TactileFeatures& f) {
        ++outputs;
        if (f.modules()[3].contact()) ++bad_outputs;
        const int64_t t = int64_t{f.header().stamp().sec()} * 1'000'000'000 + f.header().stamp().nanosec();
        if (t >= kFloodFrom) ++flood_outputs;
        latest.set(f);
      });
  ChildProcess driver = start("tactile_driver.pbtxt", "tactile_driver_nonsense_test.log", kDomain);
  ASSERT_TRUE(driver.started());
  ASSERT_TRUE(raw_writer->wait_for_matched(1, 30s)) << driver.log();
  ASSERT_TRUE(features_reader->wait_for_matched(1, 10s)) << driver.log();

  device::msg::TactileRaw good, bad;
  good.counts()[cell(0, 2, 2)] = counts_for(100.0);
  bad.counts()[cell(3, 3, 1)] = counts_for(100.0);
  bad.counts()[cell(3, 3, 2)] = counts_for(100.0);
  auto stamp = [](device::msg::TactileRaw& r, int64_t ns) {
    r.stamp().sec(static_cast<int32_t>(ns / 1'000'000'000));
    r.stamp().nanosec(static_cast<uint32_t>(ns % 1'000'000'000));
  };
  auto wait_outputs = [&](uint64_t n) { return latest.wait_for(200ms, [&](const auto&) { return outputs.load() >= n; }); };
  // Warm-up until the driver answers (the lifecycle gate drops frames before activation).
  uint32_t seq = 0;
  int64_t t = 10'000'000'000;
  for (; seq < 500 && outputs.load() == 0; t += 10'000'000) {
    good.sequence_number(++seq);
    stamp(good, t);
    raw_writer->publish(good);
    latest.wait_for(20ms, [&](const auto&) { return true; });
  }
  ASSERT_GT(outputs.load(), 0u) << driver.log();
  // 100 good frames 10 ms apart, each followed by its nonsense and its flood.
  constexpr int kGood = 100;
  t = kFloodFrom;
  for (int k = 0; k < kGood; ++k, t += 10'000'000) {
    const uint64_t before = outputs.load();
    good.sequence_number(++seq);
    stamp(good, t);
    raw_writer->publish(good);
    bad.sequence_number(++seq);
    bad.counts()[cell(3, 0, 0)] = 5000;  // past 12 bits
    stamp(bad, t + 500'000);
    raw_writer->publish(bad);
    bad.counts()[cell(3, 0, 0)] = 0;
    bad.sequence_number(++seq);
    stamp(bad, t - 15'000'000);  // before the frames just sent
    raw_writer->publish(bad);
    for (int i = 1; i <= 9; ++i) {  // the flood: good frames, ten times too many
      good.sequence_number(++seq);
      stamp(good, t + i * 1'000'000);
      raw_writer->publish(good);
    }
    wait_outputs(before + 1);
  }
  const uint64_t in_flood = flood_outputs.load();
  // Good frames go on coming out.
  const uint64_t after = outputs.load();
  for (int k = 0; k < 200 && outputs.load() < after + 10; ++k, t += 10'000'000) {
    good.sequence_number(++seq);
    stamp(good, t);
    raw_writer->publish(good);
    wait_outputs(outputs.load() + 1);
  }
  std::printf("NONSENSE tactile: %d frames at 10x the rate and %d bad ones in %d ms of stamps, %llu outputs stamped "
              "in that time, %llu showing a bad frame\n",
              kGood * 10, kGood * 2, kGood * 10, static_cast<unsigned long long>(in_flood),
              static_cast<unsigned long long>(bad_outputs.load()));
  EXPECT_EQ(bad_outputs.load(), 0u) << "a dropped frame reached tactile/features";
  EXPECT_LE(in_flood, static_cast<uint64_t>(kGood * 4 / 3 + 1)) << "more than 4/3 of one output per 10 ms of stamps";
  EXPECT_GE(in_flood, static_cast<uint64_t>(kGood / 2)) << "the good frames did not come out";
  EXPECT_GE(outputs.load(), after + 10) << "the driver stopped serving after the nonsense\n" << driver.log();
  const std::string log = driver.log();
  EXPECT_NE(log.find("past the 12-bit range"), std::string::npos) << log;
  EXPECT_NE(log.find("before the previous frame"), std::string::npos) << log;
  EXPECT_NE(log.find("comes faster than rate_hz"), std::string::npos) << log;
  EXPECT_EQ(driver.stop(20s), 0) << driver.log();
}

TEST(TactileDriver, HardwareSourceWithoutABackendStopsWithWhatToDo) {
  ajar::test::domain::Claim claim(ajar::test::domain::kTactileHardware);
  ASSERT_TRUE(claim.ok()) << claim.error();
  ChildProcess driver = start("tactile_hardware.pbtxt", "tactile_hardware_test.log");
  ASSERT_TRUE(driver.started());
  ASSERT_TRUE(driver.wait_for_exit(30s)) << driver.log();
  EXPECT_EQ(driver.exit_code(), 1) << driver.log();  // a runtime failure, not a signal
  const std::string log = driver.log();
  EXPECT_NE(log.find("no tactile device driver is configured"), std::string::npos) << log;
  EXPECT_NE(log.find("/dev/ttyACM7"), std::string::npos) << log;
  EXPECT_NE(log.find("SOURCE_BUS"), std::string::npos) << log;
}

TEST(TactileDriver, BadParameterIsAConfigurationErrorNamingTheField) {
  ajar::test::domain::Claim claim(ajar::test::domain::kTactileBadParameters);
  ASSERT_TRUE(claim.ok()) << claim.error();
  ChildProcess driver = start("tactile_bad_parameters.pbtxt", "tactile_bad_parameters_test.log");
  ASSERT_TRUE(driver.started());
  ASSERT_TRUE(driver.wait_for_exit(30s)) << driver.log();
  EXPECT_EQ(driver.exit_code(), 2) << driver.log();
  EXPECT_NE(driver.log().find("per_cell_gain has 3 values"), std::string::npos) << driver.log();
}

}  // namespace
