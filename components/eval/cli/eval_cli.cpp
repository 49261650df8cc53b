// `ajar eval`: the papers' tables, measured on worlds ajar has never seen (issue 12).
//   ajar eval --worlds N --seed S [--strategy fused|ft_only|tactile_only|all]
//             [--perception geometric|recognition|colour] [--json OUT] [--report DIR] [--jobs J]
//             [--shard K/M] [--time-limit S] [--domain D] [--deployment FILE]
//   ajar eval --world FILE... [same options]
//   ajar eval merge A.json B.json ... -o ALL.json   (and index.html beside ALL.json)
//   ajar report TRACE.mcap -o OUT.html
// Progress on stderr, tables on stdout, the JSON (idl/config/eval.proto) to --json (default
// DIR/eval.json). Exit 0 when every trial ran (whatever its outcome), 1 when one could not run,
// 2 for bad options.
#include <CLI/CLI.hpp>

#include <atomic>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "ajar/eval/campaign.hpp"
#include "ajar/eval/campaign_runner.hpp"
#include "ajar/eval/index_page.hpp"
#include "ajar/eval/tables.hpp"
#include "ajar/eval/trace_page.hpp"
#if AJAR_EVAL_HAVE_PERCEPTION
#include "ajar/eval/perception_cli.hpp"  // `ajar eval perception` (issue 13)
#endif

namespace ajar::eval {
namespace {

std::atomic<bool> g_cancel{false};
void on_signal(int) { g_cancel = true; }

void print_tables(const ajar::config::EvalReport& r, std::ostream& out) {
  out << "\nTrials (outcome judged from sim/truth; monitor = its final task/event)\n" << trials_table(r);
  out << "\nPer door type, seed 001 Table I shape (stages passed)\n" << stage_table(r);
  out << "\nPerception against the truth (first FOUND observation of each trial)\n" << perception_table(r);
  out << "\nSummary (success = opened / openable; peak = largest |f| on ft/wrench_world, the way home included)\n" << summary_table(r);
  if (r.options().strategies_size() > 1) out << "\nStrategies on the same worlds (seed 000's comparison)\n" << strategy_table(r);
  out << "\nwall time: " << r.summary().wall_time_total() << " s in all, " << r.summary().wall_time_mean()
      << " s per trial\n";
}

}  // namespace

void add_cli_verbs(CLI::App& app) {
  auto* eval = app.add_subcommand("eval", "run worlds through the real deployment and judge them from sim/truth");
  auto o = std::make_shared<CampaignOptions>();
  auto json = std::make_shared<std::string>();
  auto resume = std::make_shared<bool>(false);
  eval->add_option("--worlds", o->worlds, "random worlds to draw (ajar world random)");
  eval->add_option("--seed", o->seed, "campaign seed (same seed and options, same JSON but for wall times)")->capture_default_str();
  eval->add_option("--world", o->world_files, "world files to run instead of random ones")->check(CLI::ExistingFile);
  eval->add_option("--strategy", o->strategy, "fused, ft_only, tactile_only or all")->capture_default_str();
  eval->add_option("--perception", o->perception, "geometric, recognition or colour")->capture_default_str();
  eval->add_option("--knowledge-base", o->knowledge_base, "recognition's knowledge base (ajar kb build)");
  eval->add_option("--json", *json, "JSON report (default DIR/eval.json)");
  eval->add_option("--report", o->report_dir, "folder for worlds, deployments, logs, traces and the JSON")->capture_default_str();
  eval->add_option("--jobs", o->jobs, "trials at once, each in its own DDS domain")->capture_default_str();
  eval->add_option("--shard", o->shard, "K/M: the trials whose index % M == K (0 <= K < M)");
  eval->add_option("--time-limit", o->sim_time_limit, "sim-time limit per trial [s]")->capture_default_str();
  eval->add_option("--domain", o->domain, "first DDS domain of the trials")->capture_default_str();
  eval->add_option("--deployment", o->deployment, "deployment every trial is made from")->capture_default_str();
  eval->add_option("--robot", o->robot, "robot file of the random worlds")->capture_default_str();
  eval->add_option("--kinect-downsample", o->kinect_downsample, "1, 2 or 4 (0 = the world's)")->capture_default_str();
  eval->add_flag("!--no-trace", o->trace, "do not record an MCAP per trial");
  eval->add_flag("--resume", *resume, "keep the trials of the JSON report an earlier run of the same options left (stopped or crashed), run the rest");

  auto* merge_cmd = eval->add_subcommand("merge", "join the JSON of shards into one report");
#if AJAR_EVAL_HAVE_PERCEPTION
  CLI::App* perception_cmd = add_perception_campaign_verb(*eval);
#else
  CLI::App* perception_cmd = nullptr;
#endif
  auto inputs = std::make_shared<std::vector<std::string>>();
  auto merged = std::make_shared<std::string>();
  merge_cmd->add_option("inputs", *inputs, "shard JSON files")->required()->check(CLI::ExistingFile);
  merge_cmd->add_option("-o,--output", *merged, "merged JSON")->required();
  merge_cmd->callback([inputs, merged] {
    try {
      std::vector<ajar::config::EvalReport> parts;
      for (const auto& f : *inputs) parts.push_back(read_report(f));
      const auto all = merge(parts);
      write_report(all, *merged);
      const auto dir = std::filesystem::path(*merged).parent_path();
      std::ofstream((dir.empty() ? std::filesystem::path(".") : dir) / "index.html") << index_page(all);
      if (static_cast<uint32_t>(all.trials_size()) != all.options().total_trials()) {
        std::cerr << "ajar eval merge: " << all.trials_size() << " of " << all.options().total_trials()
                  << " trials (a shard is missing)\n";
      }
      print_tables(all, std::cout);
    } catch (const EvalError& e) {
      std::cerr << "ajar eval merge: " << e.what() << "\n";
      throw CLI::RuntimeError(2);
    }
  });

  auto* report = app.add_subcommand("report", "one self-contained HTML page of a task's trace (MCAP)");
  auto trace = std::make_shared<std::string>();
  auto html = std::make_shared<std::string>();
  report->add_option("trace", *trace, "trace (.mcap) with the task topics (an eval trial's, or ajar record's)")
      ->required()->check(CLI::ExistingFile);
  report->add_option("-o,--output", *html, "page to write (.html)")->required();
  report->callback([trace, html] {
    try {
      write_trace_page(*trace, *html);
      std::cout << *html << "\n";
    } catch (const std::exception& e) {
      std::cerr << "ajar report: " << e.what() << "\n";
      throw CLI::RuntimeError(2);
    }
  });

  eval->callback([eval, merge_cmd, perception_cmd, o, json, resume] {
    if (merge_cmd->parsed() || (perception_cmd && perception_cmd->parsed())) return;
    ajar::config::EvalReport report;
    try {
      const std::string out = json->empty() ? (std::filesystem::path(o->report_dir) / "eval.json").string() : *json;
      const std::string index = (std::filesystem::path(o->report_dir) / "index.html").string();
      if (*resume) {
        if (std::filesystem::exists(out)) {
          o->resume = read_report(out);
          std::cerr << "[eval] --resume: " << o->resume->trials_size() << " trials in " << out << "\n";
        } else {
          std::cerr << "[eval] --resume: no " << out << " yet, every trial runs\n";
        }
      }
      // Ctrl-C / SIGTERM: the running trials are stopped, the trials done are written.
      struct sigaction sa {};
      sa.sa_handler = on_signal;
      sigemptyset(&sa.sa_mask);
      sigaction(SIGINT, &sa, nullptr);
      sigaction(SIGTERM, &sa, nullptr);
      auto write = [&](const ajar::config::EvalReport& r) {
        write_report(r, out);
        std::ofstream(index) << index_page(r);
      };
      report = run_campaign(*o, std::cerr, write, &g_cancel);
      write(report);
      print_tables(report, std::cout);
      if (g_cancel) std::cerr << "[eval] stopped by a signal: " << report.trials_size() << " trials written\n";
      std::cerr << "[eval] JSON: " << out << ", report: " << index << "\n";
    } catch (const EvalError& e) {
      std::cerr << "ajar eval: " << e.what() << "\n";
      throw CLI::RuntimeError(2);
    }
    for (const auto& t : report.trials()) {
      if (!t.error().empty()) throw CLI::RuntimeError(1);
    }
    (void)eval;
  });
}

}  // namespace ajar::eval
