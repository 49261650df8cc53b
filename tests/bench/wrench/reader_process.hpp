// The reader side of one bench_wrench_latency round, in a process of its own (the benchmark
// re-run with --reader PATH): it holds one reader of the path, records every sample received
// (sequence, latency) in preallocated memory, and reports on stdout:
//   "matched"                   once the reader sees the writer;
//   then, after "stop" on stdin, one "<sequence> <latency ns>" line per sample received,
//   "cpu <s>"                   the process's CPU time from "matched" to "stop" (all threads),
//   "end".
// An error is one "error <what>" line and exit code 1.
#pragma once

#include <sys/resource.h>

#include <cstddef>
#include <functional>
#include <memory>

#include "stacks.hpp"

namespace ajar::bench::wrench {

/// CPU time (user + system) of a getrusage() result [s].
double cpu_seconds(const rusage& u);

/// Runs the reader of path `name`, made by `make_reader` with the recorder as its sink, for at
/// most `capacity` samples. Returns the process's exit code.
int run_reader_process(const char* name, const std::function<std::unique_ptr<Reader>(Sink&)>& make_reader,
                       std::size_t capacity);

}  // namespace ajar::bench::wrench
