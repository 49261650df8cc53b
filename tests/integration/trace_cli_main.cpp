// build/tests/ajar_trace_cli: the trace verbs of `ajar` (record, play, trace) in a binary of
// their own, so the trace integration tests run them as separate processes whether or not
// build/bin/ajar links ajar_trace_cli.
#include <CLI/CLI.hpp>

#include "ajar/trace/cli.hpp"

int main(int argc, char** argv) {
  CLI::App app{"ajar trace verbs (test binary)"};
  app.require_subcommand(1);
  ajar::trace::add_cli_verbs(app);
  CLI11_PARSE(app, argc, argv);
  return 0;
}
