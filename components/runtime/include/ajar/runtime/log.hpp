// Logging: spdlog, one logger per component name, lines to stderr as
//   [12:00:01.123] [component] [warning] message
// `ajar launch` prefixes each child's lines again with its name, so loggers stay short.
#pragma once

#include <memory>
#include <string>

#include <spdlog/spdlog.h>

namespace ajar::runtime {

/// The logger called `name`, created on first use (thread-safe, stderr).
std::shared_ptr<spdlog::logger> logger(const std::string& name);
/// "trace", "debug", "info", "warn", "error", "off"; unknown names keep the level.
void set_log_level(const std::string& level);

}  // namespace ajar::runtime
