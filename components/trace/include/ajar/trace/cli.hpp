// The trace verbs of the `ajar` command, from the library ajar_trace_cli:
//   ajar record -o FILE [--all | TOPIC...] [--exclude T,...] [--duration S] [--compression C]
//   ajar play FILE [--rate R] [--loop] [--start S] [--topics T,...] [--exclude T,...] [--clock]
//   ajar trace info FILE | cat FILE [--topics ...] | check FILE
// Exit codes: 0 ok; 1 failure; 2 bad usage or unreadable file; `trace check` 3 = recovered
// (footer/summary missing, readable up to the last complete chunk), 1 = problems found.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace ajar::trace {

void add_cli_verbs(CLI::App& app);

// The verbs' bodies, for tests (write to `out`, return the exit code).
int trace_info(const std::string& file, std::ostream& out);
int trace_check(const std::string& file, std::ostream& out);
struct CatOptions {
  std::vector<std::string> topics;
  double start_s = 0;
  uint64_t limit = 0;       // 0 = all
  uint32_t max_array = 16;  // array elements printed before eliding
};
int trace_cat(const std::string& file, const CatOptions& options, std::ostream& out);

}  // namespace ajar::trace
