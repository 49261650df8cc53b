// Record-then-replay round trip over DDS (domain kTraceRoundTrip, tests/support/domains.hpp), player and recorder in separate
// processes: a synthetic device trace A is played by `ajar_trace_cli play --rate 1` (its own
// process) and recorded here into trace B. B must hold the same samples (bytes), in the same
// order, with the same offered QoS (what DDS discovery announces), and the inter-arrival times
// of the 1 kHz F/T topic must match A's with a p99 error under 1 ms.
#include <gtest/gtest.h>

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <map>
#include <thread>
#include <vector>

#include "../support/domains.hpp"
#include "ajar/runtime/graph.hpp"
#include "ajar/runtime/participant.hpp"
#include "ajar/trace/mcap_reader.hpp"
#include "ajar/trace/player.hpp"
#include "ajar/trace/qos_yaml.hpp"
#include "ajar/trace/recorder.hpp"
#include "ajar/trace/synth.hpp"

extern char** environ;

namespace ajar::trace {
namespace {

constexpr uint32_t kDomain = ajar::test::domain::kTraceRoundTrip;

std::string build_dir() {
  if (const char* b = std::getenv("AJAR_BUILD_DIR")) return b;
#ifdef AJAR_BUILD_DIR_DEFAULT
  return AJAR_BUILD_DIR_DEFAULT;
#else
  return "build";
#endif
}

struct Recorded {
  std::vector<uint64_t> log_times;
  std::vector<std::vector<uint8_t>> payloads;
  OfferedQos qos;
};

std::map<std::string, Recorded> load(const std::string& path) {
  McapReader r(path, ReaderOptions{true, uint64_t{1} << 30, RecoverMode::kNever});
  std::map<std::string, Recorded> out;
  for (const auto& [id, ch] : r.summary().channels) {
    auto profiles = qos_from_yaml(ch.metadata.at("offered_qos_profiles"));
    if (!profiles.empty()) out[ch.topic].qos = profiles.front();
  }
  auto cur = r.messages();
  MessageView m;
  while (cur.next(m)) {
    Recorded& rec = out[m.channel->topic];
    rec.log_times.push_back(m.log_time);
    rec.payloads.emplace_back(m.data, m.data + m.size);
  }
  return out;
}

pid_t spawn(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = -1;
  EXPECT_EQ(posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ), 0) << args[0];
  return pid;
}

TEST(TraceRoundTrip, RecordThenReplayKeepsSamplesOrderQosAndTiming) {
  ajar::test::domain::Claim claim(kDomain);
  ASSERT_TRUE(claim.ok()) << claim.error();
  const auto dir = std::filesystem::temp_directory_path() / ("ajar_trace_rt_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string a = (dir / "a.mcap").string();
  const std::string b = (dir / "b.mcap").string();
  SynthOptions so;
  so.duration_s = 3;
  so.kinect_hz = 0;
  write_synthetic_trace(a, so);

  // Real-time threads on both ends (when root, as in CI): the machine may be busy compiling, and
  // the check is about replay timing, not the scheduler's fairness.
  const bool realtime = try_realtime_priority();
  runtime::ParticipantOptions po;
  po.domain_id = kDomain;
  po.name = "trace_round_trip_recorder";
  runtime::Participant participant(po);
  runtime::GraphMonitor graph(kDomain, "trace_round_trip_graph");
  RecordOptions ro;
  ro.output = b;
  ro.topics = {"hw/ft/raw", "hw/tactile/raw", "hw/arm/state"};
  Recorder recorder(participant, graph, ro);
  std::atomic<bool> stop{false};
  std::thread discovery([&] { recorder.poll_until(stop, std::chrono::milliseconds(10)); });

  // The player waits until each of its writers has matched the recorder's readers.
  std::vector<std::string> args = {build_dir() + "/tests/ajar_trace_cli", "play", a, "--rate", "1", "--domain",
                                   std::to_string(kDomain), "--wait-for-readers", "30"};
  if (realtime) args.push_back("--realtime");
  pid_t player = spawn(args);
  int status = 0;
  ASSERT_EQ(waitpid(player, &status, 0), player);
  stop = true;
  discovery.join();
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "player failed, status " << status;
  recorder.close();

  auto original = load(a);
  auto replayed = load(b);
  ASSERT_EQ(replayed.size(), original.size());
  for (const auto& [topic, orig] : original) {
    SCOPED_TRACE(topic);
    ASSERT_TRUE(replayed.count(topic));
    const Recorded& got = replayed.at(topic);
    ASSERT_EQ(got.payloads.size(), orig.payloads.size());
    for (size_t i = 0; i < orig.payloads.size(); ++i) ASSERT_EQ(got.payloads[i], orig.payloads[i]) << "sample " << i;
    // QoS as DDS announces it (history depth is not announced: compared by the player's test of
    // its writer QoS, not here).
    OfferedQos expect = orig.qos;
    expect.history = OfferedQos::History::kUnknown;
    expect.depth = 0;
    EXPECT_EQ(got.qos.reliable, expect.reliable);
    EXPECT_EQ(got.qos.transient_local, expect.transient_local);
    EXPECT_NEAR(got.qos.deadline_s, expect.deadline_s, 1e-9);
    EXPECT_EQ(got.qos.liveliness, expect.liveliness);
    EXPECT_NEAR(got.qos.lease_s, expect.lease_s, 1e-9);
    EXPECT_EQ(got.qos.exclusive, expect.exclusive);
    // Data sharing is Fast DDS's own policy; discovery does not announce it reliably.
  }

  // Timing at --rate 1 on the 1 kHz topic: |(t_B[i] - t_B[i-1]) - (t_A[i] - t_A[i-1])|.
  const Recorded& fa = original.at("/hw/ft/raw");
  const Recorded& fb = replayed.at("/hw/ft/raw");
  std::vector<double> err;
  for (size_t i = 1; i < fa.log_times.size(); ++i) {
    const double da = static_cast<double>(fa.log_times[i] - fa.log_times[i - 1]);
    const double db = static_cast<double>(fb.log_times[i]) - static_cast<double>(fb.log_times[i - 1]);
    err.push_back(std::fabs(db - da) * 1e-6);  // [ms]
  }
  std::sort(err.begin(), err.end());
  const double p50 = err[err.size() / 2];
  const double p99 = err[err.size() * 99 / 100];
  std::printf("%s", realtime ? "" : "(no SCHED_FIFO: not root) ");
  std::printf("inter-arrival error on /hw/ft/raw at --rate 1: p50 %.3f ms, p99 %.3f ms, max %.3f ms (%zu samples)\n",
              p50, p99, err.back(), err.size() + 1);
  EXPECT_LT(p99, 1.0);
  if (!HasFailure()) std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace ajar::trace
