#include "reader_process.hpp"

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <vector>

namespace ajar::bench::wrench {
namespace {

// Preallocated: the listener thread only stores two numbers per sample.
class Recorder final : public Sink {
 public:
  explicit Recorder(std::size_t capacity) : sequence_(capacity), latency_ns_(capacity) {}
  void on_sample(std::uint32_t sequence, std::int64_t stamp_ns, std::int64_t received_ns) override {
    const std::size_t i = count_.fetch_add(1, std::memory_order_relaxed);
    if (i >= sequence_.size()) return;
    sequence_[i] = sequence;
    latency_ns_[i] = received_ns - stamp_ns;
  }
  void dump(FILE* out) const {
    const std::size_t n = std::min(count_.load(), sequence_.size());
    for (std::size_t i = 0; i < n; ++i) std::fprintf(out, "%u %lld\n", sequence_[i], static_cast<long long>(latency_ns_[i]));
  }

 private:
  std::vector<std::uint32_t> sequence_;
  std::vector<std::int64_t> latency_ns_;
  std::atomic<std::size_t> count_{0};
};

}  // namespace

double cpu_seconds(const rusage& u) {
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

int run_reader_process(const char* name, const std::function<std::unique_ptr<Reader>(Sink&)>& make_reader,
                       std::size_t capacity) {
  Recorder recorder(capacity);
  std::unique_ptr<Reader> reader;
  try {
    reader = make_reader(recorder);
  } catch (const std::exception& e) {
    std::printf("error %s\n", e.what());
    return 1;
  }
  if (!reader->wait_matched(30)) {
    std::printf("error %s: the reader did not match a writer within 30 s\n", name);
    return 1;
  }
  std::printf("matched\n");
  std::fflush(stdout);
  rusage u0{}, u1{};
  getrusage(RUSAGE_SELF, &u0);  // from here to "stop": the samples, not discovery
  char line[64];
  while (std::fgets(line, sizeof line, stdin) != nullptr && std::strncmp(line, "stop", 4) != 0) {
  }
  getrusage(RUSAGE_SELF, &u1);
  reader.reset();  // no callback after this point
  recorder.dump(stdout);
  std::printf("cpu %.6f\n", cpu_seconds(u1) - cpu_seconds(u0));
  std::printf("end\n");
  std::fflush(stdout);
  return 0;
}

}  // namespace ajar::bench::wrench
