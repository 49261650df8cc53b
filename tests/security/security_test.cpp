// DDS-Security of a secure deployment (issue 16, README "Security (DDS-Security)"), with ajar's
// own runtime (Participant, Writer, Reader) as every component uses it, and the keys that
// deployments/secure/make_keys.sh makes for deployments/sim_secure.pbtxt (made here, in a
// temporary folder, never committed). Each case has its own DDS domain (200-205, this part's);
// participants of one process talk over UDP on loopback (intraprocess delivery off, ajar's
// participant profile has no shared-memory transport), as separate components would.
//
// - NoCertificate: a participant without security sees no endpoint of the secure ones, and its
//   arm/equilibrium_point never reaches the arm's reader, while the planner's does.
// - SensorOnly: an identity allowed to publish only ft/wrench_world cannot make a writer on
//   arm/equilibrium_point (Fast DDS's access control refuses it locally); its wrench arrives.
// - OtherCa: a planner with a certificate and permissions of another CA is never matched by the
//   arm; its certificate with this deployment's CA fails at once (its own chain does not verify).
// - Capture: the bytes of a task/goal's string, sent over UDP on lo, are found in an AF_PACKET
//   capture without security and not found with it (the payload is AES-GCM encrypted).
// - Tools: `ajar echo --deployment` of a secure deployment joins as ajar_tools and prints a
//   secure planner's task/goal; without it, echo finds no writer.
// - RecordAndPlay: `ajar record --deployment` records a secure planner's goal (as ajar_tools),
//   `ajar play --deployment --identity planner` publishes it again to a secure reader.
// - MissingKeys: a deployment whose keys are not made is refused with what to run.
#include <arpa/inet.h>
#include <linux/if_packet.h>
#include <net/ethernet.h>
#include <net/if.h>
#include <sys/socket.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <string>
#include <thread>

#include <fastrtps/xmlparser/XMLProfileManager.h>

#include "ajar/EquilibriumPointPubSubTypes.h"
#include "ajar/TaskGoalPubSubTypes.h"
#include "ajar/runtime/config.hpp"
#include "ajar/runtime/graph.hpp"
#include "ajar/runtime/participant.hpp"
#include "ajar/runtime/security.hpp"
#include "geometry_msgs/WrenchStampedPubSubTypes.h"
#include "../support/domains.hpp"
#include "../support/process.hpp"

namespace {

namespace fs = std::filesystem;
using ajar::runtime::Participant;
using ajar::runtime::SecurityPlan;
using namespace std::chrono_literals;

// This part's domains, 200-209 (tests/support/domains.hpp); each claimed while its case runs.
constexpr int kNoCertificate = ajar::test::domain::kSecurityNoCertificate;
constexpr int kSensorOnly = ajar::test::domain::kSecuritySensorOnly;
constexpr int kOtherCa = ajar::test::domain::kSecurityOtherCa;
constexpr int kCapturePlain = ajar::test::domain::kSecurityCapturePlain;
constexpr int kCaptureSecure = ajar::test::domain::kSecurityCaptureSecure;
constexpr int kTools = ajar::test::domain::kSecurityTools;
constexpr int kRecordPlay = ajar::test::domain::kSecurityRecordPlay;

constexpr auto kMatchTimeout = 30s;   // authentication and discovery on a loaded 2-core machine
constexpr double kPlannerStiffness = 1.0;
constexpr double kIntruderStiffness = 7.0;  // what an intruder's sample carries, to tell it apart

// The keys of deployments/sim_secure.pbtxt, one identity more (sensor_only), and a rogue CA's
// planner; made once for the test binary.
struct Keys {
  fs::path root, deployment_keys, rogue_keys;
};
const Keys& keys() {
  static const Keys k = [] {
    Keys made;
    made.root = fs::temp_directory_path() / ("ajar_security_test_" + std::to_string(::getpid()));
    fs::remove_all(made.root);
    fs::create_directories(made.root);
    made.deployment_keys = made.root / "keys";
    made.rogue_keys = made.root / "rogue";
    const std::string script = ajar::test::source_dir() + "/deployments/secure/make_keys.sh";
    auto run = [](const std::string& command) {
      const auto r = ajar::test::run_command(command, 120);
      if (r.exit_code != 0) throw std::runtime_error(command + " failed (" + std::to_string(r.exit_code) + "): " + r.output);
    };
    run(script + " " + ajar::test::source_dir() + "/deployments/sim_secure.pbtxt " + made.deployment_keys.string());
    run(script + " --identity sensor_only --publish ft/wrench_world " + made.deployment_keys.string());
    const fs::path rogue_deployment = made.root / "rogue.pbtxt";
    std::ofstream(rogue_deployment) << "name: \"rogue\"\ncomponents {\n  name: \"planner\"\n  kind: \"planner\"\n}\n";
    run(script + " " + rogue_deployment.string() + " " + made.rogue_keys.string());
    return made;
  }();
  // The keys hold private keys: gone when the test process ends.
  struct RemoveAtExit {
    fs::path path;
    ~RemoveAtExit() {
      std::error_code ec;
      fs::remove_all(path, ec);
    }
  };
  static const RemoveAtExit remove_at_exit{k.root};
  return k;
}

SecurityPlan identity(const fs::path& dir, const std::string& name) {
  return ajar::runtime::security_plan_in(dir.string(), name, "security_test");
}

std::unique_ptr<Participant> participant(int domain, const std::string& name, const SecurityPlan& security) {
  ajar::runtime::ParticipantOptions o;
  o.domain_id = static_cast<uint32_t>(domain);
  o.qos_file = ajar::test::source_dir() + "/deployments/qos/ajar_qos.xml";
  o.name = name;
  o.network.security = security;
  return std::make_unique<Participant>(o);
}

bool wait_until(const std::function<bool()>& condition, std::chrono::milliseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (!condition()) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(10ms);
  }
  return true;
}

ajar::msg::EquilibriumPoint equilibrium_point(double stiffness) {
  ajar::msg::EquilibriumPoint ep;
  ep.header().frame_id("world");
  ep.mode(1);  // HOLD
  ep.X_WG().orientation().w(1.0);
  ep.stiffness_scale(stiffness);
  return ep;
}

// What the arm's reader took, told apart by stiffness_scale.
struct ArmInbox {
  std::atomic<int> from_planner{0}, from_intruder{0};
  void take(const ajar::msg::EquilibriumPoint& ep) {
    if (ep.stiffness_scale() == kIntruderStiffness) {
      ++from_intruder;
    } else {
      ++from_planner;
    }
  }
};

class Security : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // Participants of one process otherwise hand samples over in memory, past the transport,
    // access control's matching aside: the capture would see nothing of them.
    eprosima::fastrtps::LibrarySettingsAttributes library;
    library.intraprocess_delivery = eprosima::fastrtps::IntraprocessDeliveryType::INTRAPROCESS_OFF;
    eprosima::fastrtps::xmlparser::XMLProfileManager::library_settings(library);
  }
  void claim(int domain) {
    claim_ = std::make_unique<ajar::test::domain::Claim>(domain);
    ASSERT_TRUE(claim_->ok()) << claim_->error();
  }
  std::unique_ptr<ajar::test::domain::Claim> claim_;
};

TEST_F(Security, NoCertificateDiscoversNothingAndCannotCommandTheArm) {
  claim(kNoCertificate);
  const Keys& k = keys();
  ArmInbox inbox;
  auto arm = participant(kNoCertificate, "arm", identity(k.deployment_keys, "arm"));
  auto arm_reader = arm->make_reader<ajar::msg::EquilibriumPointPubSubType>(
      "arm/equilibrium_point", "command", [&](const ajar::msg::EquilibriumPoint& ep) { inbox.take(ep); });
  auto planner = participant(kNoCertificate, "planner", identity(k.deployment_keys, "planner"));
  auto planner_writer = planner->make_writer<ajar::msg::EquilibriumPointPubSubType>("arm/equilibrium_point", "command");
  auto intruder = participant(kNoCertificate, "intruder", SecurityPlan{});
  auto intruder_writer = intruder->make_writer<ajar::msg::EquilibriumPointPubSubType>("arm/equilibrium_point", "command");
  ajar::runtime::GraphMonitor intruder_graph(kNoCertificate, "intruder_graph");

  ASSERT_TRUE(planner_writer->wait_for_matched(1, kMatchTimeout)) << "the secure planner and arm never matched";
  // Both write, the planner's samples arrive: the intruder had the same time to be heard.
  const bool planner_heard = wait_until([&] {
    planner_writer->publish(equilibrium_point(kPlannerStiffness));
    intruder_writer->publish(equilibrium_point(kIntruderStiffness));
    std::this_thread::sleep_for(20ms);
    return inbox.from_planner.load() >= 50;
  }, 30s);
  ASSERT_TRUE(planner_heard) << "the planner's samples did not reach the arm (" << inbox.from_planner << ")";
  EXPECT_EQ(inbox.from_intruder.load(), 0) << "an unauthenticated participant commanded the arm";
  EXPECT_EQ(intruder_writer->matched(), 0u) << "the unauthenticated writer matched a secure reader";
  EXPECT_EQ(arm_reader->matched(), 1u) << "the arm's reader matched more than the planner";
  // The intruder's view of the bus: no endpoint of a secure participant (their discovery is
  // encrypted), only its own.
  for (const auto& e : intruder_graph.endpoints()) {
    EXPECT_TRUE(e.participant == "intruder" || e.participant == "intruder_graph")
        << "the unauthenticated participant discovered " << (e.is_writer ? "writer" : "reader") << " " << e.topic
        << " of '" << e.participant << "'";
  }
  using Presence = ajar::runtime::GraphMonitor::Presence;
  std::printf("SECURITY unauthenticated view: %zu endpoints; secure participant 'arm' %s at the participant level\n",
              intruder_graph.endpoints().size(),
              intruder_graph.presence("arm") == Presence::kUnseen ? "unseen" : "seen (its announcement is public)");
}

TEST_F(Security, SensorOnlyIdentityCannotPublishEquilibriumPoint) {
  claim(kSensorOnly);
  const Keys& k = keys();
  ArmInbox inbox;
  auto arm = participant(kSensorOnly, "arm", identity(k.deployment_keys, "arm"));
  auto arm_reader = arm->make_reader<ajar::msg::EquilibriumPointPubSubType>(
      "arm/equilibrium_point", "command", [&](const ajar::msg::EquilibriumPoint& ep) { inbox.take(ep); });
  std::atomic<int> wrenches{0};
  auto planner = participant(kSensorOnly, "planner", identity(k.deployment_keys, "planner"));
  auto wrench_reader = planner->make_reader<geometry_msgs::msg::WrenchStampedPubSubType>(
      "ft/wrench_world", "sensor_1khz", [&](const geometry_msgs::msg::WrenchStamped&) { ++wrenches; });

  auto sensor = participant(kSensorOnly, "sensor_only", identity(k.deployment_keys, "sensor_only"));
  // Allowed: its own sensor topic is written and read over the secure bus.
  auto wrench_writer = sensor->make_writer<geometry_msgs::msg::WrenchStampedPubSubType>("ft/wrench_world", "sensor_1khz");
  ASSERT_TRUE(wrench_writer->wait_for_matched(1, kMatchTimeout)) << "sensor_only's wrench writer never matched the planner";
  ASSERT_TRUE(wait_until([&] {
    wrench_writer->publish(geometry_msgs::msg::WrenchStamped());
    std::this_thread::sleep_for(20ms);
    return wrenches.load() >= 5;
  }, 30s)) << "sensor_only's wrenches did not arrive";
  // Not allowed: Fast DDS's access control (check_create_datawriter on its signed permissions)
  // refuses the writer, and ajar's runtime says so by topic.
  try {
    auto ep_writer = sensor->make_writer<ajar::msg::EquilibriumPointPubSubType>("arm/equilibrium_point", "command");
    ADD_FAILURE() << "a sensor-only identity made a writer on arm/equilibrium_point";
    for (int i = 0; i < 20; ++i) ep_writer->publish(equilibrium_point(kIntruderStiffness));
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("identity 'sensor_only' may not publish"), std::string::npos) << e.what();
  }
  EXPECT_EQ(arm_reader->matched(), 0u);
  EXPECT_EQ(inbox.from_intruder.load(), 0);
}

TEST_F(Security, CertificateOfAnotherCaIsRefused) {
  claim(kOtherCa);
  const Keys& k = keys();
  ArmInbox inbox;
  auto arm = participant(kOtherCa, "arm", identity(k.deployment_keys, "arm"));
  auto arm_reader = arm->make_reader<ajar::msg::EquilibriumPointPubSubType>(
      "arm/equilibrium_point", "command", [&](const ajar::msg::EquilibriumPoint& ep) { inbox.take(ep); });
  auto planner = participant(kOtherCa, "planner", identity(k.deployment_keys, "planner"));
  auto planner_writer = planner->make_writer<ajar::msg::EquilibriumPointPubSubType>("arm/equilibrium_point", "command");
  // A self-consistent world of another CA: the same name, valid-looking signed permissions.
  auto rogue = participant(kOtherCa, "planner", identity(k.rogue_keys, "planner"));
  auto rogue_writer = rogue->make_writer<ajar::msg::EquilibriumPointPubSubType>("arm/equilibrium_point", "command");

  ASSERT_TRUE(planner_writer->wait_for_matched(1, kMatchTimeout)) << "the secure planner and arm never matched";
  ASSERT_TRUE(wait_until([&] {
    planner_writer->publish(equilibrium_point(kPlannerStiffness));
    rogue_writer->publish(equilibrium_point(kIntruderStiffness));
    std::this_thread::sleep_for(20ms);
    return inbox.from_planner.load() >= 50;
  }, 30s)) << "the planner's samples did not reach the arm";
  EXPECT_EQ(inbox.from_intruder.load(), 0) << "a participant of another CA commanded the arm";
  EXPECT_EQ(rogue_writer->matched(), 0u);
  EXPECT_EQ(arm_reader->matched(), 1u);

  // The other CA's certificate offered with this deployment's CAs: its chain does not verify
  // against identity_ca.pem, so Fast DDS refuses to create the participant at all.
  SecurityPlan mixed = identity(k.deployment_keys, "planner");
  const SecurityPlan other = identity(k.rogue_keys, "planner");
  mixed.certificate = other.certificate;
  mixed.private_key = other.private_key;
  EXPECT_THROW(participant(kOtherCa, "planner_mixed", mixed), std::runtime_error);
}

// Every frame on lo while it lives (AF_PACKET, ETH_P_ALL: both directions of loopback traffic).
class LoopbackCapture {
 public:
  LoopbackCapture() {
    fd_ = ::socket(AF_PACKET, SOCK_RAW, htons(ETH_P_ALL));
    if (fd_ < 0) {
      error_ = std::string("cannot open an AF_PACKET socket (needs root or CAP_NET_RAW): ") + std::strerror(errno);
      return;
    }
    sockaddr_ll address{};
    address.sll_family = AF_PACKET;
    address.sll_protocol = htons(ETH_P_ALL);
    address.sll_ifindex = static_cast<int>(if_nametoindex("lo"));
    if (address.sll_ifindex == 0 || ::bind(fd_, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0) {
      error_ = std::string("cannot bind the capture to lo: ") + std::strerror(errno);
      return;
    }
    timeval tv{0, 100000};
    setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
    thread_ = std::thread([this] { run(); });
  }
  ~LoopbackCapture() { stop(); }
  const std::string& error() const { return error_; }
  void look_for(const std::string& pattern) { pattern_ = pattern; }
  /// Stops after reading every frame the kernel had queued for it.
  void stop() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }
  int frames() const { return frames_; }
  int rtps_frames() const { return rtps_frames_; }
  int frames_with_pattern() const { return found_; }

 private:
  void run() {
    std::vector<char> buffer(1 << 16);
    for (;;) {
      const bool draining = stop_.load();
      const ssize_t n = ::recv(fd_, buffer.data(), buffer.size(), draining ? MSG_DONTWAIT : 0);
      if (n < 0) {
        if (draining) return;
        continue;
      }
      ++frames_;
      const std::string_view frame(buffer.data(), static_cast<size_t>(n));
      if (frame.find("RTPS") != std::string_view::npos) ++rtps_frames_;
      if (!pattern_.empty() && frame.find(pattern_) != std::string_view::npos) ++found_;
    }
  }
  int fd_ = -1;
  std::string error_;
  std::string pattern_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
  std::atomic<int> frames_{0}, rtps_frames_{0}, found_{0};
};

// A task/goal whose strategy string is a pattern of this run, from the planner to perception
// (both allowed: permissions of sim_secure), with security on or off. Returns what the capture saw.
struct CaptureResult {
  int frames = 0, rtps_frames = 0, frames_with_pattern = 0, received = 0;
};
CaptureResult send_pattern(int domain, bool secure, std::string& failure) {
  std::mt19937_64 random(std::random_device{}());
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(random()));
  const std::string pattern = std::string("AJAR-PLAINTEXT-PATTERN-") + hex;
  LoopbackCapture capture;
  CaptureResult result;
  if (!capture.error().empty()) {
    failure = capture.error();
    return result;
  }
  capture.look_for(pattern);
  const Keys& k = keys();
  std::atomic<int> received{0};
  auto perception = participant(domain, "perception", secure ? identity(k.deployment_keys, "perception") : SecurityPlan{});
  auto reader = perception->make_reader<ajar::msg::TaskGoalPubSubType>("task/goal", "event", [&](const ajar::msg::TaskGoal& g) {
    if (g.strategy() == pattern) ++received;
  });
  auto planner = participant(domain, "planner", secure ? identity(k.deployment_keys, "planner") : SecurityPlan{});
  auto writer = planner->make_writer<ajar::msg::TaskGoalPubSubType>("task/goal", "event");
  if (!writer->wait_for_matched(1, kMatchTimeout)) {
    failure = "planner and perception never matched";
    return result;
  }
  ajar::msg::TaskGoal goal;
  goal.strategy(pattern);
  goal.direction("auto");
  for (int i = 0; i < 5; ++i) writer->publish(goal);
  if (!wait_until([&] { return received.load() >= 5; }, 30s)) failure = "the goals did not arrive";
  capture.stop();  // every frame that carried them passed lo before the reader had them
  result.frames = capture.frames();
  result.rtps_frames = capture.rtps_frames();
  result.frames_with_pattern = capture.frames_with_pattern();
  result.received = received.load();
  return result;
}

TEST_F(Security, CaptureFindsThePlaintextWithoutSecurity) {
  claim(kCapturePlain);
  std::string failure;
  const CaptureResult r = send_pattern(kCapturePlain, false, failure);
  ASSERT_TRUE(failure.empty()) << failure;
  std::printf("SECURITY capture without security: %d frames on lo, %d RTPS, %d with the pattern\n", r.frames,
              r.rtps_frames, r.frames_with_pattern);
  EXPECT_GT(r.rtps_frames, 0);
  EXPECT_GT(r.frames_with_pattern, 0) << "the capture did not see the plaintext it must see: it proves nothing";
}

TEST_F(Security, CaptureFindsNoPlaintextWithSecurity) {
  claim(kCaptureSecure);
  std::string failure;
  const CaptureResult r = send_pattern(kCaptureSecure, true, failure);
  ASSERT_TRUE(failure.empty()) << failure;
  std::printf("SECURITY capture with security: %d frames on lo, %d RTPS, %d with the pattern\n", r.frames,
              r.rtps_frames, r.frames_with_pattern);
  EXPECT_GT(r.rtps_frames, 0) << "the capture saw no DDS traffic on lo";
  EXPECT_EQ(r.frames_with_pattern, 0) << "a sample's plaintext went over lo with encryption on";
}

TEST_F(Security, ToolsJoinASecureDeploymentAsAjarTools) {
  claim(kTools);
  const Keys& k = keys();
  const std::string file = (k.root / "tools.pbtxt").string();
  std::ofstream(file) << "name: \"tools\"\ndomain_id: " << kTools << "\nqos_file: \"" << ajar::test::source_dir()
                      << "/deployments/qos/ajar_qos.xml\"\nsecurity { keys_dir: \"" << k.deployment_keys.string()
                      << "\" }\n";
  auto planner = participant(kTools, "planner", identity(k.deployment_keys, "planner"));
  auto writer = planner->make_writer<ajar::msg::TaskGoalPubSubType>("task/goal", "event");  // transient local
  ajar::msg::TaskGoal goal;
  goal.strategy("tools-see-this-goal");
  ASSERT_TRUE(writer->publish(goal));
  const auto seen = ajar::test::run_command("env -u AJAR_KEYS_DIR " + ajar::test::bin("ajar") +
                                                " echo task/goal --count 1 --wait 30 --deployment " + file, 60);
  EXPECT_EQ(seen.exit_code, 0) << seen.output;
  EXPECT_NE(seen.output.find("tools-see-this-goal"), std::string::npos) << seen.output;
  const auto blind = ajar::test::run_command(ajar::test::bin("ajar") + " echo task/goal --count 1 --wait 3 --domain " +
                                                 std::to_string(kTools), 60);
  EXPECT_EQ(blind.exit_code, 1) << blind.output;
  EXPECT_NE(blind.output.find("no writer"), std::string::npos) << blind.output;
}

// `ajar record --deployment` of a secure deployment records as ajar_tools; `ajar play
// --deployment --identity planner` publishes the trace as the planner, and a secure reader
// (perception's identity) takes it. Domain kSecurityRecordPlay.
TEST_F(Security, RecordAndPlayJoinASecureDeployment) {
  claim(kRecordPlay);
  const Keys& k = keys();
  const std::string file = (k.root / "record_play.pbtxt").string();
  const std::string trace = (k.root / "secure_goal.mcap").string();
  std::ofstream(file) << "name: \"record_play\"\ndomain_id: " << kRecordPlay << "\nqos_file: \"" << ajar::test::source_dir()
                      << "/deployments/qos/ajar_qos.xml\"\nsecurity { keys_dir: \"" << k.deployment_keys.string()
                      << "\" }\n";
  const std::string ajar_bin = "env -u AJAR_KEYS_DIR " + ajar::test::bin("ajar");
  {
    auto planner = participant(kRecordPlay, "planner", identity(k.deployment_keys, "planner"));
    auto writer = planner->make_writer<ajar::msg::TaskGoalPubSubType>("task/goal", "event");  // transient local
    ajar::msg::TaskGoal goal;
    goal.strategy("recorded-in-a-secure-run");
    ASSERT_TRUE(writer->publish(goal));
    // A fixed recording time: authentication and discovery take seconds on a loaded machine.
    const auto rec = ajar::test::run_command(ajar_bin + " record task/goal --duration 20 -o " + trace + " --deployment " + file, 90);
    ASSERT_EQ(rec.exit_code, 0) << rec.output;
  }
  const auto cat = ajar::test::run_command(ajar::test::bin("ajar") + " trace cat " + trace, 60);
  EXPECT_EQ(cat.exit_code, 0) << cat.output;
  ASSERT_NE(cat.output.find("recorded-in-a-secure-run"), std::string::npos) << "the recorder took no goal: " << cat.output;

  std::atomic<int> played{0};
  auto perception = participant(kRecordPlay, "perception", identity(k.deployment_keys, "perception"));
  auto reader = perception->make_reader<ajar::msg::TaskGoalPubSubType>("task/goal", "event", [&](const ajar::msg::TaskGoal& g) {
    if (g.strategy() == "recorded-in-a-secure-run") ++played;
  });
  const auto play = ajar::test::run_command(
      ajar_bin + " play " + trace + " --wait-for-readers 30 --deployment " + file + " --identity planner", 90);
  EXPECT_EQ(play.exit_code, 0) << play.output;
  EXPECT_NE(play.output.find("played 1 messages"), std::string::npos) << play.output;
  EXPECT_TRUE(wait_until([&] { return played.load() > 0; }, kMatchTimeout)) << "the played goal never reached perception";
}

TEST_F(Security, MissingKeysAreAClearError) {
  ajar::config::Deployment d;
  d.mutable_security()->set_keys_dir("no_such_keys");
  try {
    ajar::runtime::security_plan(d, "arm", (fs::temp_directory_path() / "x.pbtxt").string());
    FAIL() << "missing keys were accepted";
  } catch (const ajar::runtime::ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("make_keys.sh"), std::string::npos) << what;
    EXPECT_NE(what.find("'arm'"), std::string::npos) << what;
  }
  EXPECT_FALSE(ajar::runtime::security_plan(ajar::config::Deployment(), "arm", "x.pbtxt").enabled());
}

}  // namespace
