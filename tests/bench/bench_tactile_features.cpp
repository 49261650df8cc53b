// Tactile throughput on one core (issue 3 target: >= 50,000 frames/s; the device rate is >= 100 Hz).
// One frame = 112 raw counts -> calibration -> moments of the 4 pads -> 2 pairs and totals,
// on frames with a moving elliptical contact on every pad. Prints frames/s; exits 1 when the
// figure misses the target. Rates from the thread's CPU time (stable on a shared machine) and wall time.
//   build-<you>/bin/bench_tactile_features [frames]
#include <time.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "ajar/tactile/features.hpp"

namespace {

using namespace ajar::tactile;
using Clock = std::chrono::steady_clock;

double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

std::vector<std::array<std::uint16_t, kCells>> make_frames(std::size_t n) {
  std::vector<std::array<std::uint16_t, kCells>> frames(n);
  for (std::size_t f = 0; f < n; ++f) {
    const double th = 0.01 * f, xc = 1.5 + 0.5 * std::sin(0.003 * f), yc = 3.0 + std::cos(0.002 * f);
    for (std::size_t m = 0; m < kModules; ++m) {
      for (std::size_t r = 0; r < kRows; ++r) {
        for (std::size_t c = 0; c < kColumns; ++c) {
          const double dx = c - xc, dy = r - yc;
          const double u = std::cos(th) * dx + std::sin(th) * dy, v = -std::sin(th) * dx + std::cos(th) * dy;
          const double kpa = 150.0 * std::exp(-0.5 * (u * u / 1.5 + v * v / 0.4)) + (m + r + c) % 3;
          frames[f][cell_index(m, r, c)] = static_cast<std::uint16_t>(std::lround(kpa / (250.0 / 4095.0)));
        }
      }
    }
  }
  return frames;
}

}  // namespace

int main(int argc, char** argv) {
  const std::size_t n = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 1'000'000;
  const std::vector<std::array<std::uint16_t, kCells>> frames = make_frames(1024);
  const TactileProcessor proc{TactileConfig{}};
  CalibratedFrame frame;
  Features features;
  double sink = 0.0;
  const auto t0 = Clock::now();
  const double cpu0 = thread_cpu_seconds();
  for (std::size_t i = 0; i < n; ++i) {
    proc.process(frames[i & 1023], 0.035, frame, features);
    sink += features.modules[i & 3].theta + features.pairs[i & 1].phi;
  }
  const double cpu = thread_cpu_seconds() - cpu0;
  const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  const double rate = n / cpu;
  constexpr double kTarget = 50'000.0;
  std::printf("%-40s %10.0f frames/s CPU (%.2f us/frame), %10.0f frames/s wall; target %.0f: %s\n",
              "tactile calibration + features (4 pads)", rate, 1e6 * cpu / n, n / wall, kTarget,
              rate >= kTarget ? "met" : "NOT MET");
  std::printf("(checksum %g)\n", sink);
  return rate >= kTarget ? 0 : 1;
}
