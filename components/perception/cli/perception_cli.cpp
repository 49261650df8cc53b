#include "ajar/perception/cli.hpp"

#include <CLI/CLI.hpp>
#include <google/protobuf/util/json_util.h>

#include <iostream>
#include <map>
#include <memory>

#include "ajar/perception/kb_builder.hpp"
#include "ajar/perception/template_library.hpp"
#include "config/knowledge_base.pb.h"

namespace ajar::perception {
namespace {

struct KbOptions {
  std::string output;
  std::string input;
  int views = 0;
  std::vector<std::string> objects;
  bool no_points = false;
  bool json = false;
};

int kb_build(const KbOptions& o) {
  KbBuildOptions opt;
  opt.objects = o.objects;
  opt.views_per_object = o.views;
  opt.store_points = !o.no_points;
  try {
    const auto kb = build_knowledge_base(opt, &std::cout);
    save_knowledge_base(kb, o.output);
    std::cout << "wrote " << o.output << ": " << kb.generator() << "\n";
  } catch (const std::exception& e) {
    std::cerr << "ajar kb build: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

std::string sub_operation_name(int k) {
  return ajar::config::SubOperation::Kind_Name(static_cast<ajar::config::SubOperation::Kind>(k)).c_str();
}

int kb_info(const KbOptions& o) {
  std::shared_ptr<const TemplateLibrary> lib;
  try {
    lib = TemplateLibrary::load(o.input);
  } catch (const std::exception& e) {
    std::cerr << "ajar kb info: " << e.what() << "\n";
    return 1;
  }
  const auto& kb = lib->proto();
  if (o.json) {
    // Without the (large) descriptors and points: the patterns and priors, as JSON.
    ajar::config::KnowledgeBase light = kb;
    for (auto& t : *light.mutable_templates()) t.clear_views();
    std::string out;
    google::protobuf::util::JsonPrintOptions jo;
    jo.add_whitespace = true;
    (void)google::protobuf::util::MessageToJsonString(light, &out, jo);
    std::cout << out << "\n";
    return 0;
  }
  std::cout << o.input << ": knowledge base version " << kb.version() << "\n  " << kb.generator() << "\n"
            << "  normal radius " << kb.normal_radius() << " m, cluster from " << kb.cluster_min_offset()
            << " m in front of the door\n  " << lib->objects() << " objects, " << lib->views() << " views\n";
  std::map<std::string, int> per_type;
  for (const auto& t : kb.templates()) {
    per_type[t.handle_type()]++;
    std::size_t cvfh = 0;
    for (const auto& v : t.views()) cvfh += static_cast<std::size_t>(v.cvfh_size());
    std::cout << "    " << t.object() << " (" << t.handle_type() << "): " << t.views_size() << " views, " << cvfh
              << " CVFH histograms\n";
  }
  std::cout << "  types:";
  for (const auto& [type, n] : per_type) std::cout << " " << type << " x" << n;
  std::cout << "\n";
  for (const auto& t : kb.types()) {
    std::cout << "  " << t.handle_type() << ": grasp "
              << ajar::config::GraspPattern::Point_Name(t.grasp().point()) << " alpha " << t.grasp().alpha()
              << (t.grasp().fingers_vertical() ? ", fingers close vertically" : ", fingers close horizontally")
              << "\n    opening:";
    for (const auto& s : t.opening_pattern()) std::cout << " " << sub_operation_name(s.kind());
    const auto& p = t.prior();
    std::cout << "\n    prior: cw " << p.rotate_clockwise_successes() << ", ccw " << p.rotate_counterclockwise_successes()
              << ", push " << p.push_successes() << ", pull " << p.pull_successes() << ", failures " << p.failures()
              << (p.last_successful_direction().empty() ? "" : ", last " + p.last_successful_direction()) << "\n";
  }
  return 0;
}

}  // namespace

void add_cli_verbs(CLI::App& app) {
  auto opts = std::make_shared<KbOptions>();
  CLI::App* kb = app.add_subcommand("kb", "knowledge base of handle templates, grasp and opening patterns");
  kb->require_subcommand(1);
  CLI::App* build = kb->add_subcommand("build", "render the handle catalogue and write the knowledge base");
  build->add_option("-o,--output", opts->output, "protobuf binary to write")->required();
  build->add_option("--views", opts->views, "views per object (0 = the full grid: 20, levers 40)");
  build->add_option("--objects", opts->objects, "only these catalogue objects")->delimiter(',');
  build->add_flag("--no-points", opts->no_points, "do not store the views' points (smaller file)");
  build->callback([opts] {
    const int rc = kb_build(*opts);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
  CLI::App* info = kb->add_subcommand("info", "print a knowledge base");
  info->add_option("file", opts->input, "knowledge base file")->required();
  info->add_flag("--json", opts->json, "patterns and priors as JSON (protobuf JSON mapping)");
  info->callback([opts] {
    const int rc = kb_info(*opts);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace ajar::perception
