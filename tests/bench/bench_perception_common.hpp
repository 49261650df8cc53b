#pragma once
// Shared by the perception benchmarks: CPU time of this thread (what one core spends, whatever the
// machine's load) next to wall time, and the knowledge base (loaded with --kb FILE, else built,
// and then written to --save FILE if given).
#include <time.h>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "ajar/perception/kb_builder.hpp"
#include "ajar/perception/template_library.hpp"
#include "config/knowledge_base.pb.h"

namespace ajar::perception::bench {

inline double thread_cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}
inline double wall_ms() {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

inline double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5)];
}

inline std::shared_ptr<const TemplateLibrary> library_from_args(int argc, char** argv) {
  for (int i = 1; i + 1 < argc; ++i)
    if (std::string(argv[i]) == "--kb") return TemplateLibrary::load(argv[i + 1]);
  std::cout << "building the knowledge base (pass --kb FILE to reuse one from `ajar kb build`) ...\n";
  const double t0 = wall_ms();
  auto kb = build_knowledge_base(KbBuildOptions{}, nullptr);
  std::cout << "  " << kb.generator() << " in " << (wall_ms() - t0) / 1000.0 << " s\n";
  for (int i = 1; i + 1 < argc; ++i)
    if (std::string(argv[i]) == "--save") save_knowledge_base(kb, argv[i + 1]);
  return std::make_shared<const TemplateLibrary>(kb);
}

inline int int_arg(int argc, char** argv, const std::string& name, int def) {
  for (int i = 1; i + 1 < argc; ++i)
    if (argv[i] == name) return std::stoi(argv[i + 1]);
  return def;
}

}  // namespace ajar::perception::bench
