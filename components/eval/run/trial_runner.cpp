#include "ajar/eval/trial_runner.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <thread>

#include "ajar/eval/campaign.hpp"
#include "ajar/eval/judge.hpp"
#include "ajar/eval/lockstep_observer.hpp"
#include "ajar/eval/trace_page.hpp"
#include "ajar/eval/index_page.hpp"
#include "ajar/sim/world_file.hpp"

namespace ajar::eval {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// The task topics a trace keeps (camera frames and the 1 kHz joint link would make it hundreds of
// MB; the door, forces, tactile, poses, phases and events are what a report shows).
const std::vector<std::string> kTraceTopics = {
    "task/goal", "task/status", "task/event", "door/observation", "door/motion", "sim/truth",
    "ft/wrench_world", "tactile/features", "tactile/frame", "arm/gripper_pose", "arm/equilibrium_point",
    "gripper/cmd", "camera/scan"};

// This binary. A rebuild while the eval runs replaces it: the kernel then names the running one
// "PATH (deleted)", and the new one at PATH is what the next trial runs.
std::string self_exe() {
  std::error_code ec;
  std::string p = fs::read_symlink("/proc/self/exe", ec).string();
  if (ec) return "ajar";
  const std::string deleted = " (deleted)";
  if (p.size() > deleted.size() && p.compare(p.size() - deleted.size(), deleted.size(), deleted) == 0) {
    p.resize(p.size() - deleted.size());
  }
  return p;
}

// `ajar ARGS...` (this very binary), its output to `log`. Returns the pid or -1. The child gets
// SIGTERM when the eval dies (a launch then stops its components), however the eval ends.
pid_t spawn_ajar(const std::vector<std::string>& verb_args, const std::string& log) {
  const std::string exe = self_exe();
  std::vector<std::string> args = {exe};
  args.insert(args.end(), verb_args.begin(), verb_args.end());
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const int out = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  const int in = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
  if (out < 0 || in < 0) return -1;
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid == 0) {  // only async-signal-safe calls until exec
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (getppid() != parent) _exit(127);
    dup2(out, STDOUT_FILENO);
    dup2(out, STDERR_FILENO);
    dup2(in, STDIN_FILENO);
    execv(exe.c_str(), argv.data());
    _exit(127);
  }
  ::close(out);
  ::close(in);
  return pid;
}

// Stops a child (SIGTERM: a launch stops its components, a recorder closes its trace), SIGKILL
// after `grace`. Returns its wait status.
int stop_child(pid_t pid, std::chrono::seconds grace) {
  kill(pid, SIGTERM);
  const auto deadline = Clock::now() + grace;
  int status = 0;
  while (Clock::now() < deadline) {
    if (waitpid(pid, &status, WNOHANG) == pid) return status;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));  // polling a child's exit
  }
  kill(pid, SIGKILL);
  waitpid(pid, &status, 0);
  return status;
}

void edit_deployment(ajar::config::Deployment& d, const TrialSpec& s, const ajar::config::World& world,
                     const std::array<double, 3>& point) {
  const std::string robot = ajar::sim::robot_path_of(world, s.world_file);
  d.set_name("eval_" + trial_stem(s.index, world.name(), s.strategy));
  for (auto& c : *d.mutable_components()) {
    if (c.has_sim()) {
      c.mutable_sim()->set_world(s.world_file);
      c.mutable_sim()->set_lockstep(true);
      if (s.kinect_downsample) c.mutable_sim()->mutable_overrides()->set_kinect_downsample(s.kinect_downsample);
    }
    if (c.has_arm()) c.mutable_arm()->set_robot(robot);
    if (c.has_camera()) c.mutable_camera()->set_robot(robot);
    if (c.has_perception()) {
      c.mutable_perception()->set_strategy(s.perception);
      if (!s.knowledge_base.empty()) c.mutable_perception()->set_knowledge_base(s.knowledge_base);
    }
    if (c.has_planner()) {
      auto& p = *c.mutable_planner();
      p.clear_designated_point_w();
      for (double v : point) p.add_designated_point_w(v);
      p.set_default_strategy(s.strategy);
      p.set_exit_when_done(true);
      p.set_task_id("trial-" + std::to_string(s.index));
      p.clear_knowledge_base();  // every trial starts knowing nothing (same seed, same run)
    }
  }
}

TrialRecord to_record(const RunRecord& run) {
  TrialRecord r;
  for (const auto& [t, s] : run.truth) r.truth.push_back({t, s.door_angle(), s.drawer_travel(), s.handle_contact_force()});
  for (const auto& e : run.event_samples) r.events.push_back({seconds(e.header().stamp()), e.kind_name(), e.final(), e.evidence()});
  for (const auto& s : run.status_changes) {
    r.statuses.push_back({seconds(s.header().stamp()), s.phase_name(), s.attempt(), s.variant(), s.outcome(), s.max_force()});
  }
  if (!r.statuses.empty()) r.statuses.back().max_force = std::max(r.statuses.back().max_force, run.status_max_force);
  for (const auto& o : run.observations) {
    ObservationSample x;
    x.t = seconds(o.header().stamp());
    x.found = o.status() == ajar::msg::DoorObservation_Constants::FOUND;
    x.grasp_point_W = {o.grasp_point_W().x(), o.grasp_point_W().y(), o.grasp_point_W().z()};
    x.door_normal_W = {o.door_normal_W().x(), o.door_normal_W().y(), o.door_normal_W().z()};
    x.handle_type = o.handle_type();
    r.observations.push_back(x);
  }
  r.goal_at = run.goal_at;
  if (r.goal_at < 0 && !run.status_changes.empty()) r.goal_at = seconds(run.status_changes.front().header().stamp());
  r.peak_wrench_force = run.max_force;
  r.sim_time = run.sim_now;
  return r;
}

}  // namespace

std::string trial_stem(uint32_t index, const std::string& world, const std::string& strategy) {
  char b[16];
  std::snprintf(b, sizeof b, "%04u", index);
  return std::string(b) + "_" + world + "_" + strategy;
}

ajar::config::Trial run_trial(const TrialSpec& s) {
  ajar::config::Trial trial;
  trial.set_index(s.index);
  trial.set_world_seed(s.world_seed);
  trial.set_strategy(s.strategy);
  trial.set_perception(s.perception);
  const auto wall0 = Clock::now();
  auto fail = [&](const std::string& why) {
    trial.set_outcome(ajar::config::FAILED);
    trial.set_error(why);
    trial.set_wall_time(std::chrono::duration<double>(Clock::now() - wall0).count());
    return trial;
  };
  ajar::config::World world;
  try {
    world = ajar::sim::load_world(s.world_file);
  } catch (const std::exception& e) {
    trial.set_world_file(s.world_file);
    return fail(e.what());
  }
  describe_world(world, trial);
  const fs::path rel_world = fs::path(s.world_file).lexically_relative(s.report_dir);
  trial.set_world_file(!rel_world.empty() && rel_world.begin()->string() != ".." ? rel_world.string() : s.world_file);
  const ajar::sim::HandleTruth truth = ajar::sim::handle_truth(world);
  if (!truth.known) return fail("the world's handle is not known (external door): no designated point to give");
  const auto point = designated_point(truth, s.point_seed);
  for (double v : point) trial.add_designated_point_w(v);
  trial.set_designated_point_offset(ajar::sim::distance_to_segment(
      {point[0], point[1], point[2]}, truth.grip_point_W, truth.grip_point_W));

  const std::string stem = trial_stem(s.index, world.name(), s.strategy);
  fs::create_directories(fs::path(s.report_dir) / "trials");
  fs::create_directories(fs::path(s.report_dir) / "traces");
  const std::string deployment = (fs::path(s.report_dir) / "trials" / (stem + ".pbtxt")).string();
  const std::string log = (fs::path(s.report_dir) / "trials" / (stem + ".log")).string();
  trial.set_log("trials/" + stem + ".log");
  std::string qos_file;
  try {
    qos_file = ajar::runtime::resolve_relative_to(s.deployment_template,
                                                  ajar::runtime::load_deployment(s.deployment_template).qos_file());
    write_runnable_deployment(s.deployment_template, deployment, s.domain,
                              [&](ajar::config::Deployment& d) { edit_deployment(d, s, world, point); });
  } catch (const std::exception& e) {
    return fail(std::string("deployment: ") + e.what());
  }

  RunRecord run;
  int status = 0;
  bool stopped = false;
  {
    Observer observer(deployment, s.domain);
    observer.count_forces_until(s.sim_time_limit);  // the judge's window: what comes while stopping differs
    observer.start();
    // The trace: `ajar record` of the task topics, a process of its own beside the launch (it is
    // not in the lockstep: a sample it misses is missing from the trace only).
    pid_t recorder = -1;
    if (s.record_trace) {
      const std::string trace = "traces/" + stem + ".mcap";
      std::vector<std::string> args = {"record", "-o", (fs::path(s.report_dir) / trace).string(), "--domain",
                                       std::to_string(s.domain), "--qos-file", qos_file};
      args.insert(args.end(), kTraceTopics.begin(), kTraceTopics.end());
      recorder = spawn_ajar(args, (fs::path(s.report_dir) / "trials" / (stem + ".record.log")).string());
      if (recorder > 0) trial.set_trace(trace);
    }
    const pid_t pid = spawn_ajar({"launch", deployment, "--domain", std::to_string(s.domain)}, log);
    if (pid < 0) {
      if (recorder > 0) stop_child(recorder, std::chrono::seconds(10));
      return fail("cannot start `ajar launch` (" + self_exe() + ")");
    }
    double last_sim = -1;
    auto last_progress = Clock::now();
    bool exited = false;
    for (;;) {
      const bool at_limit = observer.wait([&](const RunRecord& r) { return r.sim_now > s.sim_time_limit; },
                                          std::chrono::milliseconds(200));
      if (waitpid(pid, &status, WNOHANG) == pid) { exited = true; break; }
      if (at_limit) { stopped = true; break; }
      if (s.cancel && s.cancel->load()) {
        trial.set_error("stopped by a signal before its end");
        stopped = true;
        break;
      }
      const double sim_now = observer.sim_now();
      if (sim_now > last_sim) { last_sim = sim_now; last_progress = Clock::now(); }
      if (Clock::now() - last_progress > std::chrono::duration<double>(s.stall_timeout)) {
        trial.set_error("no sim progress for " + std::to_string(int(s.stall_timeout)) + " s of wall time at sim " +
                        std::to_string(sim_now) + " s: stopped (see the log)");
        stopped = true;
        break;
      }
    }
    if (!exited) status = stop_child(pid, std::chrono::seconds(15));
    if (recorder > 0) stop_child(recorder, std::chrono::seconds(10));
    run = observer.finish();
  }
  TrialRecord record = to_record(run);
  record.stopped_at_limit = stopped && trial.error().empty();
  record.launch_exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
  judge(record, truth, s.sim_time_limit, trial);
  if (!stopped && trial.outcome() == ajar::config::FAILED && record.events.empty() && record.truth.empty()) {
    trial.set_error("the deployment ended before the world ran (exit " + std::to_string(record.launch_exit_code) +
                    "): see " + trial.log());
  }
  if (!trial.trace().empty() && !fs::exists(fs::path(s.report_dir) / trial.trace())) trial.clear_trace();
  if (!trial.trace().empty()) {
    // The trial's own page (`ajar report` of its trace); a trace that cannot be read is noted.
    try {
      write_trace_page((fs::path(s.report_dir) / trial.trace()).string(),
                       (fs::path(s.report_dir) / trial_page_of(trial)).string(),
                       "trial " + std::to_string(s.index) + ": " + world.name() + " (" + s.strategy + ")");
    } catch (const std::exception& e) {
      if (trial.error().empty()) trial.set_error(std::string("trace report: ") + e.what());
    }
  }
  trial.set_wall_time(std::chrono::duration<double>(Clock::now() - wall0).count());
  return trial;
}

}  // namespace ajar::eval
