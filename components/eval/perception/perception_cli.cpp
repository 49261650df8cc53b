// `ajar eval perception --worlds N | --world FILE... --seed S [--first K] [--strategy geometric|recognition|colour|all]
//                       [--knowledge-base FILE] [--json OUT] [--kinect-downsample D] [--robot FILE]`
// Progress on stderr, the tables on stdout, the JSON (config/perception_eval.proto) to --json.
// Exit 0 when the campaign ran (whatever it measured), 2 for bad options.
#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>

#include "ajar/eval/campaign.hpp"
#include "ajar/eval/perception_campaign.hpp"
#include "ajar/eval/perception_cli.hpp"

namespace ajar::eval {

CLI::App* add_perception_campaign_verb(CLI::App& eval) {
  auto* cmd = eval.add_subcommand("perception", "render each random world's Kinect frame, run perception's core on it, "
                                                "compare with the world's geometry");
  auto o = std::make_shared<PerceptionCampaignOptions>();
  auto json = std::make_shared<std::string>();
  cmd->add_option("--worlds", o->worlds, "random worlds to draw (the worlds of `ajar eval`)");
  cmd->add_option("--world", o->world_files, "world files to look at instead of random ones")->check(CLI::ExistingFile);
  cmd->add_option("--first", o->first, "index of the first world (0-based; --first K --worlds 1 looks at world K)")
      ->capture_default_str();
  cmd->add_option("--seed", o->seed, "campaign seed (the same as `ajar eval --seed`)")->capture_default_str();
  cmd->add_option("--strategy", o->strategy, "geometric, recognition, colour or all")->capture_default_str();
  cmd->add_option("--knowledge-base", o->knowledge_base, "recognition's knowledge base (`ajar kb build -o FILE`)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--json", *json, "write the rows and the summary as JSON");
  cmd->add_option("--robot", o->robot, "robot file of the random worlds")->capture_default_str();
  cmd->add_option("--dump-frames", o->dump_frames, "folder for each frame as world_K_depth.pgm (mm) and world_K_rgb.ppm");
  cmd->add_option("--kinect-downsample", o->kinect_downsample, "1, 2 or 4 (as `ajar eval`)")->capture_default_str();
  cmd->callback([o, json] {
    try {
      const auto report = run_perception_campaign(*o, std::cerr);
      if (!json->empty()) {
        write_json(report, *json);
        std::cerr << "[perception] JSON: " << *json << "\n";
      }
      std::cout << perception_tables(report);
    } catch (const EvalError& e) {
      std::cerr << "ajar eval perception: " << e.what() << "\n";
      throw CLI::RuntimeError(2);
    }
  });
  return cmd;
}

}  // namespace ajar::eval
