// The F/T driver as a separate process (build/bin/ajar_ft_sensor, deployment
// data/ft_sensor_driver.pbtxt, domain kFtSensorDriver): raw wrenches published on hw/ft/raw come out filtered
// and gravity-compensated on ft/wrench (S) and ft/wrench_world (W) for the gripper pose published
// on arm/gripper_pose; ft/tare takes the bias; a reading past the Fz range is flagged on ft/status,
// which the deployment binds to the reliable "state" profile; NaN and out-of-order samples are
// dropped and counted (domain kFtSensorNonsense). Also: SOURCE_HARDWARE without a backend stops
// cleanly with a message.
#include <gtest/gtest.h>

#include <atomic>
#include <csignal>
#include <cmath>

#include "ajar/GripperPosePubSubTypes.h"
#include "ajar/TriggerPubSubTypes.h"
#include "ajar/WrenchStatusPubSubTypes.h"
#include "ajar/runtime/participant.hpp"
#include "device/RawWrenchPubSubTypes.h"
#include "geometry_msgs/WrenchStampedPubSubTypes.h"
#include "../support/domains.hpp"
#include "../support/process.hpp"
#include "tactile_ft_sensor_child.hpp"
#include "wrench_checks.hpp"

namespace {

using namespace std::chrono_literals;
using ajar::test::ChildProcess;
using ajar::test::Latest;
using ajar::test::near;
using ajar::test::str;

// Build and source trees: compiled in by ajar_add_gtest, overridden by AJAR_BUILD_DIR / AJAR_SOURCE_DIR.
const std::string kBuild = ajar::test::build_dir();
const std::string kSource = ajar::test::source_dir();

ChildProcess start(const std::string& deployment, const std::string& log_name, int domain = -1) {
  std::vector<std::string> args = {kBuild + "/bin/ajar_ft_sensor", "--deployment",
                                   kSource + "/tests/integration/data/" + deployment, "--component", "ft_sensor"};
  if (domain >= 0) args.insert(args.end(), {"--domain", std::to_string(domain)});
  return ChildProcess(args, kBuild + "/" + log_name);
}

TEST(FtSensorDriver, RawWrenchComesOutFilteredCompensatedInSensorAndWorldFrames) {
  ajar::test::domain::Claim claim(ajar::test::domain::kFtSensorDriver);
  ASSERT_TRUE(claim.ok()) << claim.error();
  ajar::runtime::ParticipantOptions options;
  options.domain_id = ajar::test::domain::kFtSensorDriver;
  options.qos_file = kSource + "/deployments/qos/ajar_qos.xml";
  options.name = "ft_sensor_driver_test";
  ajar::runtime::Participant participant(options);
  auto raw_writer = participant.make_writer<device::msg::RawWrenchPubSubType>("hw/ft/raw", "sensor_1khz");
  auto pose_writer = participant.make_writer<ajar::msg::GripperPosePubSubType>("arm/gripper_pose", "state");
  auto tare_writer = participant.make_writer<ajar::msg::TriggerPubSubType>("ft/tare", "trigger");
  Latest<geometry_msgs::msg::WrenchStamped> wrench, world;
  Latest<ajar::msg::WrenchStatus> status;
  auto wrench_reader = participant.make_reader<geometry_msgs::msg::WrenchStampedPubSubType>(
      "ft/wrench", "sensor_1khz_owned", [&](const geometry_msgs::msg::WrenchStamped& m) { wrench.set(m); });
  auto world_reader = participant.make_reader<geometry_msgs::msg::WrenchStampedPubSubType>(
      "ft/wrench_world", "sensor_1khz_owned", [&](const geometry_msgs::msg::WrenchStamped& m) { world.set(m); });
  // Reliable reader: matches only if the driver writes with the deployment's "state" binding.
  auto status_reader = participant.make_reader<ajar::msg::WrenchStatusPubSubType>(
      "ft/status", "state", [&](const ajar::msg::WrenchStatus& m) { status.set(m); });

  ChildProcess driver = start("ft_sensor_driver.pbtxt", "ft_sensor_driver_test.log");
  ASSERT_TRUE(driver.started());
  for (const ajar::runtime::EndpointStatus* e :
       std::initializer_list<const ajar::runtime::EndpointStatus*>{raw_writer.get(), pose_writer.get(), tare_writer.get(),
                                                                   wrench_reader.get(), world_reader.get(), status_reader.get()}) {
    ASSERT_TRUE(e->wait_for_matched(1, 30s)) << driver.log();
  }
  EXPECT_EQ(status_reader->incompatible_qos_count(), 0u);

  // Gripper pointing down: R_WG = Rx(180 deg), q = (x 1, y 0, z 0, w 0); S has G's orientation.
  ajar::msg::GripperPose pose;
  pose.header().frame_id("world");
  pose.X_WG().orientation().x(1.0);
  pose.X_WG().orientation().w(0.0);
  // Published alongside the raw samples, as the arm driver does at 100 Hz: a sample that arrives
  // between matching and the driver's activation is dropped by the lifecycle gate.

  // In S (= Rx(180) of W): the 0.9 kg gripper weighs +z_S, f = (0, 0, 8.829) N, no torque about
  // S (com on z); a door pulls with 10 N along +x_W = +x_S and twists 0.5 N m about +z_W = -z_S.
  const double w = 0.9 * 9.81;
  device::msg::RawWrench raw;
  raw.force_S({10.0, 0.0, w});
  raw.torque_S({0.0, 0.0, -0.5});
  std::uint32_t seq = 0;
  auto publish_until = [&](auto&& done) {
    for (int i = 0; i < 10000; ++i) {
      raw.sequence_number(++seq);
      raw.stamp().sec(100 + seq / 1000);
      raw.stamp().nanosec((seq % 1000) * 1000000);
      raw_writer->publish(raw);
      if (seq % 10 == 1) pose_writer->publish(pose);
      if (done()) return true;
    }
    return false;
  };

  const std::array<double, 6> pull_W = {10.0, 0.0, 0.0, 0.0, 0.0, 0.5};
  ASSERT_TRUE(publish_until([&] {
    return world.wait_for(2ms, [&](const auto& m) { return near(m.wrench(), pull_W, 1e-6); });
  })) << "world " << str(world.get().wrench()) << "\n" << driver.log();
  EXPECT_EQ(world.get().header().frame_id(), "world");
  ASSERT_TRUE(publish_until([&] {
    return wrench.wait_for(2ms, [&](const auto& m) { return near(m.wrench(), {10.0, 0.0, 0.0, 0.0, 0.0, -0.5}, 1e-6); });
  })) << "sensor " << str(wrench.get().wrench()) << "\n" << driver.log();
  EXPECT_EQ(wrench.get().header().frame_id(), "ft_sensor");
  ASSERT_TRUE(publish_until([&] {
    return status.wait_for(2ms, [](const auto& s) { return s.settled() && s.gravity_compensated(); });
  })) << driver.log();
  EXPECT_FALSE(status.get().any_saturated());
  EXPECT_FALSE(status.get().tared());

  // Tare while the door pulls: the pull becomes the bias and the output goes to zero.
  ajar::msg::Trigger tare;
  tare.request("tare");
  tare_writer->publish(tare);
  ASSERT_TRUE(publish_until([&] {
    return status.wait_for(2ms, [](const auto& s) { return s.tared(); });
  })) << driver.log();
  ASSERT_TRUE(publish_until([&] {
    return world.wait_for(2ms, [&](const auto& m) { return near(m.wrench(), {0, 0, 0, 0, 0, 0}, 1e-6); });
  })) << "world after tare " << str(world.get().wrench()) << "\n" << driver.log();
  EXPECT_NEAR(status.get().bias_S()[0], 10.0, 1e-6);

  // Fz past the Mini40's 240 N range is flagged on that axis only.
  raw.force_S({10.0, 0.0, 300.0});
  ASSERT_TRUE(publish_until([&] {
    return status.wait_for(2ms, [](const auto& s) { return s.any_saturated(); });
  })) << driver.log();
  const auto s = status.get();
  EXPECT_TRUE(s.saturated()[2]);
  EXPECT_FALSE(s.saturated()[0]);
  EXPECT_FALSE(s.saturated()[5]);

  EXPECT_EQ(driver.stop(20s), 0) << driver.log();
}

// Nonsense from the device (README "Faults"): a NaN and a sample stamped before the previous one
// (carrying 500 N, past the range) among good 10 N samples. Held: no output carries them (the
// largest |F| out stays the good 10 N); flagged: ft/status counts them in rejected_samples;
// reported: the log says what was dropped; no crash: the driver still serves and stops with 0.
TEST(FtSensorDriver, NonsenseSamplesAreHeldCountedAndLoggedWithoutACrash) {
  constexpr int kDomain = ajar::test::domain::kFtSensorNonsense;
  ajar::test::domain::Claim claim(kDomain);
  ASSERT_TRUE(claim.ok()) << claim.error();
  ajar::runtime::ParticipantOptions options;
  options.domain_id = kDomain;
  options.qos_file = kSource + "/deployments/qos/ajar_qos.xml";
  options.name = "ft_sensor_driver_test";
  ajar::runtime::Participant participant(options);
  auto raw_writer = participant.make_writer<device::msg::RawWrenchPubSubType>("hw/ft/raw", "sensor_1khz");
  Latest<ajar::msg::WrenchStatus> status;
  std::atomic<double> largest{0.0};
  std::atomic<uint64_t> outputs{0};
  auto wrench_reader = participant.make_reader<geometry_msgs::msg::WrenchStampedPubSubType>(
      "ft/wrench", "sensor_1khz_owned", [&](const geometry_msgs::msg::WrenchStamped& m) {
        const auto& f = m.wrench().force();
        largest = std::max(largest.load(), std::sqrt(f.x() * f.x() + f.y() * f.y() + f.z() * f.z()));
        ++outputs;
      });
  auto status_reader = participant.make_reader<ajar::msg::WrenchStatusPubSubType>(
      "ft/status", "state", [&](const ajar::msg::WrenchStatus& m) { status.set(m); });
  ChildProcess driver = start("ft_sensor_driver.pbtxt", "ft_sensor_driver_nonsense_test.log", kDomain);
  ASSERT_TRUE(driver.started());
  for (const ajar::runtime::EndpointStatus* e : std::initializer_list<const ajar::runtime::EndpointStatus*>{
           raw_writer.get(), wrench_reader.get(), status_reader.get()}) {
    ASSERT_TRUE(e->wait_for_matched(1, 30s)) << driver.log();
  }
  device::msg::RawWrench good, bad;
  good.force_S({10.0, 0.0, 0.0});
  uint32_t ms = 0;
  auto stamp = [](device::msg::RawWrench& r, uint32_t at_ms, uint32_t extra_ns = 0) {
    r.stamp().sec(300 + at_ms / 1000);
    r.stamp().nanosec((at_ms % 1000) * 1000000 + extra_ns);
  };
  // Good samples until the driver answers (the lifecycle gate drops those before activation).
  bool answered = false;
  for (int i = 0; i < 10000 && !answered; ++i) {
    stamp(good, ++ms);
    raw_writer->publish(good);
    answered = status.wait_for(2ms, [](const auto& s) { return s.settled(); });
  }
  ASSERT_TRUE(answered) << driver.log();
  // Then each millisecond: a good sample, a NaN, and one stamped half a millisecond before the
  // good one (out of order), until ft/status has counted both kinds (best effort: some may be lost).
  bool counted = false;
  for (int i = 0; i < 2000 && !counted; ++i) {
    stamp(good, ++ms);
    raw_writer->publish(good);
    bad.force_S({std::nan(""), 0.0, 0.0});
    stamp(bad, ms, 100000);
    raw_writer->publish(bad);
    bad.force_S({500.0, 0.0, 0.0});
    stamp(bad, ms - 1, 500000);
    raw_writer->publish(bad);
    counted = status.wait_for(2ms, [](const auto& s) { return s.rejected_samples() >= 20; });
  }
  ASSERT_TRUE(counted) << "rejected_samples " << status.get().rejected_samples() << "\n" << driver.log();
  // Good samples go on coming out after the nonsense.
  const uint64_t before = outputs.load();
  for (bool out = false; !out && ms < 20000;) {
    stamp(good, ++ms);
    raw_writer->publish(good);
    out = status.wait_for(2ms, [&](const auto&) { return outputs.load() >= before + 10; });
  }
  EXPECT_GE(outputs.load(), before + 10) << driver.log();
  EXPECT_NEAR(largest.load(), 10.0, 1e-6) << "a dropped sample reached ft/wrench";
  const std::string log = driver.log();
  EXPECT_NE(log.find("dropped a raw wrench"), std::string::npos) << log;
  EXPECT_EQ(driver.stop(20s), 0) << driver.log();
}

// A flood (README "Faults"): hw/ft/raw at 10 kHz, ten times the driver's rate_hz (1000), for
// 300 ms of device time. Held: the outputs stay within 4/3 of 1 kHz (a sample closer than 0.75 ms
// to the last taken is dropped; the filters' windows count samples of that rate); flagged: ft/status counts the dropped ones in
// rejected_samples; reported: the log says the stream comes faster than rate_hz; no crash: the
// driver serves on at its rate and stops with 0. (Best effort on the loopback: the test paces
// the flood on the outputs so that what it counts was sent, not lost in a socket buffer.)
TEST(FtSensorDriver, AFloodOfTenTimesItsRateIsHeldToItsRateCountedAndLogged) {
  constexpr int kDomain = ajar::test::domain::kFtSensorFlood;
  ajar::test::domain::Claim claim(kDomain);
  ASSERT_TRUE(claim.ok()) << claim.error();
  ajar::runtime::ParticipantOptions options;
  options.domain_id = kDomain;
  options.qos_file = kSource + "/deployments/qos/ajar_qos.xml";
  options.name = "ft_sensor_driver_test";
  ajar::runtime::Participant participant(options);
  auto raw_writer = participant.make_writer<device::msg::RawWrenchPubSubType>("hw/ft/raw", "sensor_1khz");
  Latest<ajar::msg::WrenchStatus> status;
  constexpr uint64_t kFloodFrom = 2'000'000'000ull;  // [ns] of device time: the flood's first stamp, after the warm-up
  std::atomic<uint64_t> flood_outputs{0}, outputs{0};
  auto wrench_reader = participant.make_reader<geometry_msgs::msg::WrenchStampedPubSubType>(
      "ft/wrench", "sensor_1khz_owned", [&](const geometry_msgs::msg::WrenchStamped& m) {
        const uint64_t t = static_cast<uint64_t>(m.header().stamp().sec()) * 1'000'000'000ull + m.header().stamp().nanosec();
        ++outputs;
        if (t >= 300'000'000'000ull + kFloodFrom) ++flood_outputs;
      });
  auto status_reader = participant.make_reader<ajar::msg::WrenchStatusPubSubType>(
      "ft/status", "state", [&](const ajar::msg::WrenchStatus& m) { status.set(m); });
  ChildProcess driver = start("ft_sensor_driver.pbtxt", "ft_sensor_driver_flood_test.log", kDomain);
  ASSERT_TRUE(driver.started());
  for (const ajar::runtime::EndpointStatus* e : std::initializer_list<const ajar::runtime::EndpointStatus*>{
           raw_writer.get(), wrench_reader.get(), status_reader.get()}) {
    ASSERT_TRUE(e->wait_for_matched(1, 30s)) << driver.log();
  }
  device::msg::RawWrench good;
  good.force_S({10.0, 0.0, 0.0});
  auto stamp = [](device::msg::RawWrench& r, uint64_t at_ns) {
    const uint64_t t = 300'000'000'000ull + at_ns;
    r.stamp().sec(static_cast<int32_t>(t / 1'000'000'000ull));
    r.stamp().nanosec(static_cast<uint32_t>(t % 1'000'000'000ull));
  };
  // Warm-up at 1 kHz until the driver answers (the lifecycle gate drops samples before activation).
  bool answered = false;
  for (uint64_t ms = 1; ms < 1900 && !answered; ++ms) {
    stamp(good, ms * 1'000'000ull);
    raw_writer->publish(good);
    answered = status.wait_for(2ms, [](const auto& s) { return s.settled(); });
  }
  ASSERT_TRUE(answered) << driver.log();
  const uint32_t rejected_before = status.get().rejected_samples();
  // The flood: ten samples per millisecond of stamps, each millisecond's ten published together;
  // the next millisecond once the driver has answered this one (or after 20 ms).
  constexpr int kFloodMs = 300, kPerMs = 10;
  for (int ms = 0; ms < kFloodMs; ++ms) {
    for (int k = 0; k < kPerMs; ++k) {
      stamp(good, kFloodFrom + static_cast<uint64_t>(ms) * 1'000'000ull + static_cast<uint64_t>(k) * 100'000ull);
      raw_writer->publish(good);
    }
    status.wait_for(20ms, [&](const auto&) { return flood_outputs.load() >= static_cast<uint64_t>(ms * 5 / 4); });
  }
  // Its rate again: the driver serves on.
  const uint64_t after_flood = outputs.load();
  bool serving = false;
  for (int ms = kFloodMs; ms < kFloodMs + 2000 && !serving; ++ms) {
    stamp(good, kFloodFrom + static_cast<uint64_t>(ms) * 1'000'000ull);
    raw_writer->publish(good);
    serving = status.wait_for(2ms, [&](const auto&) { return outputs.load() >= after_flood + 20; });
  }
  const uint64_t in_flood = flood_outputs.load() - (outputs.load() - after_flood);
  const uint32_t rejected = status.get().rejected_samples() - rejected_before;
  std::printf("FLOOD ft_sensor: %d samples sent in %d ms of stamps, %llu outputs stamped in it, %u rejected\n",
              kFloodMs * kPerMs, kFloodMs, static_cast<unsigned long long>(in_flood), rejected);
  EXPECT_TRUE(serving) << "the driver did not serve on after the flood\n" << driver.log();
  EXPECT_LE(in_flood, static_cast<uint64_t>(kFloodMs * 4 / 3 + 1)) << "the flood came out: more than 4/3 of the rate";
  EXPECT_GE(in_flood, static_cast<uint64_t>(kFloodMs / 2)) << "the driver's rate fell under the flood";
  EXPECT_GE(rejected, static_cast<uint32_t>(kFloodMs * kPerMs / 2)) << "ft/status did not count the dropped samples";
  const std::string log = driver.log();
  EXPECT_NE(log.find("comes faster than rate_hz"), std::string::npos) << log;
  EXPECT_EQ(driver.stop(20s), 0) << driver.log();
}

// One domain, one run after another, the way e2e cases and repeated launches reuse domains: the
// driver once segfaulted when a domain was used again. Each run has a new test participant and a
// new driver; the first two drivers are killed with SIGKILL (their shared-memory segments and
// data-sharing pools stay behind, as after a crash), the last is stopped cleanly. Every run must
// filter samples and the clean stop must exit 0.
TEST(FtSensorDriver, ServesEveryRunOnADomainReusedAfterKilledRuns) {
  const int domain = ajar::test::domain::kFtSensorReuse;
  ajar::test::domain::Claim claim(domain);
  ASSERT_TRUE(claim.ok()) << claim.error();
  constexpr int kRuns = 3;
  for (int run = 0; run < kRuns; ++run) {
    SCOPED_TRACE("run " + std::to_string(run + 1) + " of " + std::to_string(kRuns));
    ajar::runtime::ParticipantOptions options;
    options.domain_id = domain;
    options.qos_file = kSource + "/deployments/qos/ajar_qos.xml";
    options.name = "ft_sensor_reuse_test";
    ajar::runtime::Participant participant(options);
    auto raw_writer = participant.make_writer<device::msg::RawWrenchPubSubType>("hw/ft/raw", "sensor_1khz");
    auto pose_writer = participant.make_writer<ajar::msg::GripperPosePubSubType>("arm/gripper_pose", "state");
    Latest<geometry_msgs::msg::WrenchStamped> world;
    auto world_reader = participant.make_reader<geometry_msgs::msg::WrenchStampedPubSubType>(
        "ft/wrench_world", "sensor_1khz_owned", [&](const geometry_msgs::msg::WrenchStamped& m) { world.set(m); });
    ChildProcess driver = start("ft_sensor_driver.pbtxt", "ft_sensor_reuse_test_" + std::to_string(run) + ".log", domain);
    ASSERT_TRUE(driver.started());
    ASSERT_TRUE(raw_writer->wait_for_matched(1, 30s)) << driver.log();
    ASSERT_TRUE(pose_writer->wait_for_matched(1, 30s)) << driver.log();
    ASSERT_TRUE(world_reader->wait_for_matched(1, 30s)) << driver.log();
    // The first test's pose and gripper weight: a pull of 5 + run N along +x_S comes out on +x_W,
    // a figure that tells this run's samples from a stale run's.
    ajar::msg::GripperPose pose;
    pose.header().frame_id("world");
    pose.X_WG().orientation().x(1.0);
    pose.X_WG().orientation().w(0.0);
    device::msg::RawWrench raw;
    raw.force_S({5.0 + run, 0.0, 0.9 * 9.81});
    bool through = false;
    for (std::uint32_t seq = 1; seq <= 10000 && !through; ++seq) {
      raw.sequence_number(seq);
      raw.stamp().sec(200 + seq / 1000);
      raw.stamp().nanosec((seq % 1000) * 1000000);
      raw_writer->publish(raw);
      if (seq % 10 == 1) pose_writer->publish(pose);
      through = world.wait_for(2ms, [&](const auto& m) { return std::fabs(m.wrench().force().x() - (5.0 + run)) < 1e-6; });
    }
    ASSERT_TRUE(through) << "run " << run + 1 << ": no filtered sample of this run\n" << driver.log();
    if (run + 1 < kRuns) {
      EXPECT_EQ(driver.kill_now(20s), -SIGKILL) << driver.log();
    } else {
      EXPECT_EQ(driver.stop(20s), 0) << driver.log();
    }
  }
}

TEST(FtSensorDriver, HardwareSourceWithoutABackendStopsWithWhatToDo) {
  ajar::test::domain::Claim claim(ajar::test::domain::kFtSensorHardware);
  ASSERT_TRUE(claim.ok()) << claim.error();
  ChildProcess driver = start("ft_sensor_hardware.pbtxt", "ft_sensor_hardware_test.log");
  ASSERT_TRUE(driver.started());
  ASSERT_TRUE(driver.wait_for_exit(30s)) << driver.log();
  EXPECT_EQ(driver.exit_code(), 1) << driver.log();
  const std::string log = driver.log();
  EXPECT_NE(log.find("no force-torque device driver is configured"), std::string::npos) << log;
  EXPECT_NE(log.find("can0"), std::string::npos) << log;
  EXPECT_NE(log.find("SOURCE_BUS"), std::string::npos) << log;
}

}  // namespace
