// Verbs of the emulated world for the `ajar` command line (linked into it by the CLI):
//   ajar world random --seed S -o FILE [--robot PATH]   draw a random world file
#pragma once

#include <cstdint>
#include <string>

namespace CLI { class App; }

namespace ajar::sim {
void add_cli_verbs(CLI::App& app);
/// The comment block a random world file starts with: its seed and what the draw covers.
std::string world_header(uint64_t seed);
}  // namespace ajar::sim
