// `ajar eval perception`: the offline perception campaign (issue 13). For each random world of
// `ajar eval` (the same generator and seeds, so the same worlds), the Kinect frame the robot sees
// from its start pose is rendered (WorldCamera), each perception strategy's core (no DDS) runs on
// it with the designated point `ajar eval` would give (the true grip point moved by up to 2 cm,
// drawn from the world's seed), and what it reports is scored against the world's geometry
// (perception_scoring.hpp). Single-threaded: the renderer's EGL context belongs to one thread, and
// the wall time per frame is then that of one core.
#pragma once

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "config/perception_eval.pb.h"

namespace ajar::eval {

struct PerceptionCampaignOptions {
  uint64_t seed = 1;
  uint32_t worlds = 0;
  uint32_t first = 0;                  // index of the first world (to look at one: --first K --worlds 1)
  std::vector<std::string> world_files;  // instead of random worlds (designated point drawn as `ajar eval` does)
  std::string strategy = "geometric";  // "geometric", "recognition", "colour" or "all"
  std::string knowledge_base;          // recognition's templates (`ajar kb build`); "all" skips
                                       // recognition without one, and says so
  std::string robot = "hw_emulators/worlds/robots/iiwa14_mobile.pbtxt";  // of the random worlds
  uint32_t kinect_downsample = 2;      // as `ajar eval`'s default
  std::string dump_frames;             // folder: each frame as world_K_depth.pgm (16-bit, mm) and
                                       // world_K_rgb.ppm, to look at what perception got
};

/// The strategies `spec` names, in table order. Throws EvalError for an unknown name, or for
/// "recognition" without a knowledge base.
std::vector<std::string> perception_strategies(const std::string& spec, bool have_knowledge_base);

/// Runs the campaign; one progress line per world on `progress`. Throws EvalError for bad
/// options (no worlds, missing robot or knowledge base, no renderer), naming what to change.
ajar::config::PerceptionCampaignReport run_perception_campaign(const PerceptionCampaignOptions& options,
                                                               std::ostream& progress);

/// The tables: per strategy, per strategy and handle type (seed 002's Table I form: rates and
/// time per type), per strategy and distance, and the frames not found with their reasons.
std::string perception_tables(const ajar::config::PerceptionCampaignReport& report);

/// Writes the report as JSON (protobuf's JSON mapping, snake_case); EvalError naming the file.
void write_json(const ajar::config::PerceptionCampaignReport& report, const std::string& path);

}  // namespace ajar::eval
