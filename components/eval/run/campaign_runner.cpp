#include "ajar/eval/campaign_runner.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <thread>

#include <google/protobuf/text_format.h>
#include <google/protobuf/util/message_differencer.h>

#include "ajar/eval/campaign.hpp"
#include "ajar/eval/summary.hpp"
#include "ajar/eval/tables.hpp"
#include "ajar/eval/trial_runner.hpp"
#include "ajar/runtime/data_files.hpp"
#include "ajar/sim/cli.hpp"
#include "ajar/sim/random_world.hpp"
#include "ajar/sim/world_file.hpp"

namespace ajar::eval {
namespace {

namespace fs = std::filesystem;
constexpr int kMaxDomain = 232;  // Fast DDS's default port mapping

// A DDS domain held by this process (the lock file the tests' domain Claim uses).
class DomainLock {
 public:
  explicit DomainLock(int id) : id_(id) {
    const std::string path = "/tmp/ajar_test_domain_" + std::to_string(id) + ".lock";
    fd_ = ::open(path.c_str(), O_CREAT | O_RDWR | O_CLOEXEC, 0666);
    ok_ = fd_ >= 0 && ::flock(fd_, LOCK_EX | LOCK_NB) == 0;
  }
  ~DomainLock() { if (fd_ >= 0) ::close(fd_); }
  DomainLock(const DomainLock&) = delete;
  DomainLock& operator=(const DomainLock&) = delete;
  bool ok() const { return ok_; }
  int id() const { return id_; }

 private:
  int id_, fd_ = -1;
  bool ok_ = false;
};

std::string absolute(const std::string& p) { return fs::absolute(p).lexically_normal().string(); }

struct PlannedWorld {
  std::string file;       // absolute
  uint64_t world_seed;    // 0 for a given file
  uint64_t point_seed;
};

std::vector<PlannedWorld> plan_worlds(const CampaignOptions& o, const std::string& report_dir) {
  std::vector<PlannedWorld> v;
  if (!o.world_files.empty()) {
    for (uint32_t k = 0; k < o.world_files.size(); ++k) {
      const std::string& f = o.world_files[k];
      try {
        ajar::sim::load_world(f);
      } catch (const std::exception& e) {
        throw EvalError(std::string("--world: ") + e.what());
      }
      v.push_back({absolute(f), 0, world_seed(o.seed, k)});
    }
    return v;
  }
  if (!fs::exists(o.robot)) throw EvalError("--robot '" + o.robot + "' does not exist (run from the source root, install ajar or pass --robot)");
  const fs::path dir = fs::path(report_dir) / "worlds";
  fs::create_directories(dir);
  for (uint32_t k = 0; k < o.worlds; ++k) {
    const uint64_t ws = world_seed(o.seed, k);
    const fs::path file = dir / ("random_" + std::to_string(ws) + ".pbtxt");
    const std::string robot = fs::relative(fs::absolute(o.robot), dir).generic_string();
    std::string text;
    google::protobuf::TextFormat::PrintToString(ajar::sim::random_world(ws, robot), &text);
    std::ofstream(file) << ajar::sim::world_header(ws) << text;
    v.push_back({file.string(), ws, ws});
  }
  return v;
}

std::string eta(double seconds) {
  char b[32];
  if (seconds >= 3600) std::snprintf(b, sizeof b, "%.1f h", seconds / 3600);
  else if (seconds >= 60) std::snprintf(b, sizeof b, "%.0f min", seconds / 60);
  else std::snprintf(b, sizeof b, "%.0f s", seconds);
  return b;
}

}  // namespace

ajar::config::EvalReport run_campaign(const CampaignOptions& given, std::ostream& progress,
                                      const std::function<void(const ajar::config::EvalReport&)>& on_trial,
                                      const std::atomic<bool>* cancel) {
  // The default deployment and robot are paths of the source tree; an installed ajar has them
  // under <prefix>/share/ajar (ajar/runtime/data_files.hpp).
  CampaignOptions o = given;
  o.deployment = ajar::runtime::find_data_file(o.deployment);
  o.robot = ajar::runtime::find_data_file(o.robot);
  if ((o.worlds == 0) == o.world_files.empty()) throw EvalError("give --worlds N (random worlds) or --world FILE..., one of them");
  const auto strategies = parse_strategies(o.strategy);
  check_perception(o.perception);
  const Shard shard = parse_shard(o.shard);
  if (!fs::exists(o.deployment)) throw EvalError("--deployment '" + o.deployment + "' does not exist (run from the source root, install ajar or pass --deployment)");
  if (o.perception == "recognition" && o.knowledge_base.empty()) {
    throw EvalError("--perception recognition needs --knowledge-base FILE (`ajar kb build -o FILE`)");
  }
  if (o.jobs < 1) throw EvalError("--jobs must be at least 1");
  if (o.domain < 0 || o.domain > kMaxDomain) throw EvalError("--domain must be in 0-232");
  if (!(o.sim_time_limit > 0)) throw EvalError("--time-limit must be positive");
  const std::string report_dir = absolute(o.report_dir);
  fs::create_directories(report_dir);

  const auto worlds = plan_worlds(o, report_dir);
  ajar::config::EvalReport report;
  auto& opt = *report.mutable_options();
  opt.set_seed(o.seed);
  opt.set_worlds(o.worlds);
  for (const auto& f : o.world_files) opt.add_world_files(f);
  for (const auto& s : strategies) opt.add_strategies(s);
  opt.set_perception(o.perception);
  opt.set_sim_time_limit(o.sim_time_limit);
  opt.set_shard(o.shard);
  opt.set_deployment(o.deployment);
  const uint32_t total = static_cast<uint32_t>(worlds.size() * strategies.size());
  opt.set_total_trials(total);

  std::map<uint32_t, ajar::config::Trial> done;
  unsigned openable = 0, opened = 0;
  auto count = [&](const ajar::config::Trial& t) {
    if (!t.openable()) return;
    ++openable;
    if (t.outcome() == ajar::config::OPENED) ++opened;
  };
  if (o.resume) {
    if (!google::protobuf::util::MessageDifferencer::Equals(o.resume->options(), opt)) {
      throw EvalError("--resume: the report was made with other options (" + to_json(o.resume->options()) +
                      ", now " + to_json(opt) + "): give the same options, or run without --resume");
    }
    for (const auto& t : o.resume->trials()) {
      if (!t.error().empty() || !shard.selects(t.index())) continue;
      done[t.index()] = t;
      count(t);
    }
  }
  std::vector<uint32_t> selected;
  for (uint32_t i = 0; i < total; ++i) if (shard.selects(i) && !done.count(i)) selected.push_back(i);
  const uint32_t jobs = std::min<uint32_t>(o.jobs, std::max<size_t>(selected.size(), 1));

  // One domain per job slot, the first free ones from o.domain.
  std::vector<std::unique_ptr<DomainLock>> domains;
  for (int id = o.domain; id <= kMaxDomain && domains.size() < jobs; ++id) {
    auto lock = std::make_unique<DomainLock>(id);
    if (lock->ok()) domains.push_back(std::move(lock));
  }
  if (domains.size() < jobs) throw EvalError("not enough free DDS domains from " + std::to_string(o.domain) + " for " + std::to_string(jobs) + " jobs");

  std::mutex mutex;
  std::atomic<size_t> next{0};
  const auto t0 = std::chrono::steady_clock::now();
  const size_t kept = done.size();
  progress << "[eval] " << selected.size() << " trials" << (kept ? " (" + std::to_string(kept) + " kept from --resume)" : "") << " (" << worlds.size() << " worlds x " << strategies.size()
           << " strategies" << (o.shard.empty() ? "" : ", shard " + o.shard) << "), " << jobs << " at a time, domains "
           << domains.front()->id() << (jobs > 1 ? "-" + std::to_string(domains.back()->id()) : "") << ", report in "
           << report_dir << "\n" << std::flush;
  auto worker = [&](int domain) {
    for (size_t k; !(cancel && cancel->load()) && (k = next.fetch_add(1)) < selected.size();) {
      const uint32_t i = selected[k];
      const PlannedWorld& w = worlds[i / strategies.size()];
      TrialSpec spec;
      spec.index = i;
      spec.world_file = w.file;
      spec.world_seed = w.world_seed;
      spec.point_seed = w.point_seed;
      spec.strategy = strategies[i % strategies.size()];
      spec.perception = o.perception;
      spec.knowledge_base = o.knowledge_base.empty() ? "" : absolute(o.knowledge_base);
      spec.sim_time_limit = o.sim_time_limit;
      spec.deployment_template = absolute(o.deployment);
      spec.report_dir = report_dir;
      spec.domain = domain;
      spec.kinect_downsample = o.kinect_downsample;
      spec.record_trace = o.trace;
      spec.cancel = cancel;
      ajar::config::Trial t = run_trial(spec);
      std::lock_guard<std::mutex> lock(mutex);
      count(t);
      done[i] = t;
      const size_t ran = done.size() - kept;
      const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const double left = elapsed / ran * (selected.size() - ran);
      char rate[32];
      std::snprintf(rate, sizeof rate, "%.0f %%", openable ? 100.0 * opened / openable : 0.0);
      progress << "[eval] " << ran << "/" << selected.size() << "  trial " << i << " " << t.world() << " ("
               << t.fixture() << "/" << t.handle_type() << "/" << t.direction()
               << (t.locked() ? ", locked" : t.blocked() ? ", blocked" : "") << ", " << t.strategy()
               << "): " << outcome_name(t.outcome()) << " (monitor " << (t.monitor_final_event().empty() ? "-" : t.monitor_final_event())
               << ", sim " << static_cast<int>(t.sim_time()) << " s, wall " << static_cast<int>(t.wall_time()) << " s)"
               << (t.error().empty() ? "" : " error: " + t.error()) << "  | opened " << opened << "/" << openable << " ("
               << rate << "), time left " << eta(left) << "\n" << std::flush;
      if (on_trial) {
        ajar::config::EvalReport so_far = report;
        for (auto& [index, trial] : done) *so_far.add_trials() = trial;
        *so_far.mutable_summary() = summarize(so_far);
        on_trial(so_far);
      }
    }
  };
  std::vector<std::thread> threads;
  for (uint32_t j = 0; j < jobs; ++j) threads.emplace_back(worker, domains[j]->id());
  for (auto& t : threads) t.join();
  for (auto& [i, t] : done) *report.add_trials() = t;
  *report.mutable_summary() = summarize(report);
  return report;
}

}  // namespace ajar::eval
