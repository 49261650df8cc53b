#include "ajar/eval/perception_campaign.hpp"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>

#include "ajar/eval/campaign.hpp"
#include "ajar/eval/perception_frame.hpp"
#include "ajar/eval/perception_scoring.hpp"
#include "ajar/perception/detector.hpp"
#include "ajar/runtime/data_files.hpp"
#include "ajar/perception/template_library.hpp"
#include "ajar/sim/random_world.hpp"
#include "ajar/sim/world.hpp"
#include "ajar/sim/world_file.hpp"
#include "ajar/sim/world_truth.hpp"
#include "config/perception.pb.h"

namespace ajar::eval {
namespace {

namespace fs = std::filesystem;
using ajar::config::PerceptionRow;

std::unique_ptr<ajar::perception::DoorDetector> detector_for(
    const std::string& strategy, const std::shared_ptr<const ajar::perception::TemplateLibrary>& kb) {
  // The parameters a deployment gets from `perception { strategy: ... }` alone (sim.pbtxt's).
  ajar::config::PerceptionParameters cfg;
  cfg.set_strategy(strategy);
  return ajar::perception::make_detector(ajar::perception::params_from_config(cfg),
                                         strategy == "recognition" ? kb : nullptr);
}

// Netpbm files any image viewer opens: depth as 16-bit big-endian grey (mm), colour as rgb8.
void dump_frame(const ajar::perception::Frame& f, const std::string& dir, uint32_t k) {
  fs::create_directories(dir);
  const std::string base = (fs::path(dir) / ("world_" + std::to_string(k))).string();
  std::ofstream d(base + "_depth.pgm", std::ios::binary);
  d << "P5\n" << f.width << " " << f.height << "\n65535\n";
  for (uint16_t v : f.depth_mm) d.put(static_cast<char>(v >> 8)).put(static_cast<char>(v & 0xff));
  std::ofstream c(base + "_rgb.ppm", std::ios::binary);
  c << "P6\n" << f.width << " " << f.height << "\n255\n";
  c.write(reinterpret_cast<const char*>(f.rgb.data()), static_cast<std::streamsize>(f.rgb.size()));
  if (!d || !c) throw EvalError("--dump-frames: cannot write " + base + "_*.p?m");
}

}  // namespace

std::vector<std::string> perception_strategies(const std::string& spec, bool have_kb) {
  if (spec == "all") {
    if (have_kb) return {"geometric", "recognition", "colour"};
    return {"geometric", "colour"};
  }
  if (spec == "recognition" && !have_kb) {
    throw EvalError("--strategy recognition needs --knowledge-base FILE (make one with `ajar kb build -o FILE`)");
  }
  if (spec == "geometric" || spec == "recognition" || spec == "colour") return {spec};
  throw EvalError("--strategy '" + spec + "': use geometric, recognition, colour or all");
}

ajar::config::PerceptionCampaignReport run_perception_campaign(const PerceptionCampaignOptions& given,
                                                               std::ostream& progress) {
  // The default robot is a path of the source tree; an installed ajar has it under
  // <prefix>/share/ajar (ajar/runtime/data_files.hpp).
  PerceptionCampaignOptions o = given;
  o.robot = ajar::runtime::find_data_file(o.robot);
  if ((o.worlds == 0) == o.world_files.empty()) throw EvalError("give --worlds N (random worlds) or --world FILE..., one of them");
  if (o.kinect_downsample != 1 && o.kinect_downsample != 2 && o.kinect_downsample != 4) {
    throw EvalError("--kinect-downsample " + std::to_string(o.kinect_downsample) + ": use 1 (640 x 480), 2 or 4");
  }
  if (o.world_files.empty() && !fs::exists(o.robot)) {
    throw EvalError("--robot '" + o.robot + "' does not exist (run from the source root, install ajar or pass --robot)");
  }
  std::shared_ptr<const ajar::perception::TemplateLibrary> kb;
  if (!o.knowledge_base.empty()) {
    try {
      kb = ajar::perception::TemplateLibrary::load(o.knowledge_base);
    } catch (const std::exception& e) {
      throw EvalError(std::string("--knowledge-base: ") + e.what());
    }
  }
  const auto strategies = perception_strategies(o.strategy, kb != nullptr);
  if (o.strategy == "all" && !kb) progress << "[perception] no --knowledge-base: recognition left out\n";
  std::map<std::string, std::unique_ptr<ajar::perception::DoorDetector>> detectors;
  for (const auto& s : strategies) detectors[s] = detector_for(s, kb);

  ajar::config::RobotModel random_robot;
  if (o.world_files.empty()) {
    try {
      random_robot = ajar::sim::load_robot(o.robot);
    } catch (const std::exception& e) {
      throw EvalError(std::string("--robot: ") + e.what());
    }
  }
  ajar::config::PerceptionCampaignReport report;
  auto& opt = *report.mutable_options();
  opt.set_seed(o.seed);
  const uint32_t count = o.world_files.empty() ? o.worlds : static_cast<uint32_t>(o.world_files.size());
  const uint32_t first = o.world_files.empty() ? o.first : 0;
  opt.set_worlds(count);
  for (const auto& f : o.world_files) opt.add_world_files(f);
  opt.set_first(first);
  for (const auto& s : strategies) opt.add_strategies(s);
  opt.set_kinect_downsample(o.kinect_downsample);
  opt.set_knowledge_base(o.knowledge_base);

  for (uint32_t k = first; k < first + count; ++k) {
    const uint64_t ws = world_seed(o.seed, k);  // a given file's designated point is drawn from it, as in `ajar eval`
    // The world `ajar eval` draws for trial k (the robot's name does not enter the draws), or file k.
    ajar::config::World w;
    ajar::config::RobotModel robot = random_robot;
    std::string path = "random_" + std::to_string(ws) + ".pbtxt";
    if (o.world_files.empty()) {
      w = ajar::sim::random_world(ws, o.robot);
    } else {
      path = o.world_files[k];
      try {
        w = ajar::sim::load_world(path);
        robot = ajar::sim::load_robot(ajar::sim::robot_path_of(w, path));
      } catch (const std::exception& e) {
        throw EvalError(std::string("--world: ") + e.what());
      }
      if (!ajar::sim::handle_truth(w).known) {
        throw EvalError("--world " + path + ": an external MJCF door has no handle geometry in the world file to compare with");
      }
    }
    std::unique_ptr<ajar::sim::World> world;
    std::unique_ptr<WorldCamera> camera;
    try {
      world = std::make_unique<ajar::sim::World>(w, robot, path, ajar::sim::World::Options{ws, ""});
      camera = std::make_unique<WorldCamera>(*world, static_cast<int>(o.kinect_downsample));
    } catch (const std::exception& e) {
      throw EvalError("world " + std::to_string(k) + " (seed " + std::to_string(ws) + "): " + e.what());
    }
    opt.set_renderer(camera->backend());
    const ajar::perception::Frame frame = camera->render(ws);
    if (!o.dump_frames.empty()) dump_frame(frame, o.dump_frames, k);
    const auto truth = ajar::sim::handle_truth(w);
    const auto point = designated_point(truth, ws);  // as `ajar eval` gives it (point seed = world seed)

    ajar::perception::DetectorInput in;
    in.frame = frame.view();
    in.p_W_designated = Eigen::Vector3d(point[0], point[1], point[2]);
    std::string line;
    for (const auto& s : strategies) {
      PerceptionRow& row = *report.add_rows();
      row.set_index(k);
      row.set_world_seed(ws);
      row.set_strategy(s);
      describe_truth(w, frame.X_WC.translation(), frame.X_WC.linear().col(2), row);
      for (double v : point) row.add_designated_point_w(v);
      const auto t0 = std::chrono::steady_clock::now();
      const ajar::perception::Observation obs = detectors[s]->detect(in);
      row.set_wall_ms(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
      score_observation(w, obs, row);
      line += "  " + s + ": " + (!row.found() ? "NOT FOUND (" + row.reason().substr(0, 90) + ")"
                                              : row.seen_type() + (row.type_right() ? "" : " (wrong type)") + " " +
                                                    std::to_string(static_cast<int>(row.grip_error_m() * 1000 + 0.5)) + " mm");
    }
    const auto& r0 = report.rows(report.rows_size() - 1);
    progress << "[perception] " << (k - first + 1) << "/" << count << " world " << k << " " << w.name() << " " << r0.fixture() << "/"
             << r0.handle_type() << " at " << static_cast<int>(r0.distance() * 100 + 0.5) / 100.0 << " m:" << line
             << "\n" << std::flush;
  }

  std::vector<const PerceptionRow*> all;
  std::map<std::string, std::vector<const PerceptionRow*>> by_strategy;
  for (const auto& r : report.rows()) {
    all.push_back(&r);
    by_strategy[r.strategy()].push_back(&r);
  }
  *report.mutable_summary() = summarize_rows(all, true);
  for (const auto& [s, rows] : by_strategy) (*report.mutable_per_strategy())[s] = summarize_rows(rows, true);
  return report;
}

void write_json(const ajar::config::PerceptionCampaignReport& report, const std::string& path) {
  const auto dir = fs::path(path).parent_path();
  std::error_code ec;
  if (!dir.empty()) fs::create_directories(dir, ec);
  std::ofstream out(path);
  if (!out) throw EvalError(path + ": cannot write (does its folder exist and may it be written?)");
  out << to_json(report);
  if (!out) throw EvalError(path + ": write failed");
}

}  // namespace ajar::eval
