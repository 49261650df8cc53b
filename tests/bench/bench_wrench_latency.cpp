// ft/wrench at 1 kHz from one process to another (issue 18): ajar's runtime against raw Fast DDS
// and Cyclone DDS in one run (tests/bench/wrench/stacks.hpp says what each path is), so the
// ratios hold on a noisy machine:
//   - the paths run in rounds, interleaved (round r starts at path r), each round a fresh writer
//     here and a fresh reader process (this binary re-run with --reader, fork + exec);
//   - latency = the reader's CLOCK_MONOTONIC when the sample is in its hands - the writer's
//     CLOCK_MONOTONIC stamped into the sample just before write() (one system-wide clock);
//   - lost = written - received over the measured samples (best effort: a late reader thread
//     loses what its history of 20 could not hold); warm-up samples are not counted;
//   - CPU time per sample of the writer and the reader process (getrusage over the sending): what the
//     path costs, nearly independent of how loaded the machine is.
// Prints one table, the ratios ajar / raw Fast DDS (goal <= 1.2) and ajar / Cyclone p99 (goal
// <= 1), and with --json FILE writes them for tests/bench/run.sh. Exits 1 when a path received
// less than half its samples (something is broken), 0 otherwise; --require-goals makes a missed
// goal exit 1 too. Run from the source root (or give --source-root):
//   build/bin/bench_wrench_latency [--samples N] [--rounds R] [--rate HZ] [--domain D]
//                                  [--json FILE] [--require-goals] [--rt PRIO]
// --rt PRIO runs both processes (every thread) SCHED_FIFO: the floor of each path without the
// run queue of a shared machine in it. --paths ajar/udp,fastdds/udp runs only those;
// --reader-wrapper "valgrind --tool=callgrind" starts each reader process under that command
// (a profile of the receiving side; lower --rate so the profiled reader keeps up).
#include <sched.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "../support/domains.hpp"
#include "wrench/reader_process.hpp"
#include "wrench/stacks.hpp"

namespace {

using namespace ajar::bench::wrench;

struct Path {
  const char* name;
  Stack stack;
  Transport transport;
  const char* profile = "sensor_1khz";  // Fast DDS endpoint profile (ft/wrench's, ajar_qos.xml)
  bool probe = false;                   // run only when --paths names it
};

const Path kPaths[] = {
    {"ajar/udp", Stack::kAjar, Transport::kUdp},
    {"fastdds/udp", Stack::kFastDds, Transport::kUdp},
    {"cyclone/udp", Stack::kCyclone, Transport::kUdp},
    {"ajar/shm", Stack::kAjar, Transport::kShm},
    {"fastdds/shm", Stack::kFastDds, Transport::kShm},
    // The control: raw Fast DDS against itself. Its ratio to fastdds/udp is what the machine's
    // noise alone does to a ratio in this run (1.00x on a quiet machine).
    {"fastdds-again/udp", Stack::kFastDds, Transport::kUdp},
    {"floor/pipe", Stack::kFloor, Transport::kPipe},
    // Probe, not a comparison: raw Fast DDS with sensor_1khz but no deadline (bench_wrench_qos.xml),
    // to see what the deadline timer costs (Fast DDS restarts it on every sample).
    {"fastdds-nodeadline/udp", Stack::kFastDds, Transport::kUdp, "bench_sensor_1khz_no_deadline", true},
};
constexpr int kPathCount = sizeof(kPaths) / sizeof(kPaths[0]);
static_assert(kPathCount <= ajar::test::domain::kBenchWrenchCount, "one domain per path");

constexpr std::uint32_t kWarmup = 200;  // first samples of a round: discovery settling, first allocations

struct Options {
  int samples = 6000;  // per path, over all rounds
  int rounds = 6;
  double rate_hz = 1000;
  int domain = ajar::test::domain::kBenchWrenchFirst;
  std::string source_root = ".";
  std::string json;
  bool require_goals = false;
  int rt_priority = 0;  // > 0: SCHED_FIFO at this priority for both processes and all their threads
  std::string paths;           // comma-separated path names; empty = all
  std::string reader_wrapper;  // words put before the reader's command line (a profiler)
};

bool named(const Options& o, const char* name) {
  const std::string list = "," + o.paths + ",";
  return list.find("," + std::string(name) + ",") != std::string::npos;
}

std::unique_ptr<Writer> make_writer(const Path& p, int domain, const std::string& root) {
  if (p.stack == Stack::kCyclone) return make_cyclone_writer(domain);
  if (p.stack == Stack::kFloor) return make_floor_writer(domain);
  return make_fastdds_writer(p.stack, p.transport, domain, root, p.profile);
}

std::unique_ptr<Reader> make_reader(const Path& p, int domain, const std::string& root, Sink& sink) {
  if (p.stack == Stack::kCyclone) return make_cyclone_reader(domain, sink);
  if (p.stack == Stack::kFloor) return make_floor_reader(domain, sink);
  return make_fastdds_reader(p.stack, p.transport, domain, root, p.profile, sink);
}

bool selected(const Options& o, const Path& p) { return o.paths.empty() ? !p.probe : named(o, p.name); }

// ---- reader process ------------------------------------------------------------------------

// The reader process (wrench/reader_process.hpp says its protocol on stdout).
int run_reader(const Path& p, const Options& o, int samples) {
  return run_reader_process(
      p.name, [&](Sink& sink) { return make_reader(p, o.domain, o.source_root, sink); },
      static_cast<std::size_t>(samples) + kWarmup + 64);
}

// ---- writer (this process) -----------------------------------------------------------------

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * (v.size() - 1) + 0.5))];
}

struct Figures {
  std::vector<double> latency_us;  // measured samples received, all rounds
  std::vector<double> round_p99_us;  // each round's own p99
  std::vector<double> write_us;    // time inside write() per measured sample
  long sent = 0, received = 0, late_periods = 0;
  long written_all = 0;  // warm-up included: the CPU windows cover them
  double writer_cpu_s = 0, reader_cpu_s = 0;
  std::string error;
};

void sleep_until_ns(std::int64_t t) {
  timespec ts{static_cast<time_t>(t / 1'000'000'000), static_cast<long>(t % 1'000'000'000)};
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
}

// One round of one path: a reader process, a writer here, `samples` measured samples.
void run_round(const char* self, const Path& p, const Options& o, int domain, int samples, Figures& f) {
  ajar::test::domain::Claim claim(domain);
  if (!claim.ok()) {
    f.error = claim.error();
    return;
  }
  int to_child[2], from_child[2];
  if (pipe(to_child) != 0 || pipe(from_child) != 0) {
    f.error = "pipe failed";
    return;
  }
  const std::string d = std::to_string(domain), n = std::to_string(samples);
  const pid_t child = fork();
  if (child == 0) {
    dup2(to_child[0], 0);
    dup2(from_child[1], 1);
    for (int fd : {to_child[0], to_child[1], from_child[0], from_child[1]}) close(fd);
    std::vector<std::string> words;
    for (std::size_t at = 0; at < o.reader_wrapper.size();) {
      const std::size_t end = std::min(o.reader_wrapper.find(' ', at), o.reader_wrapper.size());
      if (end > at) words.push_back(o.reader_wrapper.substr(at, end - at));
      at = end + 1;
    }
    for (const char* w : {self, "--reader", p.name, "--domain", d.c_str(), "--samples", n.c_str(), "--source-root",
                          o.source_root.c_str()}) {
      words.emplace_back(w);
    }
    std::vector<char*> argv;
    for (std::string& w : words) argv.push_back(w.data());
    argv.push_back(nullptr);
    execvp(argv[0], argv.data());
    std::printf("error cannot start the reader %s: %s\n", argv[0], std::strerror(errno));
    _exit(127);
  }
  close(to_child[0]);
  close(from_child[1]);
  FILE* to_reader = fdopen(to_child[1], "w");
  FILE* from_reader = fdopen(from_child[0], "r");
  char line[256] = "";

  std::unique_ptr<Writer> writer;
  try {
    writer = make_writer(p, domain, o.source_root);
    if (!writer->wait_matched(30)) f.error = std::string(p.name) + ": no reader matched the writer within 30 s";
  } catch (const std::exception& e) {
    f.error = e.what();
  }
  // The reader says when it has matched too: each side sees matching on its own, and a sample
  // written before the reader matched is not delivered to a volatile reader.
  if (f.error.empty() && (std::fgets(line, sizeof line, from_reader) == nullptr || std::strncmp(line, "matched", 7) != 0)) {
    f.error = std::string(p.name) + ": reader process: " + (line[0] != '\0' ? line : "exited");
  }
  std::vector<std::int64_t> write_ns;
  if (f.error.empty()) {
    write_ns.reserve(static_cast<std::size_t>(samples));
    rusage self0{}, self1{};
    getrusage(RUSAGE_SELF, &self0);
    const std::int64_t period = static_cast<std::int64_t>(1e9 / o.rate_hz);
    std::int64_t next = monotonic_ns();
    const std::uint32_t total = kWarmup + static_cast<std::uint32_t>(samples);
    for (std::uint32_t seq = 0; seq < total; ++seq) {
      next += period;
      sleep_until_ns(next);
      const std::int64_t t0 = monotonic_ns();
      if (t0 - next > period) {  // the writer thread was held off a whole period: do not burst
        ++f.late_periods;
        next = t0;
      }
      const bool ok = writer->write(seq);
      if (seq >= kWarmup) {
        write_ns.push_back(monotonic_ns() - t0);
        if (ok) ++f.sent;
      }
    }
    getrusage(RUSAGE_SELF, &self1);
    f.writer_cpu_s += cpu_seconds(self1) - cpu_seconds(self0);
    f.written_all += total;
    // Grace for the last samples in flight (best effort: what has not come in 100 ms is lost).
    sleep_until_ns(monotonic_ns() + 100'000'000);
  }
  std::fputs("stop\n", to_reader);
  std::fflush(to_reader);
  std::vector<bool> seen(static_cast<std::size_t>(samples), false);
  const std::size_t first_of_round = f.latency_us.size();
  while (std::fgets(line, sizeof line, from_reader) != nullptr && std::strncmp(line, "end", 3) != 0) {
    unsigned seq = 0;
    long long ns = 0;
    double cpu = 0;
    if (std::sscanf(line, "cpu %lf", &cpu) == 1) {
      f.reader_cpu_s += cpu;
      continue;
    }
    if (std::sscanf(line, "%u %lld", &seq, &ns) != 2 || seq < kWarmup || seq >= kWarmup + static_cast<unsigned>(samples))
      continue;
    if (seen[seq - kWarmup]) continue;  // a duplicate would not be a second sample
    seen[seq - kWarmup] = true;
    f.latency_us.push_back(ns * 1e-3);
    ++f.received;
  }
  if (f.latency_us.size() > first_of_round) {
    f.round_p99_us.push_back(
        percentile(std::vector<double>(f.latency_us.begin() + static_cast<long>(first_of_round), f.latency_us.end()), 0.99));
  }
  writer.reset();
  fclose(to_reader);
  fclose(from_reader);
  int status = 0;
  waitpid(child, &status, 0);
  if (f.error.empty() && !(WIFEXITED(status) && WEXITSTATUS(status) == 0)) {
    f.error = std::string(p.name) + ": the reader process ended with status " + std::to_string(status);
  }
  for (std::int64_t w : write_ns) f.write_us.push_back(w * 1e-3);
}

struct Summary {
  double p50 = 0, p99 = 0, max = 0, write_p50 = 0, writer_cpu_us = 0, reader_cpu_us = 0;
  double round_p99 = 0;  // median over the rounds of each round's p99: one disturbed round does not set it
};

Summary summarise(const Figures& f) {
  Summary s;
  s.p50 = percentile(f.latency_us, 0.50);
  s.p99 = percentile(f.latency_us, 0.99);
  s.round_p99 = percentile(f.round_p99_us, 0.5);
  s.max = f.latency_us.empty() ? 0 : *std::max_element(f.latency_us.begin(), f.latency_us.end());
  s.write_p50 = percentile(f.write_us, 0.50);
  // Per sample written, warm-up included (the CPU windows span them).
  const double per = f.written_all > 0 ? 1e6 / static_cast<double>(f.written_all) : 0;
  s.writer_cpu_us = f.writer_cpu_s * per;
  s.reader_cpu_us = f.reader_cpu_s * per;
  return s;
}

int index_of(const char* name) {
  for (int k = 0; k < kPathCount; ++k) {
    if (std::strcmp(kPaths[k].name, name) == 0) return k;
  }
  return -1;
}

bool parse(int argc, char** argv, Options& o, const char*& reader_path) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has = i + 1 < argc;
    if (a == "--samples" && has) o.samples = std::atoi(argv[++i]);
    else if (a == "--rounds" && has) o.rounds = std::atoi(argv[++i]);
    else if (a == "--rate" && has) o.rate_hz = std::atof(argv[++i]);
    else if (a == "--domain" && has) o.domain = std::atoi(argv[++i]);
    else if (a == "--source-root" && has) o.source_root = argv[++i];
    else if (a == "--json" && has) o.json = argv[++i];
    else if (a == "--reader" && has) reader_path = argv[++i];
    else if (a == "--require-goals") o.require_goals = true;
    else if (a == "--rt" && has) o.rt_priority = std::atoi(argv[++i]);
    else if (a == "--paths" && has) o.paths = argv[++i];
    else if (a == "--reader-wrapper" && has) o.reader_wrapper = argv[++i];
    else return false;
  }
  return o.samples > 0 && o.rounds > 0 && o.rate_hz > 0 && o.rate_hz <= 100000 && o.rt_priority >= 0 &&
         o.rt_priority <= 99;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  const char* reader_path = nullptr;
  if (!parse(argc, argv, o, reader_path)) {
    std::fprintf(stderr,
                 "usage: %s [--samples N>0] [--rounds R>0] [--rate HZ] [--domain D] [--source-root DIR] "
                 "[--json FILE] [--require-goals] [--rt PRIO 1-99] [--paths a/udp,b/shm] [--reader-wrapper CMD]\n  (run from the source root, or give --source-root)\n",
                 argv[0]);
    return 2;
  }
  if (reader_path != nullptr) {
    const int k = index_of(reader_path);
    if (k < 0) {
      std::printf("error unknown path '%s'\n", reader_path);
      return 2;
    }
    return run_reader(kPaths[k], o, o.samples);
  }
  for (std::size_t at = 0; at < o.paths.size();) {
    const std::size_t end = std::min(o.paths.find(',', at), o.paths.size());
    if (index_of(o.paths.substr(at, end - at).c_str()) < 0) {
      std::fprintf(stderr, "--paths: no path '%s' (the paths: ajar/udp fastdds/udp cyclone/udp ajar/shm fastdds/shm "
                   "fastdds-again/udp floor/pipe fastdds-nodeadline/udp)\n",
                   o.paths.substr(at, end - at).c_str());
      return 2;
    }
    at = end + 1;
  }
  signal(SIGPIPE, SIG_IGN);  // a reader process that died is reported, not fatal here
  if (o.rt_priority > 0) {
    // Before any DDS thread exists: every thread the middleware starts inherits the policy, and
    // so does the reader process (fork and exec keep it). The paths are event driven (no busy
    // loop), so a real-time priority takes the other processes' queue wait out, not their CPU.
    sched_param sp{};
    sp.sched_priority = o.rt_priority;
    if (sched_setscheduler(0, SCHED_FIFO, &sp) != 0) {
      std::fprintf(stderr, "--rt %d: sched_setscheduler(SCHED_FIFO) failed: %s (needs CAP_SYS_NICE or an rtprio limit)\n",
                   o.rt_priority, std::strerror(errno));
      return 2;
    }
  }
  const std::string sched = o.rt_priority > 0 ? " (SCHED_FIFO " + std::to_string(o.rt_priority) + ")" : "";

  const int per_round = std::max(1, o.samples / o.rounds);
  std::printf("ft/wrench geometry_msgs/WrenchStamped at %.0f Hz, process to process: %d rounds x %d samples per path%s\n",
              o.rate_hz, o.rounds, per_round, sched.c_str());
  Figures figures[kPathCount];
  for (int r = 0; r < o.rounds; ++r) {
    for (int j = 0; j < kPathCount; ++j) {
      const int k = (r + j) % kPathCount;  // each path first in some round: no path always after the same one
      if (!figures[k].error.empty() || !selected(o, kPaths[k])) continue;
      run_round(argv[0], kPaths[k], o, o.domain + k, per_round, figures[k]);
      if (!figures[k].error.empty()) std::fprintf(stderr, "%s\n", figures[k].error.c_str());
    }
  }

  double load[1] = {0};
  getloadavg(load, 1);
  const long cores = sysconf(_SC_NPROCESSORS_ONLN);
  Summary s[kPathCount];
  std::printf("%-17s %9s %9s %9s %9s %12s %6s %10s %10s %10s\n", "path", "p50 [us]", "p99 [us]", "rp99 [us]", "max [us]", "lost/sent",
              "late", "write [us]", "cpu w [us]", "cpu r [us]");
  bool broken = false;
  for (int k = 0; k < kPathCount; ++k) {
    if (!selected(o, kPaths[k])) continue;
    const Figures& f = figures[k];
    s[k] = summarise(f);
    std::printf("%-17s %9.1f %9.1f %9.1f %9.1f %6ld/%-6ld %6ld %10.1f %10.1f %10.1f\n", kPaths[k].name, s[k].p50, s[k].p99,
                s[k].round_p99, s[k].max, f.sent - f.received, f.sent, f.late_periods, s[k].write_p50, s[k].writer_cpu_us,
                s[k].reader_cpu_us);
    if (!f.error.empty() || f.received * 2 < f.sent || f.sent == 0) broken = true;
  }
  std::printf("  rp99: median over the rounds of each round's p99;\n  late: writer periods held off by more than a period; write: p50 time inside write();\n"
              "  cpu w / cpu r: CPU time of the writer / reader process per sample (all its threads)\n");
  const auto ratio = [&](int a, int b, double Summary::*m) { return s[b].*m > 0 ? s[a].*m / s[b].*m : 0.0; };
  const int au = index_of("ajar/udp"), fu = index_of("fastdds/udp"), cu = index_of("cyclone/udp");
  const int as = index_of("ajar/shm"), fs = index_of("fastdds/shm");
  const double r_udp_p50 = ratio(au, fu, &Summary::p50), r_udp_p99 = ratio(au, fu, &Summary::p99);
  const double r_shm_p50 = ratio(as, fs, &Summary::p50), r_shm_p99 = ratio(as, fs, &Summary::p99);
  const double r_cyc_p99 = ratio(au, cu, &Summary::p99);
  const double r_udp_rp99 = ratio(au, fu, &Summary::round_p99), r_shm_rp99 = ratio(as, fs, &Summary::round_p99);
  const double r_cyc_rp99 = ratio(au, cu, &Summary::round_p99);
  const int fa = index_of("fastdds-again/udp");
  const double r_ctl_p50 = ratio(fa, fu, &Summary::p50), r_ctl_p99 = ratio(fa, fu, &Summary::p99);
  const double r_ctl_rp99 = ratio(fa, fu, &Summary::round_p99);
  const int fl = index_of("floor/pipe");
  const double r_floor_ajar = ratio(au, fl, &Summary::p50), r_floor_fastdds = ratio(fu, fl, &Summary::p50);
  const double r_floor_cyclone = ratio(cu, fl, &Summary::p50);
  const double r_udp_cpu = ratio(au, fu, &Summary::reader_cpu_us) , r_shm_cpu = ratio(as, fs, &Summary::reader_cpu_us);
  // A goal whose paths did not all run (--paths) is "not measured", never met.
  const bool have_fastdds = r_udp_p50 > 0 && r_udp_p99 > 0 && r_shm_p50 > 0 && r_shm_p99 > 0, have_cyclone = r_cyc_p99 > 0;
  const bool goal_fastdds = have_fastdds && r_udp_p50 <= 1.2 && r_udp_p99 <= 1.2 && r_shm_p50 <= 1.2 && r_shm_p99 <= 1.2;
  const bool goal_cyclone = have_cyclone && r_cyc_p99 <= 1.0;
  const auto verdict = [](bool have, bool met) { return !have ? "not measured" : met ? "met" : "MISSED"; };
  const auto json_verdict = [](bool have, bool met) { return !have ? "null" : met ? "true" : "false"; };
  std::printf("ratio ajar / fastdds:  udp p50 %.2fx p99 %.2fx (reader cpu %.2fx), shm p50 %.2fx p99 %.2fx (reader cpu %.2fx)\n",
              r_udp_p50, r_udp_p99, r_udp_cpu, r_shm_p50, r_shm_p99, r_shm_cpu);
  std::printf("ratio ajar / cyclone:  udp p99 %.2fx\n", r_cyc_p99);
  std::printf("ratio of the rounds' median p99: ajar / fastdds udp %.2fx, shm %.2fx; ajar / cyclone udp %.2fx\n",
              r_udp_rp99, r_shm_rp99, r_cyc_rp99);
  std::printf("over the floor (pipe, no middleware), p50: ajar/udp %.2fx, fastdds/udp %.2fx, cyclone/udp %.2fx\n",
              r_floor_ajar, r_floor_fastdds, r_floor_cyclone);
  std::printf("control, fastdds-again / fastdds (udp, the same code twice): p50 %.2fx, p99 %.2fx, rounds' median p99 %.2fx\n",
              r_ctl_p50, r_ctl_p99, r_ctl_rp99);
  std::printf("goal ajar within 1.2x raw Fast DDS (p50 and p99, udp and shm): %s\n", verdict(have_fastdds, goal_fastdds));
  std::printf("goal ajar p99 at or below Cyclone's (udp): %s\n", verdict(have_cyclone, goal_cyclone));
  std::printf("load average %.1f on %ld cores during the run\n", load[0], cores);

  if (!o.json.empty()) {
    FILE* j = std::fopen(o.json.c_str(), "w");
    if (j == nullptr) {
      std::fprintf(stderr, "cannot write %s: %s\n", o.json.c_str(), std::strerror(errno));
      return 1;
    }
    std::fprintf(j, "{\"benchmark\": \"wrench_latency\", \"rate_hz\": %.0f, \"rounds\": %d, \"sched\": \"%s\", \"nproc\": %ld, \"loadavg\": %.2f,\n",
                 o.rate_hz, o.rounds, o.rt_priority > 0 ? "SCHED_FIFO" : "SCHED_OTHER", cores, load[0]);
    std::fprintf(j, " \"paths\": [\n");
    const char* separator = "";
    for (int k = 0; k < kPathCount; ++k) {
      if (!selected(o, kPaths[k])) continue;
      const Figures& f = figures[k];
      std::fprintf(j,
                   "%s  {\"path\": \"wrench %s%s\", \"unit\": \"us\", \"p50\": %.2f, \"p99\": %.2f, \"round_p99_median\": %.2f, \"max\": %.2f, "
                   "\"sent\": %ld, \"lost\": %ld, \"late_periods\": %ld, \"write_p50_us\": %.2f, "
                   "\"writer_cpu_us_per_sample\": %.2f, \"reader_cpu_us_per_sample\": %.2f, \"rate_hz\": %.0f}",
                   separator,
                   kPaths[k].name, sched.c_str(), s[k].p50, s[k].p99, s[k].round_p99, s[k].max, f.sent, f.sent - f.received, f.late_periods,
                   s[k].write_p50, s[k].writer_cpu_us, s[k].reader_cpu_us, o.rate_hz);
      separator = ",\n";
    }
    std::fprintf(j, "\n");
    std::fprintf(j,
                 " ],\n \"ratios\": {\"ajar/fastdds udp p50\": %.3f, \"ajar/fastdds udp p99\": %.3f, "
                 "\"ajar/fastdds shm p50\": %.3f, \"ajar/fastdds shm p99\": %.3f, \"ajar/cyclone udp p99\": %.3f, "
                 "\"ajar/fastdds udp reader cpu\": %.3f, \"ajar/fastdds shm reader cpu\": %.3f, "
                 "\"ajar/fastdds udp round p99\": %.3f, \"ajar/fastdds shm round p99\": %.3f, \"ajar/cyclone udp round p99\": %.3f, "
                 "\"control fastdds-again/fastdds udp p50\": %.3f, \"control fastdds-again/fastdds udp p99\": %.3f, "
                 "\"control fastdds-again/fastdds udp round p99\": %.3f, \"ajar udp/floor p50\": %.3f, "
                 "\"fastdds udp/floor p50\": %.3f, \"cyclone udp/floor p50\": %.3f},\n"
                 " \"goals\": {\"ajar within 1.2x raw Fast DDS\": %s, \"ajar p99 <= Cyclone p99\": %s}}\n",
                 r_udp_p50, r_udp_p99, r_shm_p50, r_shm_p99, r_cyc_p99, r_udp_cpu, r_shm_cpu, r_udp_rp99, r_shm_rp99, r_cyc_rp99, r_ctl_p50, r_ctl_p99, r_ctl_rp99, r_floor_ajar, r_floor_fastdds, r_floor_cyclone,
                 json_verdict(have_fastdds, goal_fastdds), json_verdict(have_cyclone, goal_cyclone));
    std::fclose(j);
  }
  if (broken) {
    std::fprintf(stderr, "a path received less than half its samples, or did not run (see above)\n");
    return 1;
  }
  return o.require_goals && !(goal_fastdds && goal_cyclone) ? 1 : 0;
}
