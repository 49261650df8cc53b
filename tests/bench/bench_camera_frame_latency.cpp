// camera/frame delivery latency, process to process (issue 3 target: p99 < 0.5 ms zero-copy; a
// copying transport needs milliseconds). A 640 x 480 ajar::msg::CameraFrame (1.8 MB) at 30 Hz,
// one writer process (this one) and one reader process (this binary re-run with --reader), for:
//   zero-copy  deployments/qos/ajar_qos.xml "camera_frame": data sharing, the writer fills a
//              loaned sample, the reader reads it in place
//   shm-copy   tests/bench/bench_camera_qos.xml "camera_frame_copy" (data sharing off) over the
//              shared-memory transport only: serialised, copied in and out
//   udp-copy   the same over UDPv4 loopback only
// Latency = reader callback time - the CLOCK_MONOTONIC time the writer stamped into the frame just
// before publishing (one clock for both processes on one host). Frame filling is not counted.
// Prints p50, p99, max and the lost frames per path, and the p99 ratio copy / zero-copy; exits 1
// when the zero-copy p99 misses 0.5 ms. Run from the source root:
//   build-<you>/bin/bench_camera_frame_latency [--frames N] [--domain D]
#include <signal.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "ajar/CameraFramePubSubTypes.h"
#include "../support/domains.hpp"
#include "ajar/runtime/participant.hpp"

namespace {

using namespace std::chrono_literals;
using Frame = ajar::msg::CameraFrame;
using FramePubSub = ajar::msg::CameraFramePubSubType;

struct Path {
  const char* name;
  const char* qos_file;             // relative to the source root
  const char* participant_profile;  // empty = the file's ajar_participant (UDPv4), else Fast DDS defaults
  const char* endpoint_profile;
  bool loan;
};

const Path kPaths[] = {
    {"zero-copy", "deployments/qos/ajar_qos.xml", "", "camera_frame", true},
    {"shm-copy", "tests/bench/bench_camera_qos.xml", "bench_shm_only", "camera_frame_copy", false},
    {"udp-copy", "tests/bench/bench_camera_qos.xml", "bench_udp_only", "camera_frame_copy", false},
};

std::int64_t monotonic_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

std::unique_ptr<ajar::runtime::Participant> make_participant(const Path& p, int domain) {
  ajar::runtime::ParticipantOptions o;
  o.domain_id = static_cast<std::uint32_t>(domain);
  o.qos_file = p.qos_file;
  o.participant_profile = p.participant_profile;
  o.name = std::string("bench_camera_") + p.name;
  return std::make_unique<ajar::runtime::Participant>(o);
}

// Reader process: prints "<sequence> <latency ns>" per frame on stdout until killed.
int run_reader(const Path& p, int domain) {
  auto participant = make_participant(p, domain);
  auto reader = participant->make_reader<FramePubSub>("bench/camera/frame", p.endpoint_profile, [](const Frame& f) {
    const std::int64_t now = monotonic_ns();
    const std::int64_t sent = static_cast<std::int64_t>(f.stamp().sec()) * 1'000'000'000 + f.stamp().nanosec();
    std::printf("%u %lld\n", f.sequence_number(), static_cast<long long>(now - sent));
    std::fflush(stdout);
  });
  std::printf("ready\n");
  std::fflush(stdout);
  pause();  // until SIGTERM from the writer process
  return 0;
}

struct Result {
  double p50_ms = 0, p99_ms = 0, max_ms = 0;
  int received = 0, sent = 0;
  bool ok = false;
};

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * (v.size() - 1) + 0.5))];
}

Result run_writer(const char* self, const Path& p, int domain, int frames) {
  Result r;
  int out[2];
  if (pipe(out) != 0) return r;
  const pid_t child = fork();
  if (child == 0) {
    dup2(out[1], 1);
    close(out[0]);
    close(out[1]);
    const std::string d = std::to_string(domain);
    execl(self, self, "--reader", p.name, "--domain", d.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  close(out[1]);
  FILE* from_reader = fdopen(out[0], "r");
  std::vector<double> latencies_ms;
  std::thread collector([&] {
    char line[128];
    while (std::fgets(line, sizeof line, from_reader) != nullptr) {
      unsigned sequence = 0;
      long long ns = 0;
      if (std::sscanf(line, "%u %lld", &sequence, &ns) == 2 && sequence != 0xFFFFFFFFu) {
        latencies_ms.push_back(ns * 1e-6);
      }
    }
  });

  auto participant = make_participant(p, domain);
  auto writer = participant->make_writer<FramePubSub>("bench/camera/frame", p.endpoint_profile);
  if (!writer->wait_for_matched(1, 30s)) {
    std::fprintf(stderr, "%s: the reader process did not match within 30 s\n", p.name);
  } else {
    auto unloaned = std::make_unique<Frame>();
    // Warm-up frames (discovery of the data-sharing segment, first allocations) are not counted:
    // their sequence number is 0xFFFFFFFF.
    const int warmup = 10;
    auto next = std::chrono::steady_clock::now();
    for (int i = -warmup; i < frames; ++i) {
      next += std::chrono::nanoseconds(33'333'333);  // 30 Hz, as the Kinect
      std::this_thread::sleep_until(next);
      Frame* f = p.loan ? writer->loan() : unloaned.get();
      if (f == nullptr) {
        std::fprintf(stderr, "%s: the writer gives no loan (profile without data sharing?)\n", p.name);
        break;
      }
      const std::uint16_t depth = static_cast<std::uint16_t>(800 + (i & 1023));
      std::fill(f->depth_mm().begin(), f->depth_mm().end(), depth);
      std::memset(f->rgb().data(), i & 0xFF, f->rgb().size());
      f->width(640);
      f->height(480);
      f->sequence_number(i < 0 ? 0xFFFFFFFFu : static_cast<std::uint32_t>(i));
      const std::int64_t now = monotonic_ns();
      f->stamp().sec(static_cast<std::int32_t>(now / 1'000'000'000));
      f->stamp().nanosec(static_cast<std::uint32_t>(now % 1'000'000'000));
      if (p.loan) {
        writer->publish_loan(f);
      } else {
        writer->publish(*f);
      }
      if (i >= 0) ++r.sent;
    }
  }
  // The last frames' lines arrive within a few frame periods; the reader is then stopped.
  std::this_thread::sleep_for(300ms);
  kill(child, SIGTERM);
  waitpid(child, nullptr, 0);
  collector.join();
  fclose(from_reader);
  r.received = static_cast<int>(latencies_ms.size());
  if (!latencies_ms.empty()) {
    r.p50_ms = percentile(latencies_ms, 0.50);
    r.p99_ms = percentile(latencies_ms, 0.99);
    r.max_ms = *std::max_element(latencies_ms.begin(), latencies_ms.end());
    r.ok = true;
  }
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  int frames = 300, domain = ajar::test::domain::kBenchCameraFirst;
  const char* reader_path = nullptr;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--frames" && i + 1 < argc) frames = std::atoi(argv[++i]);
    else if (a == "--domain" && i + 1 < argc) domain = std::atoi(argv[++i]);
    else if (a == "--reader" && i + 1 < argc) reader_path = argv[++i];
    else {
      std::fprintf(stderr, "usage: %s [--frames N] [--domain D]   (run from the source root)\n", argv[0]);
      return 2;
    }
  }
  if (reader_path != nullptr) {
    for (const Path& p : kPaths) {
      if (std::string(p.name) == reader_path) return run_reader(p, domain);
    }
    return 2;
  }
  std::printf("camera/frame: 640 x 480 CameraFrame (%zu bytes) at 30 Hz, %d frames per path, process to process\n",
              sizeof(Frame), frames);
  std::printf("%-10s %10s %10s %10s %14s\n", "path", "p50 [ms]", "p99 [ms]", "max [ms]", "received/sent");
  Result results[3];
  static_assert(ajar::test::domain::kBenchCameraCount == 3, "one domain per path");
  for (int k = 0; k < 3; ++k) {
    // Each path on its own domain, so no leftover discovery of the previous one interferes.
    results[k] = run_writer(argv[0], kPaths[k], domain + k, frames);
    const Result& r = results[k];
    std::printf("%-10s %10.3f %10.3f %10.3f %8d/%d\n", kPaths[k].name, r.p50_ms, r.p99_ms, r.max_ms, r.received, r.sent);
    std::fflush(stdout);
  }
  if (results[0].ok) {
    for (int k = 1; k < 3; ++k) {
      if (results[k].ok) {
        std::printf("ratio %s / zero-copy: p50 %.1fx, p99 %.1fx\n", kPaths[k].name,
                    results[k].p50_ms / results[0].p50_ms, results[k].p99_ms / results[0].p99_ms);
      }
    }
  }
  // p99 at 30 Hz is the scheduling of the reader's listener thread as much as the transport: say
  // how busy the machine was.
  double load[1] = {0};
  if (getloadavg(load, 1) == 1) {
    std::printf("load average %.1f on %ld cores during the run\n", load[0], sysconf(_SC_NPROCESSORS_ONLN));
  }
  const bool met = results[0].ok && results[0].p99_ms < 0.5;
  std::printf("target zero-copy p99 < 0.5 ms: %s\n", met ? "met" : "MISSED");
  return met ? 0 : 1;
}
