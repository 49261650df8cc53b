// Real-time factor of the emulated world (issue 6). Prints, with the load average next to each
// figure (the machine is shared: compare figures taken at similar loads):
//   1. the world alone (physics + every sensor reading, no DDS), default world;
//   2. lockstep over DDS: build/bin/ajar_sim in its own process, answered by the arm driver
//      build/bin/ajar_arm (KDL equilibrium point control, holding its start pose) in another
//      process, on sim time, with the Kinect off and at 30 Hz, with the components' default QoS
//      profiles, and with the arm's (and the bench's) clock reader bound to "clock_fast" in the
//      deployment (best effort: no acknowledgement per 1 ms clock sample);
//   3. with --answerer also the same against a minimal gravity-compensating answerer process
//      (this binary with --answer): the floor the DDS round trip sets.
//   4. deployments/sim.pbtxt through `ajar launch`, every component in lockstep (camera and
//      perception included), for --deployment-seconds of sim time (0: left out) or to its verdict.
// Usage: bench_sim [--seconds S] [--answerer] [--no-kinect] [--control-profile P] [--clock-profile P]
//                  [--clock-every N] [--qos FILE] [--world FILE] [--deployment-seconds S] [--deployment-only]
//        bench_sim --answer DOMAIN QOS_FILE PROFILE   (the answerer; started by the bench itself)
// --control-profile binds hw/arm/state + hw/arm/torque_cmd on both ends to profile P of the QoS
// file (default: the sim's lockstep default), to compare profiles.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <climits>
#include <ctime>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <mutex>
#include <string>
#include <vector>

#include "../support/domains.hpp"
#include "ajar/runtime/participant.hpp"
#include "ajar/runtime/time.hpp"
#include "ajar/sim/kinect_model.hpp"
#include "ajar/sim/kinect_renderer.hpp"
#include "ajar/sim/world.hpp"
#include "device/ArmStatePubSubTypes.h"
#include "device/ArmTorqueCommandPubSubTypes.h"
#include "rosgraph_msgs/ClockPubSubTypes.h"

extern char** environ;

namespace {

using Clock = std::chrono::steady_clock;

struct Options {
  double seconds = 5.0;
  bool answerer = false;
  bool kinect = true;           // false: skip the 30 Hz Kinect figures
  std::string control_profile;  // empty = components' defaults
  std::string clock_profile;
  int clock_every = 0;          // SimParameters.clock_every_steps, 0 = the default
  std::string qos;
  std::string world;
  double deployment_seconds = 20.0;  // [sim s] of deployments/sim.pbtxt; 0 = leave that figure out
  bool deployment_only = false;      // only that figure
};

// Deployments are written to /tmp, so every path in them must be absolute.
std::string absolute(const std::string& p) {
  char buf[PATH_MAX];
  return realpath(p.c_str(), buf) != nullptr ? std::string(buf) : p;
}

std::string source_dir() {
  const char* d = std::getenv("AJAR_SOURCE_DIR");
  return absolute(d ? d : ".");
}

std::string self_dir() {
  char buf[4096];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof(buf) - 1);
  std::string p(buf, n > 0 ? n : 0);
  return p.substr(0, p.find_last_of('/'));
}

std::string load_average() {
  double l[3] = {0, 0, 0};
  if (getloadavg(l, 3) != 3) return "load ?";
  char buf[64];
  std::snprintf(buf, sizeof(buf), "load %.2f %.2f %.2f", l[0], l[1], l[2]);
  return buf;
}

pid_t spawn(std::vector<std::string> args) {
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  if (posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ) != 0) return -1;
  return pid;
}

// CPU time [s] a process used so far (user + system, from /proc/PID/stat).
double cpu_seconds(pid_t pid) {
  std::ifstream f("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  std::getline(f, line);
  const auto close = line.rfind(')');
  if (close == std::string::npos) return 0;
  std::istringstream in(line.substr(close + 2));
  std::string field;
  unsigned long long utime = 0, stime = 0;
  for (int i = 3; i <= 15 && in >> field; ++i) {
    if (i == 14) utime = std::stoull(field);
    if (i == 15) stime = std::stoull(field);
  }
  return static_cast<double>(utime + stime) / static_cast<double>(sysconf(_SC_CLK_TCK));
}

struct Run {
  double rtf = 0;
  double sim_cpu = 0, peer_cpu = 0;  // [CPU s per sim s] of ajar_sim and of the answering process
};

void stop(pid_t pid) {
  if (pid <= 0) return;
  kill(pid, SIGTERM);
  int status = 0;
  waitpid(pid, &status, 0);
}

double world_alone(const Options& o) {
  auto w = ajar::sim::World::load(o.world, {});
  const int steps = static_cast<int>(o.seconds / w->timestep());
  const auto t0 = Clock::now();
  for (int k = 0; k < steps; ++k) {
    w->arm();
    w->ft();
    if (k % 10 == 0) {
      w->tactile();
      w->gripper();
      w->truth();
    }
    w->set_arm_torque(w->gravity_compensation());
    w->step();
  }
  const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  return o.seconds / wall;
}

// Cost of one Kinect frame on the render thread [ms]: the render (EGL or mj_ray) and the device
// model (noise, quantisation, edges), averaged over `frames` frames.
void kinect_cost(const Options& o, int frames, int downsample) {
  auto w = ajar::sim::World::load(o.world, {});
  ajar::sim::KinectRenderer r(*w, ajar::config::RENDER_AUTO, 2, downsample);
  std::vector<float> depth;
  std::vector<uint8_t> rgb;
  std::vector<uint16_t> mm;
  const ajar::sim::KinectNoiseModel model;
  r.render(w->qpos(), depth, rgb);  // warm-up (shader compilation, buffers)
  model.apply(depth, mm, 0, r.width(), r.height());
  // CPU time of the whole process (Mesa's llvmpipe renders on threads of its own): on a loaded
  // machine wall time says more about the neighbours than about the frame.
  auto cpu = [] {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
  };
  double render_s = 0, model_s = 0, render_wall = 0;
  for (int i = 0; i < frames; ++i) {
    const double c0 = cpu();
    const auto t0 = Clock::now();
    r.render(w->qpos(), depth, rgb);
    render_wall += std::chrono::duration<double>(Clock::now() - t0).count();
    const double c1 = cpu();
    model.apply(depth, mm, static_cast<uint64_t>(i), r.width(), r.height());
    render_s += c1 - c0;
    model_s += cpu() - c1;
  }
  std::printf("Kinect frame (%s, %d x %d), CPU: render %.1f ms (wall %.1f ms), device model %.1f ms   (%s)\n",
              r.backend_name(), r.width(), r.height(), 1e3 * render_s / frames, 1e3 * render_wall / frames, 1e3 * model_s / frames,
              load_average().c_str());
  std::fflush(stdout);
}

int answer(int domain, const std::string& qos, const std::string& profile, const std::string& world) {
  auto model = ajar::sim::World::load(world, {});
  ajar::runtime::ParticipantOptions o;
  o.domain_id = static_cast<uint32_t>(domain);
  o.qos_file = qos;
  o.name = "bench_sim_answerer";
  ajar::runtime::Participant p(o);
  auto cmd = p.make_writer<device::msg::ArmTorqueCommandPubSubType>("hw/arm/torque_cmd", profile);
  std::mutex m;
  auto reader = p.make_reader<device::msg::ArmStatePubSubType>(
      "hw/arm/state", profile, [&](const device::msg::ArmState& s) {
        std::lock_guard<std::mutex> lock(m);
        std::array<double, 7> q;
        for (int i = 0; i < 7; ++i) q[i] = s.q()[i];
        model->set_arm_state(q);
        const auto g = model->gravity_compensation();
        device::msg::ArmTorqueCommand c;
        c.step(s.step());
        for (int i = 0; i < 7; ++i) c.tau()[i] = g[i];
        cmd->publish(c);
      });
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGINT);
  sigprocmask(SIG_BLOCK, &set, nullptr);
  int sig = 0;
  sigwait(&set, &sig);
  return 0;
}

std::string bindings(const Options& o) {
  std::string b;
  if (!o.control_profile.empty()) {
    b += " topics { name: \"hw/arm/state\" qos_profile: \"" + o.control_profile + "\" }";
    b += " topics { name: \"hw/arm/torque_cmd\" qos_profile: \"" + o.control_profile + "\" }";
  }
  if (!o.clock_profile.empty()) b += " topics { name: \"clock\" qos_profile: \"" + o.clock_profile + "\" }";
  return b;
}

// The latest sim time on `clock` of `domain`, read by this process on QoS profile `profile`;
// `sim_now` under `m`, `cv` notified on each sample.
struct ClockWatch {
  ClockWatch(const Options& o, int domain, const std::string& profile) : p(options(o, domain)) {
    reader = p.make_reader<rosgraph_msgs::msg::ClockPubSubType>("clock", profile,
                                                                [this](const rosgraph_msgs::msg::Clock& c) {
      std::lock_guard<std::mutex> lock(m);
      sim_now = std::max(sim_now, ajar::runtime::to_seconds(ajar::runtime::from_msg(c.clock())));
      cv.notify_all();
    });
  }
  ~ClockWatch() { reader.reset(); }  // no callback after the state it fills is gone
  static ajar::runtime::ParticipantOptions options(const Options& o, int domain) {
    ajar::runtime::ParticipantOptions po;
    po.domain_id = static_cast<uint32_t>(domain);
    po.qos_file = o.qos;
    po.name = "bench_sim";
    return po;
  }
  std::mutex m;
  std::condition_variable cv;
  double sim_now = 0;
  ajar::runtime::Participant p;
  std::shared_ptr<ajar::runtime::ReaderBase> reader;
};

// RTF of lockstep: sim seconds advanced per wall second, measured on the `clock` topic.
// `figure`: which of the kBenchSimCount domains from kBenchSimFirst (tests/support/domains.hpp).
Run lockstep(const Options& o, int figure, double kinect_rate_hz, bool with_arm, int downsample = 0) {
  if (figure < 0 || figure >= ajar::test::domain::kBenchSimCount) {
    std::fprintf(stderr, "bench_sim: lockstep figure %d has no domain in tests/support/domains.hpp\n", figure);
    std::exit(2);
  }
  const int domain = ajar::test::domain::kBenchSimFirst + figure;
  const std::string dep = "/tmp/bench_sim_" + std::to_string(getpid()) + "_" + std::to_string(domain) + ".pbtxt";
  {
    std::ofstream f(dep);
    f << "name: \"bench_sim\"\ndomain_id: " << domain << "\nqos_file: \"" << o.qos << "\"\nclock: CLOCK_SIM\n"
      << "components { name: \"world\" kind: \"sim\"" << bindings(o) << " sim { world: \"" << o.world
      << "\" lockstep: true seed: 1 clock_every_steps: " << o.clock_every << " overrides { kinect_rate_hz: " << kinect_rate_hz << " kinect_downsample: " << downsample << " } } }\n"
      << "components { name: \"arm\" kind: \"arm\"" << bindings(o) << " arm { robot: \"" << source_dir()
      << "/deployments/robots/iiwa14.pbtxt\" } }\n";
  }
  ClockWatch watch(o, domain, o.clock_profile.empty() ? "clock" : o.clock_profile);
  std::mutex& m = watch.m;
  std::condition_variable& cv = watch.cv;
  double& sim_now = watch.sim_now;
  const std::string profile = o.control_profile.empty() ? "control" : o.control_profile;
  const pid_t answerer =
      with_arm ? spawn({self_dir() + "/ajar_arm", "--deployment", dep, "--component", "arm", "--log-level", "warn"})
               : spawn({self_dir() + "/bench_sim", "--answer", std::to_string(domain), o.qos, profile, o.world});
  const pid_t sim = spawn({self_dir() + "/ajar_sim", "--deployment", dep, "--component", "world", "--log-level", "warn"});
  Run run;
  {
    std::unique_lock<std::mutex> lock(m);
    if (cv.wait_for(lock, std::chrono::seconds(60), [&] { return sim_now >= 0.3; })) {
      const double s0 = sim_now;
      const auto t0 = Clock::now();
      const double c0 = cpu_seconds(sim), a0 = cpu_seconds(answerer);
      cv.wait_for(lock, std::chrono::duration<double>(o.seconds * 20), [&] { return sim_now >= s0 + o.seconds; });
      const double advanced = sim_now - s0;
      run.rtf = advanced / std::chrono::duration<double>(Clock::now() - t0).count();
      run.sim_cpu = (cpu_seconds(sim) - c0) / advanced;
      run.peer_cpu = (cpu_seconds(answerer) - a0) / advanced;
    } else {
      std::fprintf(stderr, "lockstep did not start within 60 s\n");
    }
  }
  stop(sim);
  stop(answerer);
  std::remove(dep.c_str());
  return run;
}

// The ajar processes a launch started (its children), from /proc.
std::vector<pid_t> children_of(pid_t parent) {
  std::vector<pid_t> out;
  std::ifstream f("/proc/" + std::to_string(parent) + "/task/" + std::to_string(parent) + "/children");
  pid_t c = 0;
  while (f >> c) out.push_back(c);
  return out;
}

// RTF of a whole deployment in lockstep (issue 10): `ajar launch FILE` with every component (the
// world, drivers, camera with the Kinect rendered, perception, planner, monitor), measured on the
// `clock` topic by this process, which reads it outside the lockstep as `ajar echo` would. From
// 0.3 s of sim time until `--deployment-seconds` more or the launch's end (the planner's verdict).
Run deployment_lockstep(const Options& o, const std::string& deployment) {
  const int domain = ajar::test::domain::kBenchSimDeployment;
  ClockWatch watch(o, domain, "clock");
  std::mutex& m = watch.m;
  std::condition_variable& cv = watch.cv;
  double& sim_now = watch.sim_now;
  std::vector<std::string> args = {self_dir() + "/ajar", "launch", deployment, "--domain", std::to_string(domain)};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t quiet;
  posix_spawn_file_actions_init(&quiet);
  posix_spawn_file_actions_addopen(&quiet, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_adddup2(&quiet, STDOUT_FILENO, STDERR_FILENO);
  pid_t launch = -1;
  if (posix_spawn(&launch, argv[0], &quiet, nullptr, argv.data(), environ) != 0) launch = -1;
  posix_spawn_file_actions_destroy(&quiet);
  Run run;
  if (launch <= 0) {
    std::fprintf(stderr, "bench_sim: cannot start %s\n", args[0].c_str());
    return run;
  }
  // CPU per component (its --component argument), while it lives.
  std::map<std::string, double> cpu0, cpu1;
  auto component_of = [](pid_t pid) {
    std::ifstream f("/proc/" + std::to_string(pid) + "/cmdline");
    std::string arg, prev, name = std::to_string(pid);
    while (std::getline(f, arg, '\0')) {
      if (prev == "--component") name = arg;
      prev = arg;
    }
    return name;
  };
  auto sample = [&](std::map<std::string, double>& into) {
    for (pid_t c : children_of(launch)) {
      double& v = into[component_of(c)];
      v = std::max(v, cpu_seconds(c));
    }
  };
  auto total = [](const std::map<std::string, double>& m) {
    double sum = 0;
    for (const auto& [name, v] : m) sum += v;
    return sum;
  };
  auto ended = [&] { return waitpid(launch, nullptr, WNOHANG) == launch; };
  bool exited = false;
  {
    std::unique_lock<std::mutex> lock(m);
    if (cv.wait_for(lock, std::chrono::seconds(120), [&] { return sim_now >= 0.3; })) {
      const double s0 = sim_now;
      const auto t0 = Clock::now();
      sample(cpu0);
      while (!exited && sim_now < s0 + o.deployment_seconds) {
        sample(cpu1);  // children's CPU while they live
        cv.wait_for(lock, std::chrono::milliseconds(200));
        lock.unlock();
        exited = ended();
        lock.lock();
      }
      const double advanced = sim_now - s0;
      run.rtf = advanced / std::chrono::duration<double>(Clock::now() - t0).count();
      run.sim_cpu = (total(cpu1) - total(cpu0)) / advanced;  // every component together
      std::printf("  %.1f s of sim time%s; CPU s per sim s by component:", advanced,
                  exited ? " (the launch ended: the planner's verdict)" : "");
      for (const auto& [name, v] : cpu1) std::printf(" %s %.2f", name.c_str(), (v - cpu0[name]) / advanced);
      std::printf("\n");
    } else {
      std::fprintf(stderr, "bench_sim: the deployment's clock did not start within 120 s\n");
    }
  }
  if (!exited) stop(launch);
  return run;
}

void figure(const char* what, double rtf) {
  std::printf("%-58s: real-time factor %6.2f   (%s)\n", what, rtf, load_average().c_str());
  std::fflush(stdout);
}

void figure(const char* what, const Run& r) {
  std::printf("%-58s: real-time factor %6.2f   (%s; CPU s per sim s: sim %.2f, peer %.2f)\n", what, r.rtf,
              load_average().c_str(), r.sim_cpu, r.peer_cpu);
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 6 && std::string(argv[1]) == "--answer") return answer(std::atoi(argv[2]), argv[3], argv[4], argv[5]);
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "--seconds" && has_value) o.seconds = std::atof(argv[++i]);
    else if (a == "--answerer") o.answerer = true;
    else if (a == "--deployment-only") o.deployment_only = true;
    else if (a == "--deployment-seconds" && has_value) o.deployment_seconds = std::atof(argv[++i]);
    else if (a == "--no-kinect") o.kinect = false;
    else if (a == "--control-profile" && has_value) o.control_profile = argv[++i];
    else if (a == "--clock-profile" && has_value) o.clock_profile = argv[++i];
    else if (a == "--clock-every" && has_value) o.clock_every = std::atoi(argv[++i]);
    else if (a == "--qos" && has_value) o.qos = absolute(argv[++i]);
    else if (a == "--world" && has_value) o.world = absolute(argv[++i]);
    else {
      std::fprintf(stderr, "bench_sim: unknown argument '%s'\nusage: bench_sim [--seconds S] [--answerer] "
                   "[--no-kinect] [--control-profile P] [--clock-profile P] [--clock-every N] [--qos FILE] [--world FILE] [--deployment-seconds S] [--deployment-only]\n", a.c_str());
      return 2;
    }
  }
  if (o.qos.empty()) o.qos = source_dir() + "/deployments/qos/ajar_qos.xml";
  if (o.world.empty()) o.world = source_dir() + "/hw_emulators/worlds/default.pbtxt";
  std::printf("bench_sim: %s, 1 ms steps, %.1f s of sim time per figure, %ld cores online\n", o.world.c_str(),
              o.seconds, sysconf(_SC_NPROCESSORS_ONLN));
  if (!o.control_profile.empty()) std::printf("hw/arm/state + hw/arm/torque_cmd on QoS profile '%s'\n", o.control_profile.c_str());
  if (o.deployment_only) {
    const Run r = deployment_lockstep(o, source_dir() + "/deployments/sim.pbtxt");
    std::printf("%-58s: real-time factor %6.2f   (%s; CPU s per sim s, all components: %.2f)\n",
                "deployments/sim.pbtxt, every component in lockstep", r.rtf, load_average().c_str(), r.sim_cpu);
    return r.rtf > 0 ? 0 : 1;
  }
  figure("world alone (physics + sensor readings, no DDS)", world_alone(o));
  if (o.kinect) {
    for (int ds : {1, 2, 4}) kinect_cost(o, 20, ds);
  }
  figure("lockstep, ajar_sim + ajar_arm processes, Kinect off", lockstep(o, 0, -1, true));
  if (o.clock_profile.empty()) {
    Options fast = o;
    fast.clock_profile = "clock_fast";
    figure("  the same, clock readers bound to \"clock_fast\"", lockstep(fast, 1, -1, true));
    fast.clock_every = 10;
    figure("  the same, and the clock every 10 steps", lockstep(fast, 2, -1, true));
  }
  if (o.kinect) {
    figure("lockstep, ajar_sim + ajar_arm processes, Kinect 30 Hz", lockstep(o, 3, 30, true));
    figure("  the same, Kinect rendered at 320 x 240 (downsample 2)", lockstep(o, 4, 30, true, 2));
    figure("  the same, Kinect rendered at 160 x 120 (downsample 4)", lockstep(o, 5, 30, true, 4));
  }
  if (o.deployment_seconds > 0) {
    const Run r = deployment_lockstep(o, source_dir() + "/deployments/sim.pbtxt");
    std::printf("%-58s: real-time factor %6.2f   (%s; CPU s per sim s, all components: %.2f)\n",
                "deployments/sim.pbtxt, every component in lockstep", r.rtf, load_average().c_str(), r.sim_cpu);
  }
  if (o.answerer) {
    figure("lockstep, ajar_sim + minimal answerer, Kinect off", lockstep(o, 6, -1, false));
    if (o.kinect) figure("lockstep, ajar_sim + minimal answerer, Kinect 30 Hz", lockstep(o, 7, 30, false));
  }
  return 0;
}
