// F/T chain throughput on one core (issue 3 target: >= 1,000,000 samples/s; the device rate is
// 1 kHz). Measures the filter chain alone (median 7 + moving average 25, 6 axes) and the whole
// FtProcessor (saturation, filters, gravity compensation, bias, world rotation) on noisy samples
// with outliers. Prints samples/s from the thread's CPU time (the time it had a core: the
// figure that "one core" means, and stable on a shared machine) and from wall time; exits 1
// when the CPU-time figure misses the target.
//   build-<you>/bin/bench_ft_filters [samples]
#include <time.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

#include "ajar/ft_sensor/filters.hpp"
#include "ajar/ft_sensor/processor.hpp"

namespace {

using ajar::ft_sensor::Vector6;
using Clock = std::chrono::steady_clock;

double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

struct Timer {
  Clock::time_point wall0 = Clock::now();
  double cpu0 = thread_cpu_seconds();
};

std::vector<Vector6> make_input(std::size_t n) {
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 0.3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vector6> in(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t a = 0; a < 6; ++a) {
      const double base = a < 3 ? 8.0 * std::sin(1e-4 * i + a) : 0.2 * std::cos(1e-4 * i + a);
      in[i][a] = base + noise(rng) * (a < 3 ? 1.0 : 0.01) + (u(rng) < 0.01 ? 50.0 : 0.0);
    }
  }
  return in;
}

double report(const char* what, std::size_t samples, const Timer& timer, double target) {
  const double cpu = thread_cpu_seconds() - timer.cpu0;
  const double wall = std::chrono::duration<double>(Clock::now() - timer.wall0).count();
  const double rate = samples / cpu;
  std::printf("%-46s %11.0f samples/s CPU (%.1f ns/sample), %11.0f samples/s wall; target %.0f: %s\n",
              what, rate, 1e9 * cpu / samples, samples / wall, target, rate >= target ? "met" : "NOT MET");
  return rate;
}

}  // namespace

int main(int argc, char** argv) {
  const std::size_t n = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 5'000'000;
  const std::size_t distinct = 1 << 16;  // input reused cyclically: fits in cache like a live stream
  const std::vector<Vector6> in = make_input(distinct);
  constexpr double kTarget = 1e6;
  double sink = 0.0;
  bool ok = true;

  {
    ajar::ft_sensor::WrenchFilter filter(7, 25);
    const Timer timer;
    for (std::size_t i = 0; i < n; ++i) sink += filter.push(in[i & (distinct - 1)])[2];
    ok &= report("filter chain (median 7 + average 25, 6 axes)", n, timer, kTarget) >= kTarget;
  }
  {
    ajar::ft_sensor::FtProcessor proc{ajar::ft_sensor::FtConfig{}};
    proc.set_sensor_orientation(0.0, Eigen::AngleAxisd(2.5, Eigen::Vector3d(1, 0, 0)).toRotationMatrix());
    proc.request_tare();
    ajar::ft_sensor::FtOutput out;
    const Timer timer;
    for (std::size_t i = 0; i < n; ++i) {
      proc.process(1e-3 * static_cast<double>(i), in[i & (distinct - 1)], out);
      sink += out.wrench_W[0];
    }
    ok &= report("FtProcessor (saturation, filters, gravity, W)", n, timer, kTarget) >= kTarget;
  }
  std::printf("(checksum %g)\n", sink);
  return ok ? 0 : 1;
}
