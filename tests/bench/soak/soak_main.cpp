// build/bin/bench_soak: the soak benchmark (issue 16). Every sensor at full rate through every
// component for --seconds (600) after --warmup (120) of wall time: `ajar launch` runs the
// deployment (deployments/sim.pbtxt: world in lockstep, Kinect 30 Hz, camera, perception, tactile,
// F/T and arm drivers at 1 kHz, planner, monitor, each its own process; the planner opens the
// door and stays, so the streams go on after it), and this process
//   - joins the run as its `external: true` observer and reads every reliable topic with a
//     KEEP_ALL reliable reader, counting samples written against samples received between the
//     end of the warm-up and the end (soak_reliable.hpp): no reliable sample may be lost;
//   - samples every component's /proc/PID (VmRSS, open descriptors, threads) every --interval
//     seconds: RSS growth after the warm-up under --max-rss-growth (5 %), no more descriptors or
//     threads at the end than at the end of the warm-up, no component restarted or gone;
//   - takes each writer's samples written from the components' lockstep reports (sim/lockstep)
//     and reports every topic's rate per sim second, and the sim time run;
// and writes it all to --json (build/soak.json), prints a summary and exits 0 when every check
// holds, 1 when one fails, 2 on bad usage. --smoke: the no-loss, the rates and that every
// component was measured are asserted, not the memory (a short run is still warming up).
// Run from the source root:  build/bin/bench_soak [--seconds 600] [--warmup 120] [--domain 206]
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "../../support/domains.hpp"
#include "ajar/EquilibriumPointPubSubTypes.h"
#include "ajar/GripperPosePubSubTypes.h"
#include "ajar/LockstepReportPubSubTypes.h"
#include "ajar/DoorObservationPubSubTypes.h"
#include "ajar/SemanticEventPubSubTypes.h"
#include "ajar/TaskGoalPubSubTypes.h"
#include "ajar/TaskStatusPubSubTypes.h"
#include "ajar/TriggerPubSubTypes.h"
#include "ajar/eval/lockstep_observer.hpp"
#include "device/ArmStatePubSubTypes.h"
#include "device/ArmTorqueCommandPubSubTypes.h"
#include "device/BaseVelocityPubSubTypes.h"
#include "device/GripperCommandPubSubTypes.h"
#include "rosgraph_msgs/ClockPubSubTypes.h"
#include "sensor_msgs/JointStatePubSubTypes.h"
#include "sensor_msgs/PointCloud2PubSubTypes.h"
#include "soak_proc.hpp"
#include "soak_reliable.hpp"

extern char** environ;

namespace {

using Clock = std::chrono::steady_clock;
namespace fs = std::filesystem;

struct Options {
  std::string deployment = "deployments/sim.pbtxt";
  std::string bin_dir = "build/bin";
  std::string json = "build/soak.json";
  double seconds = 600;   // measured, after the warm-up [s wall]
  double warmup = 120;    // [s wall]
  double interval = 5;    // between /proc samples [s wall]
  double max_rss_growth = 5;  // [%]
  int domain = ajar::test::domain::kSoak;
  bool smoke = false;
};

// `ajar launch` with its output (every component's log) in a file, so the soak's own is readable.
class Launch {
 public:
  Launch(const std::vector<std::string>& args, const std::string& log) {
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
    std::vector<std::string> copy = args;
    std::vector<char*> argv;
    for (auto& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    if (posix_spawn(&pid_, argv[0], &actions, nullptr, argv.data(), environ) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&actions);
  }
  ~Launch() { stop(); }
  pid_t pid() const { return pid_; }
  /// Still running? (reaps it when it ended, keeping its code)
  bool running() {
    if (pid_ <= 0) return false;
    int status = 0;
    if (waitpid(pid_, &status, WNOHANG) == pid_) {
      pid_ = -1;
      code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      return false;
    }
    return true;
  }
  int stop() {
    if (pid_ > 0) {
      kill(pid_, SIGINT);  // the launch stops its components as on Ctrl-C
      int status = 0;
      waitpid(pid_, &status, 0);
      pid_ = -1;
      code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    }
    return code_;
  }
  int code() const { return code_; }

 private:
  pid_t pid_ = -1;
  int code_ = -1;
};

std::string load_average() {
  std::ifstream f("/proc/loadavg");
  std::string a, b, c;
  f >> a >> b >> c;
  return a + " " + b + " " + c;
}

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) < 0x20) { out += ' '; continue; }
    out += c;
  }
  return out + "\"";
}

std::string number(double v) {
  if (!std::isfinite(v)) return "null";
  std::ostringstream o;
  o.precision(6);
  o << v;
  return o.str();
}

// The samples of each writer, by GUID, as the components' lockstep reports tell them: a writer's
// own `written` where it reports (every component but the world), else the largest sequence a
// reader of it has taken (the world's writers: hw/*, clock, sim/truth).
class WrittenCounts {
 public:
  void update(const ajar::msg::LockstepReport& r) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& w : r.writers()) note(w.topic().to_string(), to_key(w.guid()), w.written());
    for (const auto& rd : r.readers()) {
      for (const auto& m : rd.writers()) note(rd.topic().to_string(), to_key(m.guid()), m.count());
    }
  }
  /// Samples per topic so far (summed over its writers).
  std::map<std::string, uint64_t> per_topic() const {
    std::lock_guard<std::mutex> lock(mutex_);
    std::map<std::string, uint64_t> out;
    for (const auto& [key, n] : counts_) out[key.first] += n;
    return out;
  }

 private:
  using Key = std::pair<std::string, std::string>;  // topic, writer GUID bytes
  static std::string to_key(const std::array<uint8_t, 16>& g) { return std::string(g.begin(), g.end()); }
  void note(const std::string& topic, const std::string& guid, uint64_t n) {
    uint64_t& c = counts_[{topic, guid}];
    c = std::max(c, n);
  }
  mutable std::mutex mutex_;
  std::map<Key, uint64_t> counts_;
};

struct Series {
  std::string name;
  pid_t pid = -1;
  std::vector<double> t;  // [s wall since the launch]
  std::vector<ajar::soak::ProcSample> samples;
  size_t warm_index = 0;     // first sample at or after the warm-up
  bool restarted = false;    // its pid changed or it went away
};

int run(const Options& o) {
  namespace domain = ajar::test::domain;
  domain::Claim claim(o.domain);
  if (!claim.ok()) {
    std::cerr << "bench_soak: DDS domain " << o.domain << " is in use by another test or run (tests/support/domains.hpp)\n";
    return 2;
  }
  const fs::path launch_bin = fs::path(o.bin_dir) / "ajar";
  if (!fs::exists(launch_bin)) {
    std::cerr << "bench_soak: " << launch_bin << " not found: build first (cmake --build build), run from the source root\n";
    return 2;
  }
  const fs::path work = fs::temp_directory_path() / ("ajar_soak_" + std::to_string(getpid()));
  fs::create_directories(work);
  const std::string deployment = (work / "soak.pbtxt").string();
  const std::string qos = (work / "soak_qos.xml").string();

  // The deployment's QoS file plus the counting reader's profile (the components never use it).
  std::string qos_source;
  ajar::eval::write_runnable_deployment(fs::absolute(o.deployment).string(), deployment, o.domain, [&](ajar::config::Deployment& d) {
    qos_source = d.qos_file();
    d.set_qos_file(qos);
    for (auto& c : *d.mutable_components()) {
      if (c.has_planner()) c.mutable_planner()->set_exit_when_done(false);  // stays: the streams go on
    }
  });
  {
    std::ifstream in(qos_source);
    std::stringstream text;
    text << in.rdbuf();
    std::string xml = text.str();
    const size_t end = xml.rfind("</profiles>");
    if (end == std::string::npos) {
      std::cerr << "bench_soak: " << qos_source << " has no </profiles>\n";
      return 2;
    }
    xml.insert(end, ajar::soak::count_profile_xml());
    std::ofstream(qos) << xml;
  }
  const auto loaded = ajar::runtime::load_deployment(deployment);
  std::vector<Series> series;
  for (const auto& c : loaded.components()) {
    if (!c.external()) series.push_back({c.name(), -1, {}, {}, 0, false});
  }

  ajar::eval::Observer observer(deployment, o.domain);
  auto& ctx = observer.context();
  std::vector<std::unique_ptr<ajar::soak::ReliableCount>> counts;
  auto count = [&](auto type_tag, const char* topic) {
    using PubSubT = decltype(type_tag);
    counts.push_back(std::make_unique<ajar::soak::ReliableCount>(topic));
    counts.back()->subscribe<PubSubT>(ctx);
  };
  // Every topic a writer of ajar's nodes offers reliably (profiles command, control, control_fast's
  // writer, state, event, clock, trigger; deployments/qos/ajar_qos.xml). sim/lockstep is the
  // lockstep's own bookkeeping (keep last 1: only the latest report matters), read below.
  count(ajar::msg::SemanticEventPubSubType{}, "task/event");
  count(ajar::msg::TaskGoalPubSubType{}, "task/goal");
  count(ajar::msg::TaskStatusPubSubType{}, "task/status");
  count(ajar::msg::DoorObservationPubSubType{}, "door/observation");
  count(ajar::msg::TriggerPubSubType{}, "door/motion_reference");
  count(ajar::msg::EquilibriumPointPubSubType{}, "arm/equilibrium_point");
  count(ajar::msg::GripperPosePubSubType{}, "arm/gripper_pose");
  count(sensor_msgs::msg::JointStatePubSubType{}, "arm/joint_states");
  count(sensor_msgs::msg::PointCloud2PubSubType{}, "camera/points");
  count(device::msg::GripperCommandPubSubType{}, "gripper/cmd");
  count(device::msg::GripperCommandPubSubType{}, "hw/gripper/cmd");
  count(device::msg::BaseVelocityPubSubType{}, "base/cmd_vel");
  count(device::msg::BaseVelocityPubSubType{}, "hw/base/cmd_vel");
  count(device::msg::ArmStatePubSubType{}, "hw/arm/state");
  count(device::msg::ArmTorqueCommandPubSubType{}, "hw/arm/torque_cmd");
  count(rosgraph_msgs::msg::ClockPubSubType{}, "clock");
  WrittenCounts written;
  auto reports = ctx.make_reader<ajar::msg::LockstepReportPubSubType>(
      "sim/lockstep", "lockstep", [&written](const ajar::msg::LockstepReport& r) { written.update(r); });
  reports->set_lockstep_exempt();  // reading the reports is no work the world waits for
  observer.start();

  const std::string log = (work / "launch.log").string();
  const double bound = o.warmup + o.seconds + 120;  // the launch ends by itself if this process dies
  std::cout << "bench_soak: " << o.deployment << " on domain " << o.domain << ", warm-up " << o.warmup << " s, then "
            << o.seconds << " s; launch log " << log << "\n" << std::flush;
  const std::string load_start = load_average();
  const std::string date = utc_now();
  Launch launch({launch_bin.string(), "launch", deployment, "--duration", number(bound)}, log);
  if (launch.pid() <= 0) {
    std::cerr << "bench_soak: could not start " << launch_bin << "\n";
    return 1;
  }
  const auto t0 = Clock::now();
  auto since = [&] { return std::chrono::duration<double>(Clock::now() - t0).count(); };
  std::vector<ajar::soak::ReliableCount::Mark> mark_a(counts.size()), mark_b(counts.size());
  std::map<std::string, uint64_t> written_a, written_b;
  double sim_a = 0, sim_b = 0;
  bool warmed = false;
  std::string failure;
  std::mutex m;
  std::condition_variable cv;  // nothing notifies it: a bounded, interruptible wait between samples
  for (double next = 0;; next += o.interval) {
    {
      std::unique_lock<std::mutex> lock(m);
      cv.wait_until(lock, t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(next)));
    }
    const double t = since();
    if (!launch.running()) {
      failure = "the launch ended early (exit " + std::to_string(launch.code()) + ", see " + log + ")";
      break;
    }
    for (auto& s : series) {
      const pid_t pid = ajar::test::component_child(launch.pid(), s.name);
      if (pid <= 0) {
        if (s.pid > 0) s.restarted = true;
        continue;
      }
      if (s.pid > 0 && pid != s.pid) s.restarted = true;
      s.pid = pid;
      const auto sample = ajar::soak::sample_process(pid);
      if (!sample.alive) continue;
      s.t.push_back(t);
      s.samples.push_back(sample);
    }
    if (!warmed && t >= o.warmup) {
      warmed = true;
      for (size_t i = 0; i < counts.size(); ++i) mark_a[i] = counts[i]->mark();
      written_a = written.per_topic();
      sim_a = ajar::runtime::to_seconds(ctx.clock().now());
      for (auto& s : series) s.warm_index = s.samples.empty() ? 0 : s.samples.size() - 1;
      std::cout << "bench_soak: warm-up over at " << number(t) << " s wall, sim time " << number(sim_a) << " s\n" << std::flush;
    }
    if (t >= o.warmup + o.seconds) {
      for (size_t i = 0; i < counts.size(); ++i) mark_b[i] = counts[i]->mark();
      written_b = written.per_topic();
      sim_b = ajar::runtime::to_seconds(ctx.clock().now());
      break;
    }
  }
  const double wall = since();
  const std::string load_end = load_average();
  const ajar::eval::RunRecord record = observer.finish();
  const auto* verdict = record.final_event();
  const int launch_code = launch.stop();
  (void)launch_code;

  // The figures and the verdict.
  bool pass = failure.empty();
  std::vector<std::string> problems;
  if (!failure.empty()) problems.push_back(failure);
  std::ostringstream comps;
  for (size_t i = 0; i < series.size(); ++i) {
    const auto& s = series[i];
    comps << (i ? ",\n" : "") << "    " << json_string(s.name) << ": {";
    if (s.samples.size() < 2 || s.warm_index + 1 >= s.samples.size()) {
      comps << "\"measured\": false}";
      problems.push_back(s.name + ": not measured (no process found after the warm-up)");
      pass = false;
      continue;
    }
    const auto& w = s.samples[s.warm_index];
    const auto& e = s.samples.back();
    int64_t rss_max = 0, fds_max = 0, threads_max = 0;
    for (size_t k = s.warm_index; k < s.samples.size(); ++k) {
      rss_max = std::max(rss_max, s.samples[k].rss_kb);
      fds_max = std::max(fds_max, s.samples[k].fds);
      threads_max = std::max(threads_max, s.samples[k].threads);
    }
    const double growth = 100.0 * static_cast<double>(e.rss_kb - w.rss_kb) / static_cast<double>(w.rss_kb);
    const bool rss_ok = growth < o.max_rss_growth;
    const bool fds_ok = e.fds <= w.fds;
    const bool threads_ok = e.threads <= w.threads;
    if (s.restarted) { problems.push_back(s.name + ": restarted or gone during the soak"); pass = false; }
    if (!o.smoke) {
      if (!rss_ok) { problems.push_back(s.name + ": RSS grew " + number(growth) + " % after the warm-up"); pass = false; }
      if (!fds_ok) { problems.push_back(s.name + ": open descriptors " + std::to_string(w.fds) + " -> " + std::to_string(e.fds)); pass = false; }
      if (!threads_ok) { problems.push_back(s.name + ": threads " + std::to_string(w.threads) + " -> " + std::to_string(e.threads)); pass = false; }
    }
    comps << "\"measured\": true, \"pid\": " << s.pid << ", \"samples\": " << s.samples.size()
          << ", \"rss_kb_warm\": " << w.rss_kb << ", \"rss_kb_end\": " << e.rss_kb << ", \"rss_kb_max\": " << rss_max
          << ", \"rss_growth_pct\": " << number(growth) << ", \"fds_warm\": " << w.fds << ", \"fds_end\": " << e.fds
          << ", \"fds_max\": " << fds_max << ", \"threads_warm\": " << w.threads << ", \"threads_end\": " << e.threads
          << ", \"threads_max\": " << threads_max << ", \"restarted\": " << (s.restarted ? "true" : "false")
          << ", \"rss_kb_series\": [";
    for (size_t k = 0; k < s.samples.size(); ++k) comps << (k ? "," : "") << s.samples[k].rss_kb;
    comps << "], \"t_series\": [";
    for (size_t k = 0; k < s.t.size(); ++k) comps << (k ? "," : "") << number(s.t[k]);
    comps << "]}";
  }
  std::ostringstream rel;
  uint64_t total_written = 0, total_lost = 0;
  for (size_t i = 0; i < counts.size(); ++i) {
    const auto f = ajar::soak::ReliableCount::between(mark_a[i], mark_b[i]);
    total_written += f.written;
    if (f.lost != 0) total_lost += static_cast<uint64_t>(std::llabs(f.lost));
    if (f.lost != 0) { problems.push_back(counts[i]->topic() + ": " + std::to_string(f.lost) + " reliable samples lost"); pass = false; }
    if (f.writers_changed) { problems.push_back(counts[i]->topic() + ": a writer went during the soak"); pass = false; }
    rel << (i ? ",\n" : "") << "    " << json_string(counts[i]->topic()) << ": {\"written\": " << f.written
        << ", \"received\": " << f.received << ", \"lost\": " << f.lost << ", \"writers\": " << f.writers
        << ", \"writers_changed\": " << (f.writers_changed ? "true" : "false") << "}";
  }
  if (warmed && total_written == 0) { problems.push_back("no reliable sample was written after the warm-up"); pass = false; }
  const double sim_run = sim_b - sim_a;
  std::ostringstream rates;
  size_t k = 0;
  for (const auto& [topic, n] : written_b) {
    const auto it = written_a.find(topic);
    const uint64_t before = it == written_a.end() ? 0 : it->second;
    rates << (k++ ? ",\n" : "") << "    " << json_string(topic) << ": " << number(sim_run > 0 ? static_cast<double>(n - before) / sim_run : 0);
  }
  // Every sensor at full rate: the 1 kHz F/T and arm state, the 30 Hz Kinect (per sim second).
  auto rate_of = [&](const std::string& topic) {
    const auto b = written_b.find(topic);
    const auto a = written_a.find(topic);
    if (b == written_b.end() || sim_run <= 0) return 0.0;
    return static_cast<double>(b->second - (a == written_a.end() ? 0 : a->second)) / sim_run;
  };
  for (const auto& [topic, want] : std::vector<std::pair<std::string, double>>{{"hw/ft/raw", 1000}, {"hw/arm/state", 1000},
                                                                              {"hw/kinect/frame", 30}, {"ft/wrench_world", 1000}}) {
    const double got = rate_of(topic);
    if (warmed && got < 0.95 * want) {
      problems.push_back(topic + " at " + number(got) + " per sim s, not the " + number(want) + " of the device");
      pass = false;
    }
  }
  if (warmed && sim_run <= 0) { problems.push_back("sim time did not advance after the warm-up"); pass = false; }

  std::ostringstream json;
  json << "{\n  \"benchmark\": \"bench_soak\",\n  \"date\": " << json_string(date) << ",\n  \"deployment\": "
       << json_string(o.deployment) << ",\n  \"domain\": " << o.domain << ",\n  \"smoke\": " << (o.smoke ? "true" : "false")
       << ",\n  \"warmup_s\": " << number(o.warmup) << ",\n  \"measured_s\": " << number(o.seconds)
       << ",\n  \"wall_s\": " << number(wall) << ",\n  \"sim_s_measured\": " << number(sim_run)
       << ",\n  \"sim_s_at_warmup\": " << number(sim_a) << ",\n  \"rtf\": " << number(o.seconds > 0 ? sim_run / o.seconds : 0)
       << ",\n  \"nproc\": " << std::thread::hardware_concurrency() << ",\n  \"loadavg_start\": " << json_string(load_start)
       << ",\n  \"loadavg_end\": " << json_string(load_end) << ",\n  \"task_outcome\": " << json_string(record.outcome)
       << ",\n  \"task_events\": " << record.events.size() << ",\n  \"final_event_kind\": " << (verdict ? verdict->kind() : -1)
       << ",\n  \"final_event_sim_s\": " << (verdict ? number(ajar::eval::seconds(verdict->header().stamp())) : std::string("null"))
       << ",\n  \"max_rss_growth_pct\": " << number(o.max_rss_growth)
       << ",\n  \"reliable_written\": " << total_written << ",\n  \"reliable_lost\": " << total_lost
       << ",\n  \"pass\": " << (pass ? "true" : "false") << ",\n  \"problems\": [";
  for (size_t i = 0; i < problems.size(); ++i) json << (i ? ", " : "") << json_string(problems[i]);
  json << "],\n  \"components\": {\n" << comps.str() << "\n  },\n  \"reliable\": {\n" << rel.str()
       << "\n  },\n  \"rates_per_sim_s\": {\n" << rates.str() << "\n  }\n}\n";
  if (!o.json.empty()) {
    if (fs::path(o.json).has_parent_path()) fs::create_directories(fs::path(o.json).parent_path());
    std::ofstream(o.json) << json.str();
  }

  std::cout << "bench_soak: " << number(wall) << " s wall, " << number(sim_run) << " s of sim time measured (RTF "
            << number(o.seconds > 0 ? sim_run / o.seconds : 0) << "), load " << load_start << " -> " << load_end << "\n";
  std::cout << "  task: outcome '" << record.outcome << "', " << record.events.size() << " task/event samples"
            << (verdict ? ", final at " + number(ajar::eval::seconds(verdict->header().stamp())) + " s of sim time" : "") << "\n";
  std::cout << "  reliable samples after the warm-up: " << total_written << " written, " << total_lost << " lost\n";
  for (const auto& s : series) {
    if (s.samples.size() < 2 || s.warm_index + 1 >= s.samples.size()) continue;
    const auto& w = s.samples[s.warm_index];
    const auto& e = s.samples.back();
    std::printf("  %-11s RSS %7lld -> %7lld kB (%+.2f %%)  fds %3lld -> %3lld  threads %3lld -> %3lld\n", s.name.c_str(),
                static_cast<long long>(w.rss_kb), static_cast<long long>(e.rss_kb),
                100.0 * static_cast<double>(e.rss_kb - w.rss_kb) / static_cast<double>(w.rss_kb), static_cast<long long>(w.fds),
                static_cast<long long>(e.fds), static_cast<long long>(w.threads), static_cast<long long>(e.threads));
  }
  for (const auto& p : problems) std::cout << "  FAIL: " << p << "\n";
  std::cout << (pass ? "bench_soak: PASS" : "bench_soak: FAIL") << " (" << o.json << ")\n";
  std::error_code ec;
  if (pass) fs::remove_all(work, ec);  // kept on a failure: the launch log says why
  return pass ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{"bench_soak: every sensor at full rate through every component; reliable samples lost, RSS, descriptors, threads"};
  app.add_option("--deployment", o.deployment, "deployment to soak (from the source root)");
  app.add_option("--bin-dir", o.bin_dir, "where ajar and ajar_<kind> are");
  app.add_option("--json", o.json, "where the figures go");
  app.add_option("--seconds", o.seconds, "measured wall seconds after the warm-up")->check(CLI::PositiveNumber);
  app.add_option("--warmup", o.warmup, "wall seconds before the measurement starts")->check(CLI::NonNegativeNumber);
  app.add_option("--interval", o.interval, "wall seconds between /proc samples")->check(CLI::PositiveNumber);
  app.add_option("--max-rss-growth", o.max_rss_growth, "largest RSS growth after the warm-up [%]");
  app.add_option("--domain", o.domain, "DDS domain (default 206, --smoke 207)")->check(CLI::Range(0, ajar::test::domain::kMaxDomain));
  app.add_flag("--smoke", o.smoke, "a short run: assert no loss, the rates and the measurements, not the memory");
  CLI11_PARSE(app, argc, argv);
  if (o.smoke && app.count("--domain") == 0) o.domain = ajar::test::domain::kSoakSmoke;
  try {
    return run(o);
  } catch (const std::exception& e) {
    std::cerr << "bench_soak: " << e.what() << "\n";
    return 1;
  }
}
