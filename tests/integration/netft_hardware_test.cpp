// The F/T driver's hardware path end to end: build/bin/ajar_ft_sensor with source SOURCE_HARDWARE
// and hardware_device "netft://127.0.0.1:PORT" against build/bin/ajar_netft_emulator (an emulated
// ATI Net F/T box, RDT over UDP on loopback), deployment data/netft_hardware.pbtxt, each case on
// its own domain (kNetFtValues, kNetFtLossy, kNetFtSilent):
// - values: raw wrenches the test publishes on hw/ft/raw go through the box as counts (1000
//   counts/N, 2000 counts/N m) and come out on ft/wrench in N and N m, rounded to whole counts;
// - lost packets: the box drops every 10th record; the driver reports one lost in ten and keeps
//   publishing the right values;
// - silent device: the box streams a shipped trace, falls silent for 1 s, then comes back as a
//   rebooted box. The driver reports the silence, publishes nothing meanwhile (a sensor_1khz
//   reader of ft/wrench misses its deadline: what makes the planner hold the arm), asks again,
//   publishes again, and exits cleanly.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <condition_variable>
#include <mutex>
#include <regex>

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

const std::string kBuild = ajar::test::build_dir();
const std::string kSource = ajar::test::source_dir();

ChildProcess start(const std::string& binary, const std::string& component, int domain) {
  return ChildProcess({kBuild + "/bin/" + binary, "--deployment", kSource + "/tests/integration/data/netft_hardware.pbtxt",
                       "--component", component, "--domain", std::to_string(domain)},
                      kBuild + "/netft_hardware_test_" + component + ".log");
}

ajar::runtime::ParticipantOptions options_for(int domain) {
  ajar::runtime::ParticipantOptions options;
  options.domain_id = domain;
  options.qos_file = kSource + "/deployments/qos/ajar_qos.xml";
  options.name = "netft_hardware_test";
  return options;
}

// The log of a child gains a line: the file is read again every 20 ms until `pattern` is found.
bool wait_for_log(const ChildProcess& child, const std::regex& pattern, std::chrono::milliseconds timeout,
                  std::smatch* match = nullptr, std::string* text = nullptr) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  std::mutex m;
  std::condition_variable never;
  for (;;) {
    std::string log = child.log();
    std::smatch found;
    if (std::regex_search(log, found, pattern)) {
      if (match && text) {
        *text = std::move(log);
        std::regex_search(*text, *match, pattern);  // the match must point into the kept string
      }
      return true;
    }
    if (std::chrono::steady_clock::now() > until) return false;
    std::unique_lock<std::mutex> lock(m);
    never.wait_for(lock, 20ms);
  }
}

// Fx Fy Fz [N] Tx Ty Tz [N m] chosen so that Fx is not a whole number of counts (12345.6 at
// 1000 counts/N): the driver must give 12.346 N, what the box's counts say.
const std::array<double, 6> kPublished = {12.3456, -3.25, 40.0, 0.5, -0.25, 1.125};
const std::array<double, 6> kExpected = {12.346, -3.25, 40.0, 0.5, -0.25, 1.125};

// The test plays the emulated world: raw wrenches on hw/ft/raw into the box, ft/wrench out of
// the driver. `done` is checked after every sample; false after 30 s.
struct BusRig {
  explicit BusRig(int domain) : participant(options_for(domain)) {
    raw_writer = participant.make_writer<device::msg::RawWrenchPubSubType>("hw/ft/raw", "sensor_1khz");
    reader = participant.make_reader<geometry_msgs::msg::WrenchStampedPubSubType>(
        "ft/wrench", "sensor_1khz_owned", [this](const geometry_msgs::msg::WrenchStamped& m) { wrench.set(m); });
  }
  template <class Done>
  bool publish_until(Done&& done) {
    device::msg::RawWrench raw;
    raw.force_S({kPublished[0], kPublished[1], kPublished[2]});
    raw.torque_S({kPublished[3], kPublished[4], kPublished[5]});
    const auto until = std::chrono::steady_clock::now() + 30s;
    while (std::chrono::steady_clock::now() < until) {
      raw.sequence_number(++seq);
      raw_writer->publish(raw);
      if (done()) return true;
    }
    return false;
  }
  ajar::runtime::Participant participant;
  std::shared_ptr<ajar::runtime::Writer<device::msg::RawWrenchPubSubType>> raw_writer;
  std::shared_ptr<ajar::runtime::Reader<geometry_msgs::msg::WrenchStampedPubSubType>> reader;
  Latest<geometry_msgs::msg::WrenchStamped> wrench;
  std::uint32_t seq = 0;
};

TEST(NetFtHardware, RawWrenchThroughTheBoxComesOutInNewtonsFromTheCounts) {
  ajar::test::domain::Claim claim(ajar::test::domain::kNetFtValues);
  ASSERT_TRUE(claim.ok()) << claim.error();
  BusRig rig(ajar::test::domain::kNetFtValues);
  ChildProcess box = start("ajar_netft_emulator", "netft_box", ajar::test::domain::kNetFtValues);
  ASSERT_TRUE(box.started());
  // The box binds its port before it subscribes: once matched, it answers the driver's request.
  ASSERT_TRUE(rig.raw_writer->wait_for_matched(1, 30s)) << box.log();
  ChildProcess driver = start("ajar_ft_sensor", "ft_sensor", ajar::test::domain::kNetFtValues);
  ASSERT_TRUE(driver.started());
  ASSERT_TRUE(rig.reader->wait_for_matched(1, 30s)) << driver.log();

  ASSERT_TRUE(rig.publish_until([&] {
    return rig.wrench.wait_for(2ms, [](const auto& m) { return near(m.wrench(), kExpected, 1e-9); });
  })) << "ft/wrench " << str(rig.wrench.get().wrench()) << "\n" << driver.log() << box.log();
  const auto w = rig.wrench.get();
  EXPECT_EQ(w.header().frame_id(), "ft_sensor");
  EXPECT_TRUE(w.header().stamp().sec() != 0 || w.header().stamp().nanosec() != 0);  // the node's clock
  EXPECT_EQ(driver.log().find("lost"), std::string::npos) << driver.log();

  EXPECT_EQ(driver.stop(20s), 0) << driver.log();
  EXPECT_EQ(box.stop(20s), 0) << box.log();
  // The driver said "stop" on its way out.
  EXPECT_NE(box.log().find("idle;"), std::string::npos) << box.log();
}

TEST(NetFtHardware, LostPacketsAreCountedAndReportedWhileTheValuesStayRight) {
  ajar::test::domain::Claim claim(ajar::test::domain::kNetFtLossy);
  ASSERT_TRUE(claim.ok()) << claim.error();
  BusRig rig(ajar::test::domain::kNetFtLossy);
  ChildProcess box = start("ajar_netft_emulator", "netft_box_lossy", ajar::test::domain::kNetFtLossy);
  ASSERT_TRUE(box.started());
  ASSERT_TRUE(rig.raw_writer->wait_for_matched(1, 30s)) << box.log();
  ChildProcess driver = start("ajar_ft_sensor", "ft_sensor_lossy", ajar::test::domain::kNetFtLossy);
  ASSERT_TRUE(driver.started());
  ASSERT_TRUE(rig.reader->wait_for_matched(1, 30s)) << driver.log();

  // The driver reports losses once a second: publish until a report is in its log, each sample
  // after the driver's output for the one before (or 20 ms, for a record the box dropped).
  const std::regex report(R"(lost since start: (\d+) of (\d+) sent)");
  int n = 0;
  builtin_interfaces::msg::Time last{};
  ASSERT_TRUE(rig.publish_until([&] {
    if (rig.wrench.wait_for(20ms, [&](const auto& m) { return m.header().stamp() != last; })) {
      last = rig.wrench.get().header().stamp();
    }
    return ++n % 50 == 0 && wait_for_log(driver, report, 0ms);
  })) << driver.log() << box.log();
  std::smatch m;
  std::string log;
  ASSERT_TRUE(wait_for_log(driver, report, 0ms, &m, &log));
  const long lost = std::stol(m[1]);
  const long sent = std::stol(m[2]);
  // Records 10, 20, ... never arrive: one in ten of those the box numbered up to the latest
  // received (which may be just before a dropped one: floor, or one short of it).
  EXPECT_GE(sent, 100) << log;
  EXPECT_EQ(log.find("silent, no sample"), std::string::npos) << "a silence restarts the count\n" << log;
  EXPECT_GE(lost, sent / 10 - 1) << log;
  EXPECT_LE(lost, sent / 10) << log;
  EXPECT_TRUE(near(rig.wrench.get().wrench(), kExpected, 1e-9)) << str(rig.wrench.get().wrench());

  EXPECT_EQ(driver.stop(20s), 0) << driver.log();
  EXPECT_EQ(box.stop(20s), 0) << box.log();
  EXPECT_NE(box.log().find(" dropped"), std::string::npos) << box.log();
}

// Counts ft/wrench samples and the reader's missed deadlines after the first sample.
struct WrenchWatch {
  std::mutex mutex;
  std::condition_variable cv;
  std::uint64_t samples = 0, missed = 0, samples_at_first_miss = 0;
  void sample() {
    std::lock_guard<std::mutex> lock(mutex);
    ++samples;
    cv.notify_all();
  }
  void deadline_missed() {
    std::lock_guard<std::mutex> lock(mutex);
    if (samples == 0) return;  // before the stream began
    if (missed++ == 0) samples_at_first_miss = samples;
    cv.notify_all();
  }
  template <class Pred>
  bool wait(std::chrono::milliseconds timeout, Pred pred) {
    std::unique_lock<std::mutex> lock(mutex);
    return cv.wait_for(lock, timeout, [&] { return pred(*this); });
  }
};

TEST(NetFtHardware, ASilentBoxIsReportedStopsTheOutputsAndIsAskedAgainUntilItStreams) {
  ajar::test::domain::Claim claim(ajar::test::domain::kNetFtSilent);
  ASSERT_TRUE(claim.ok()) << claim.error();
  ajar::runtime::Participant participant(options_for(ajar::test::domain::kNetFtSilent));
  WrenchWatch watch;
  auto reader = participant.make_reader<geometry_msgs::msg::WrenchStampedPubSubType>(
      "ft/wrench", "sensor_1khz_owned", [&](const geometry_msgs::msg::WrenchStamped&) { watch.sample(); });
  reader->on_deadline_missed([&] { watch.deadline_missed(); });

  // The driver first: its first requests find no box, which it reports as "no answer yet".
  ChildProcess driver = start("ajar_ft_sensor", "ft_sensor_silent", ajar::test::domain::kNetFtSilent);
  ASSERT_TRUE(driver.started());
  // The box only once the driver has said so: started at once, the box could answer the first
  // request within the driver's 100 ms timeout (it did, once the components started faster).
  ASSERT_TRUE(wait_for_log(driver, std::regex("no answer yet"), 30s)) << driver.log();
  ChildProcess box = start("ajar_netft_emulator", "netft_box_silent", ajar::test::domain::kNetFtSilent);
  ASSERT_TRUE(box.started());
  ASSERT_TRUE(reader->wait_for_matched(1, 30s)) << driver.log();

  ASSERT_TRUE(watch.wait(30s, [](const WrenchWatch& w) { return w.samples > 0; })) << driver.log() << box.log();
  // 1500 records (1.5 s), then nothing for 1 s: the 50 ms deadline of sensor_1khz is missed.
  ASSERT_TRUE(watch.wait(30s, [](const WrenchWatch& w) { return w.missed > 0; })) << driver.log() << box.log();
  ASSERT_TRUE(wait_for_log(driver, std::regex("silent, no sample for 100 ms: F/T outputs stopped"), 10s)) << driver.log();
  // Back as a rebooted box, it streams only because the driver asked again.
  ASSERT_TRUE(watch.wait(30s, [](const WrenchWatch& w) { return w.samples > w.samples_at_first_miss + 100; }))
      << driver.log() << box.log();
  ASSERT_TRUE(wait_for_log(driver, std::regex(R"(samples again after \d+\.\d+ s of silence)"), 10s)) << driver.log();
  const std::string log = driver.log();
  EXPECT_EQ(log.find("packets lost"), std::string::npos) << log;    // a new stream is not a gap

  EXPECT_EQ(driver.stop(20s), 0) << driver.log();
  EXPECT_EQ(box.stop(20s), 0) << box.log();
}

}  // namespace
