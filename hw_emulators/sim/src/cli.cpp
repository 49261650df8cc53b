#include "ajar/sim/cli.hpp"

#include <filesystem>
#include <fstream>
#include <iostream>

#include <CLI/CLI.hpp>
#include <google/protobuf/text_format.h>

#include "ajar/runtime/data_files.hpp"
#include "ajar/sim/random_world.hpp"
#include "ajar/sim/world_file.hpp"

namespace ajar::sim {

std::string world_header(uint64_t seed) {
  return "# Drawn by `ajar world random --seed " + std::to_string(seed) + "` (idl/config/world.proto). The draw covers\n"
         "# doors (lever turning down or up, knob of 2.4-3.5 cm, vertical pull handle; push or pull, hinge\n"
         "# left or right, closers) and drawers (horizontal bar, vertical pull handle, knob), handles at\n"
         "# 0.85-1.15 m, the robot 0.75-1.5 m before the door, up to 0.35 m to either side, yaw within\n"
         "# +-0.15 rad; 15 % locked, 10 % blocked (hw_emulators/sim/include/ajar/sim/random_world.hpp).\n";
}

void add_cli_verbs(CLI::App& app) {
  auto* world = app.add_subcommand("world", "Emulated worlds (hw_emulators/worlds)");
  world->require_subcommand(1);
  auto* random = world->add_subcommand("random", "Write a random world file: doors and drawers a building has (hw_emulators/sim/include/ajar/sim/random_world.hpp)");
  struct Args {
    uint64_t seed = 1;
    std::string out;
    // Starts are up to 1.5 m from the door: a robot with a base, which the planner drives.
    std::string robot = "hw_emulators/worlds/robots/iiwa14_mobile.pbtxt";
  };
  auto args = std::make_shared<Args>();
  random->add_option("--seed", args->seed, "random seed (same seed, same world)")->required();
  random->add_option("-o,--output", args->out, "world file to write (.pbtxt)")->required();
  random->add_option("--robot", args->robot, "robot model file, relative to the current directory")
      ->capture_default_str();
  random->callback([args] {
    namespace fs = std::filesystem;
    // The default is a path of the source tree; an installed ajar has it under <prefix>/share/ajar.
    args->robot = ajar::runtime::find_data_file(args->robot);
    if (!fs::exists(args->robot)) {
      throw CLI::ValidationError("--robot", "'" + args->robot + "' does not exist (run from the source root, install ajar or pass --robot)");
    }
    const fs::path out_dir = fs::absolute(args->out).parent_path();
    // The world names its robot relative to itself.
    const std::string robot = fs::relative(fs::absolute(args->robot), out_dir).generic_string();
    ajar::config::World w = random_world(args->seed, robot);
    std::string text;
    google::protobuf::TextFormat::PrintToString(w, &text);
    std::ofstream f(args->out);
    if (!f) throw CLI::ValidationError("-o", "cannot write '" + args->out + "'");
    f << world_header(args->seed) << text;
    f.close();
    load_world(args->out);  // what was written must load
    std::cout << args->out << "\n";
  });
}

}  // namespace ajar::sim
