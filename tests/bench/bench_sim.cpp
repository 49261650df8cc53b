// Real-time factor of the emulated world (issue 6): prints
//   1. the world alone (physics + every sensor reading, no DDS), default world;
//   2. lockstep over DDS: build/bin/ajar_sim in its own process, answered by a gravity-
//      compensating torque answerer in another process (this binary with --answer), with the
//      Kinect off, at 5 Hz and at 30 Hz.
// Usage: bench_sim [--seconds S]      (run from the source root, or set AJAR_SOURCE_DIR)
//        bench_sim --answer DOMAIN    (the answerer process; started by the bench itself)
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <mutex>
#include <string>
#include <vector>

#include "ajar/runtime/participant.hpp"
#include "ajar/runtime/time.hpp"
#include "ajar/sim/world.hpp"
#include "device/ArmStatePubSubTypes.h"
#include "device/ArmTorqueCommandPubSubTypes.h"
#include "rosgraph_msgs/ClockPubSubTypes.h"

extern char** environ;

namespace {

using Clock = std::chrono::steady_clock;

std::string source_dir() {
  const char* d = std::getenv("AJAR_SOURCE_DIR");
  return d ? d : ".";
}

std::string self_dir() {
  char buf[4096];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof(buf) - 1);
  std::string p(buf, n > 0 ? n : 0);
  return p.substr(0, p.find_last_of('/'));
}

std::string world_file() { return source_dir() + "/hw_emulators/worlds/default.pbtxt"; }

pid_t spawn(std::vector<std::string> args) {
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  if (posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ) != 0) return -1;
  return pid;
}

void stop(pid_t pid) {
  if (pid <= 0) return;
  kill(pid, SIGTERM);
  int status = 0;
  waitpid(pid, &status, 0);
}

double world_alone(double seconds) {
  auto w = ajar::sim::World::load(world_file(), {});
  const int steps = static_cast<int>(seconds / w->timestep());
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
  return seconds / wall;
}

int answer(int domain) {
  auto model = ajar::sim::World::load(world_file(), {});
  ajar::runtime::ParticipantOptions o;
  o.domain_id = static_cast<uint32_t>(domain);
  o.qos_file = source_dir() + "/deployments/qos/ajar_qos.xml";
  o.name = "bench_sim_answerer";
  ajar::runtime::Participant p(o);
  auto cmd = p.make_writer<device::msg::ArmTorqueCommandPubSubType>("hw/arm/torque_cmd", "control");
  std::mutex m;
  auto reader = p.make_reader<device::msg::ArmStatePubSubType>(
      "hw/arm/state", "control", [&](const device::msg::ArmState& s) {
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

// RTF of lockstep: sim seconds advanced per wall second, measured on the `clock` topic.
double lockstep(int domain, double kinect_rate_hz, double seconds) {
  const std::string dep = "/tmp/bench_sim_" + std::to_string(getpid()) + "_" + std::to_string(domain) + ".pbtxt";
  {
    std::ofstream f(dep);
    f << "name: \"bench_sim\"\ndomain_id: " << domain << "\nqos_file: \"" << source_dir()
      << "/deployments/qos/ajar_qos.xml\"\nclock: CLOCK_SIM\ncomponents { name: \"world\" kind: \"sim\" sim { world: \""
      << world_file() << "\" lockstep: true seed: 1 overrides { kinect_rate_hz: " << kinect_rate_hz << " } } }\n";
  }
  ajar::runtime::ParticipantOptions o;
  o.domain_id = static_cast<uint32_t>(domain);
  o.qos_file = source_dir() + "/deployments/qos/ajar_qos.xml";
  o.name = "bench_sim";
  ajar::runtime::Participant p(o);
  std::mutex m;
  std::condition_variable cv;
  double sim_now = 0;
  auto reader = p.make_reader<rosgraph_msgs::msg::ClockPubSubType>("clock", "clock", [&](const rosgraph_msgs::msg::Clock& c) {
    std::lock_guard<std::mutex> lock(m);
    sim_now = ajar::runtime::to_seconds(ajar::runtime::from_msg(c.clock()));
    cv.notify_all();
  });
  const pid_t answerer = spawn({self_dir() + "/bench_sim", "--answer", std::to_string(domain)});
  const pid_t sim = spawn({self_dir() + "/ajar_sim", "--deployment", dep, "--component", "world", "--log-level", "warn"});
  double rtf = 0;
  {
    std::unique_lock<std::mutex> lock(m);
    if (cv.wait_for(lock, std::chrono::seconds(60), [&] { return sim_now >= 0.3; })) {
      const double s0 = sim_now;
      const auto t0 = Clock::now();
      cv.wait_for(lock, std::chrono::duration<double>(seconds * 20), [&] { return sim_now >= s0 + seconds; });
      rtf = (sim_now - s0) / std::chrono::duration<double>(Clock::now() - t0).count();
    } else {
      std::fprintf(stderr, "lockstep did not start within 60 s\n");
    }
  }
  stop(sim);
  stop(answerer);
  std::remove(dep.c_str());
  return rtf;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 3 && std::string(argv[1]) == "--answer") return answer(std::atoi(argv[2]));
  double seconds = 5.0;
  if (argc == 3 && std::string(argv[1]) == "--seconds") seconds = std::atof(argv[2]);
  std::printf("bench_sim: default world (%s), 1 ms steps, %.1f s of sim time per figure\n", world_file().c_str(), seconds);
  std::printf("world alone (physics + sensor readings, no DDS): real-time factor %.1f\n", world_alone(seconds));
  std::fflush(stdout);
  std::printf("lockstep over DDS, Kinect off  : real-time factor %.2f\n", lockstep(45, -1, seconds));
  std::fflush(stdout);
  std::printf("lockstep over DDS, Kinect 5 Hz : real-time factor %.2f\n", lockstep(46, 5, seconds));
  std::fflush(stdout);
  std::printf("lockstep over DDS, Kinect 30 Hz: real-time factor %.2f\n", lockstep(47, 30, seconds));
  return 0;
}
