#include "ajar/sim/cli.hpp"

#include <filesystem>
#include <fstream>
#include <iostream>

#include <CLI/CLI.hpp>
#include <google/protobuf/text_format.h>

#include "ajar/sim/random_world.hpp"
#include "ajar/sim/world_file.hpp"

namespace ajar::sim {

void add_cli_verbs(CLI::App& app) {
  auto* world = app.add_subcommand("world", "Emulated worlds (hw_emulators/worlds)");
  world->require_subcommand(1);
  auto* random = world->add_subcommand("random", "Write a random world file (DoorGym-wide ranges, code-limited forces)");
  struct Args {
    uint64_t seed = 1;
    std::string out;
    std::string robot = "deployments/robots/iiwa14.pbtxt";
  };
  auto args = std::make_shared<Args>();
  random->add_option("--seed", args->seed, "random seed (same seed, same world)")->required();
  random->add_option("-o,--output", args->out, "world file to write (.pbtxt)")->required();
  random->add_option("--robot", args->robot, "robot model file, relative to the current directory")
      ->capture_default_str();
  random->callback([args] {
    namespace fs = std::filesystem;
    if (!fs::exists(args->robot)) {
      throw CLI::ValidationError("--robot", "'" + args->robot + "' does not exist (run from the source root or pass --robot)");
    }
    const fs::path out_dir = fs::absolute(args->out).parent_path();
    // The world names its robot relative to itself.
    const std::string robot = fs::relative(fs::absolute(args->robot), out_dir).generic_string();
    ajar::config::World w = random_world(args->seed, robot);
    std::string text;
    google::protobuf::TextFormat::PrintToString(w, &text);
    std::ofstream f(args->out);
    if (!f) throw CLI::ValidationError("-o", "cannot write '" + args->out + "'");
    f << "# Drawn by `ajar world random --seed " << args->seed << "` (idl/config/world.proto)\n" << text;
    f.close();
    load_world(args->out);  // what was written must load
    std::cout << args->out << "\n";
  });
}

}  // namespace ajar::sim
