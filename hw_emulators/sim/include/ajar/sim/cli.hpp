// Verbs of the emulated world for the `ajar` command line (linked into it by the CLI):
//   ajar world random --seed S -o FILE [--robot PATH]   draw a random world file
#pragma once

namespace CLI { class App; }

namespace ajar::sim {
void add_cli_verbs(CLI::App& app);
}  // namespace ajar::sim
