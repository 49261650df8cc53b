// The whole perception pipeline per 640x480 frame, on one core: depth to points, door, handle,
// descriptor, match (recognition), and the other two strategies for comparison.
//   build/bin/bench_perception_pipeline [--kb FILE] [--frames N]
// Frames are synthetic Kinect v1 views of the catalogue's handles (rendered beforehand, not
// timed). Target: recognition median under 30 ms (the camera's 33 ms period).
#include <cstdio>

#include "ajar/perception/detector.hpp"
#include "bench_perception_common.hpp"

using namespace ajar::perception;

int main(int argc, char** argv) {
  const auto lib = bench::library_from_args(argc, argv);
  const int frames = bench::int_arg(argc, argv, "--frames", 40);
  std::vector<RenderedView> views;
  const auto& cat = synthetic::handle_catalogue();
  const auto specs = held_out_views(frames, 4242);
  for (int i = 0; i < frames; ++i) {
    const auto& m = cat[static_cast<std::size_t>(i) % cat.size()];
    if (m.type == "distractor") continue;
    views.push_back(render_handle_view(m.name, specs[static_cast<std::size_t>(i)]));
  }
  std::printf("%zu frames 640x480 (handles only), times per frame:\n", views.size());
  std::printf("%-12s %-10s %10s %10s %10s %10s\n", "strategy", "found", "cpu p50", "cpu p90", "cpu max", "wall p50");
  for (const std::string strategy : {"recognition", "geometric", "colour"}) {
    DetectorParams p;
    p.strategy = strategy;
    const auto det = make_detector(p, lib);
    std::vector<double> cpu, wall;
    int found = 0;
    for (const auto& rv : views) {
      DetectorInput in;
      in.frame = rv.frame.view();
      in.p_W_designated = rv.designated_W;
      const double c0 = bench::thread_cpu_ms(), w0 = bench::wall_ms();
      const Observation o = det->detect(in);
      cpu.push_back(bench::thread_cpu_ms() - c0);
      wall.push_back(bench::wall_ms() - w0);
      found += o.found;
    }
    std::printf("%-12s %3d/%-6zu %8.2f ms %7.2f ms %7.2f ms %7.2f ms\n", strategy.c_str(), found, views.size(),
                bench::percentile(cpu, 0.5), bench::percentile(cpu, 0.9), bench::percentile(cpu, 1.0),
                bench::percentile(wall, 0.5));
    if (strategy == "recognition")
      std::printf("  target median < 30 ms on one core: %s\n", bench::percentile(cpu, 0.5) < 30.0 ? "met" : "NOT met");
  }
  return 0;
}
