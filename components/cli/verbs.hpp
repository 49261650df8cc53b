// Verbs that other parts contribute to `ajar` (record/play/trace, world, kb). Each part's CLI
// library registers its subcommands with a callback; CLI11 runs the callback of the parsed one.
#pragma once

#include <CLI/CLI.hpp>

namespace ajar::cli {

/// Adds the verbs of every part that is built (see parts.cpp, generated per build).
void add_part_verbs(CLI::App& app);
/// Runs after parsing when no built-in verb was chosen; part verbs return through their
/// callbacks by throwing CLI::RuntimeError(code) for a non-zero exit, so this returns 0.
inline int run_part_verb(CLI::App&) { return 0; }

}  // namespace ajar::cli
