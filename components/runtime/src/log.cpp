#include "ajar/runtime/log.hpp"

#include <mutex>

#include <spdlog/sinks/stdout_color_sinks.h>

namespace ajar::runtime {

std::shared_ptr<spdlog::logger> logger(const std::string& name) {
  static std::mutex mutex;
  std::lock_guard<std::mutex> lock(mutex);
  if (auto existing = spdlog::get(name)) return existing;
  auto l = spdlog::stderr_color_mt(name);
  l->set_pattern("[%H:%M:%S.%e] [%n] [%^%l%$] %v");
  l->set_level(spdlog::get_level());
  return l;
}

void set_log_level(const std::string& level) {
  const auto l = spdlog::level::from_str(level);
  if (l == spdlog::level::off && level != "off") return;
  spdlog::set_level(l);
}

}  // namespace ajar::runtime
