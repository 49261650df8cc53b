// The control loop and the arm's EPC loop of the default deployment on wall time (issue 18).
//
// Runs deployments/sim.pbtxt through the real `ajar launch` with `clock: CLOCK_WALL` and the world
// in real-time mode (control_loop/wall_launch.hpp: every component, rate and parameter as in the
// file: world 1 kHz with the Kinect at 30 Hz, F/T driver 1 kHz, planner at its loop rate (50 Hz),
// arm 1 kHz, camera, perception, tactile, monitor), and records from the bus, for --seconds after
// a --warmup:
//   hw/ft/raw (world), ft/wrench_world (ft_sensor), arm/equilibrium_point (planner),
//   hw/arm/torque_cmd (arm)
// with their DDS source timestamps (when each component's process wrote them) and stamps.
// control_loop/analysis.hpp says what is made of them:
//   1. the control loop: a raw F/T sample leaving the world -> the arm's first torque command
//      that carries a planner step that had the F/T driver's wrench of it, p50 / p99 / max, per
//      sample (with the wait for the planner's next step) and per planner step (its newest sample);
//   2. the EPC loop: the period between the arm's torque commands (written in its state callback,
//      where its control step runs), jitter |period - 1 ms| p99, missed world steps (unanswered, or
//      answered after the world's next step); goal p99 < 0.2 ms and < 0.1 % missed.
// Usage: bench_control_loop [--seconds S] [--warmup S] [--start-timeout S] [--json FILE]
//                           [--source-root DIR] [--log FILE] [--rt PRIO] [--kinect-off] [--smoke]
// --kinect-off: the world renders no Kinect frames, to see what the render costs the 1 kHz loops
// (a diagnosis: without frames the task stays in PERCEIVE; the figures say "(Kinect off)").
// --rt PRIO: the launch under `chrt -f PRIO` (every component SCHED_FIFO): what the loops give
// without the wait for a core. Per component the bench also gives the CPU its threads used and the
// time they waited on a run queue in the window (control_loop/process_stats.hpp): the profile of
// where a period goes.
// --smoke: exits 1 unless both loops were measured (at least 20 chains, 500 periods, latencies
// positive and under 1 s). Domain kBenchControlLoop (tests/support/domains.hpp). Without --smoke
// it exits 1 only when nothing was measured.
#include <sched.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <string>
#include <thread>

#include "../support/domains.hpp"
#include "ajar/EquilibriumPointPubSubTypes.h"
#include "ajar/runtime/participant.hpp"
#include "control_loop/analysis.hpp"
#include "control_loop/bus_tap.hpp"
#include "control_loop/process_stats.hpp"
#include "control_loop/wall_launch.hpp"
#include "device/ArmTorqueCommandPubSubTypes.h"
#include "device/RawWrenchPubSubTypes.h"
#include "geometry_msgs/WrenchStampedPubSubTypes.h"

namespace {

using namespace ajar::bench::control_loop;
using Steady = std::chrono::steady_clock;

struct Options {
  double seconds = 30, warmup = 3, start_timeout = 180;
  std::string json, root = ".", log;
  bool smoke = false;
  int rt = 0;  // > 0: the whole launch SCHED_FIFO at this priority (chrt -f)
  bool kinect_off = false;
};

std::string self_dir() {
  char buf[4096];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof(buf) - 1);
  std::string p(buf, n > 0 ? static_cast<size_t>(n) : 0);
  return p.substr(0, p.find_last_of('/'));
}

double cpu_seconds_self() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

std::string load_average() {
  double l[3] = {0, 0, 0};
  if (getloadavg(l, 3) != 3) return "?";
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.2f %.2f %.2f", l[0], l[1], l[2]);
  return buf;
}

std::string json_percentiles(const Percentiles& p) {
  char buf[160];
  std::snprintf(buf, sizeof(buf), "\"count\": %zu, \"p50\": %.4f, \"p99\": %.4f, \"max\": %.4f", p.count, p.p50, p.p99, p.max);
  return buf;
}

void print(const char* what, const Percentiles& p) {
  std::printf("%-62s p50 %8.3f  p99 %8.3f  max %8.3f ms  (%zu)\n", what, p.p50, p.p99, p.max, p.count);
}

int usage() {
  std::fprintf(stderr, "usage: bench_control_loop [--seconds S] [--warmup S] [--start-timeout S] [--json FILE] "
                       "[--source-root DIR] [--log FILE] [--rt PRIO] [--kinect-off] [--smoke]\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (const char* d = std::getenv("AJAR_SOURCE_DIR")) o.root = d;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool v = i + 1 < argc;
    if (a == "--seconds" && v) o.seconds = std::atof(argv[++i]);
    else if (a == "--warmup" && v) o.warmup = std::atof(argv[++i]);
    else if (a == "--start-timeout" && v) o.start_timeout = std::atof(argv[++i]);
    else if (a == "--json" && v) o.json = argv[++i];
    else if (a == "--source-root" && v) o.root = argv[++i];
    else if (a == "--log" && v) o.log = argv[++i];
    else if (a == "--smoke") o.smoke = true;
    else if (a == "--rt" && v) o.rt = std::atoi(argv[++i]);
    else if (a == "--kinect-off") o.kinect_off = true;
    else return usage();
  }
  if (o.seconds <= 0) return usage();
  const int domain = ajar::test::domain::kBenchControlLoop;
  ajar::test::domain::Claim claim(domain);
  if (!claim.ok()) {
    std::fprintf(stderr, "bench_control_loop: %s\n", claim.error().c_str());
    return 1;
  }
  const std::string deployment = o.root + "/deployments/sim.pbtxt";
  const std::string file = "/tmp/bench_control_loop_" + std::to_string(getpid()) + ".pbtxt";
  if (o.log.empty()) o.log = "/tmp/bench_control_loop_" + std::to_string(getpid()) + ".log";
  try {
    std::ofstream(file) << wall_time_variant(deployment, o.kinect_off);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_control_loop: %s\n", e.what());
    return 2;
  }

  if (o.rt > 0) {
    // The bench's own threads (Fast DDS creates them from this one, and they keep its policy) at
    // the components' priority: a starved tap would lose samples the components did not.
    sched_param sp{};
    sp.sched_priority = o.rt;
    if (sched_setscheduler(0, SCHED_FIFO, &sp) != 0) {
      std::fprintf(stderr, "bench_control_loop: --rt %d needs CAP_SYS_NICE (run as root, or without --rt)\n", o.rt);
      return 1;
    }
  }
  ajar::runtime::ParticipantOptions po;
  po.domain_id = static_cast<uint32_t>(domain);
  po.qos_file = o.root + "/deployments/qos/ajar_qos.xml";
  po.name = "bench_control_loop";
  std::unique_ptr<ajar::runtime::Participant> participant;
  try {
    participant = std::make_unique<ajar::runtime::Participant>(po);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_control_loop: %s\n", e.what());
    return 2;
  }
  BusTap<device::msg::RawWrenchPubSubType> raw(*participant, "hw/ft/raw", "sensor_1khz",
                                                [](const device::msg::RawWrench& m, Sample& s) { s.stamp = stamp_ns(m.stamp()); });
  BusTap<geometry_msgs::msg::WrenchStampedPubSubType> wrench(
      *participant, "ft/wrench_world", "sensor_1khz_owned",
      [](const geometry_msgs::msg::WrenchStamped& m, Sample& s) { s.stamp = stamp_ns(m.header().stamp()); });
  BusTap<ajar::msg::EquilibriumPointPubSubType> ep(
      *participant, "arm/equilibrium_point", "command",
      [](const ajar::msg::EquilibriumPoint& m, Sample& s) { s.stamp = stamp_ns(m.header().stamp()); });
  BusTap<device::msg::ArmTorqueCommandPubSubType> torque(
      *participant, "hw/arm/torque_cmd", "control_fast", [](const device::msg::ArmTorqueCommand& m, Sample& s) {
        s.stamp = stamp_ns(m.stamp());
        s.step = m.step();
      });
  auto set_recording = [&](bool on) {
    raw.set_recording(on);
    wrench.set_recording(on);
    ep.set_recording(on);
    torque.set_recording(on);
  };

  std::printf("bench_control_loop: %s on wall time (CLOCK_WALL, the world in real-time mode%s%s), domain %d, %ld cores, "
              "load %s; launch output in %s\n", deployment.c_str(), o.rt > 0 ? ", SCHED_FIFO" : "",
              o.kinect_off ? ", Kinect off" : "", domain, sysconf(_SC_NPROCESSORS_ONLN), load_average().c_str(), o.log.c_str());
  std::fflush(stdout);
  Launch launch(self_dir() + "/ajar", file, domain, o.log, o.rt);
  // Until every stage writes: the world's F/T, the driver's wrench, the planner's EPs, the arm.
  const auto start = Steady::now();
  auto flowing = [&] { return raw.seen() > 0 && wrench.seen() > 0 && ep.seen() > 0 && torque.seen() > 0; };
  auto wait_for = [&](double seconds, auto done) {
    const auto until = Steady::now() + std::chrono::duration<double>(seconds);
    while (Steady::now() < until && launch.running() && !done()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));  // a measurement window on wall time
    }
  };
  wait_for(o.start_timeout, flowing);
  if (!flowing()) {
    std::fprintf(stderr, "bench_control_loop: after %.0f s not every stage wrote (hw/ft/raw %zu, ft/wrench_world %zu, "
                 "arm/equilibrium_point %zu, hw/arm/torque_cmd %zu samples)%s; see %s\n",
                 std::chrono::duration<double>(Steady::now() - start).count(), raw.seen(), wrench.seen(), ep.seen(),
                 torque.seen(), launch.running() ? "" : " and the launch ended", o.log.c_str());
    launch.stop();
    std::remove(file.c_str());
    return 1;
  }
  const double startup = std::chrono::duration<double>(Steady::now() - start).count();
  wait_for(o.warmup, [] { return false; });
  const std::string load_before = load_average();
  const double cpu0 = cpu_seconds_self();
  const SchedSnapshot sched0 = sched_snapshot(launch.pid());
  const auto t0 = Steady::now();
  set_recording(true);
  // Scheduler figures once a second: the last snapshot taken while the components lived counts
  // (a launch that ends, the planner's verdict, takes its processes' figures with it).
  SchedSnapshot sched1 = sched0;
  auto sched1_at = t0;
  const auto window_end = t0 + std::chrono::duration<double>(o.seconds);
  while (Steady::now() < window_end && launch.running()) {
    wait_for(std::min(1.0, std::chrono::duration<double>(window_end - Steady::now()).count()), [] { return false; });
    if (!launch.running()) break;
    SchedSnapshot now = sched_snapshot(launch.pid());
    if (now.size() < sched0.size()) break;  // components are ending
    sched1 = std::move(now);
    sched1_at = Steady::now();
  }
  set_recording(false);
  const double window = std::chrono::duration<double>(Steady::now() - t0).count();
  const auto sched = sched_window(sched0, sched1, std::chrono::duration<double>(sched1_at - t0).count());
  const double bench_cpu = (cpu_seconds_self() - cpu0) / window;
  const bool ended_early = !launch.running();
  const std::string load_after = load_average();
  launch.stop();
  std::remove(file.c_str());

  Recording rec{raw.take_recording(), wrench.take_recording(), ep.take_recording(), torque.take_recording()};
  const ControlLoop cl = control_loop(rec);
  const EpcLoop epc = epc_loop(rec, 1.0);
  std::printf("every stage wrote %.1f s after the launch; recorded %.1f s%s (load %s -> %s); samples: hw/ft/raw %zu, "
              "ft/wrench_world %zu, arm/equilibrium_point %zu (%.1f Hz), hw/arm/torque_cmd %zu; this bench %.2f CPU s/s\n",
              startup, window, ended_early ? " (the launch ended: the planner's verdict or a failure)" : "",
              load_before.c_str(), load_after.c_str(), rec.raw.size(), rec.wrench.size(), rec.ep.size(), cl.ep_rate_hz,
              rec.torque.size(), bench_cpu);
  print("control loop: raw F/T -> torque cmd, per raw sample", cl.per_sample);
  print("  the same, every arrival taken at its write (bound)", cl.per_sample_at_write);
  print("control loop: per planner step, its newest raw F/T -> torque", cl.freshest);
  print("  the same, every arrival taken at its write (bound)", cl.freshest_at_write);
  std::printf("  stages (medians): ft_sensor %.3f ms, wait for the planner's step %.3f ms, planner step %.3f ms, "
              "EP -> arm torque %.3f ms; raw samples without a wrench seen %zu, unresolved at the end %zu\n",
              cl.ft_sensor_ms, cl.to_planner_step_ms, cl.planner_step_ms, cl.to_arm_torque_ms, cl.raw_without_wrench,
              cl.unresolved);
  print("EPC loop: arm period (torque cmd writes, 1 kHz, wall)", epc.period);
  print("EPC loop: arm jitter |period - 1 ms|", epc.jitter);
  print("  world step jitter |period - 1 ms| (hw/ft/raw writes)", epc.world_jitter);
  std::printf("EPC loop: missed %zu of %zu world steps (%.3f %%): unanswered %zu, late %zu; torque cmds the bench "
              "lost %zu\n", epc.unanswered + epc.late, epc.world_steps, epc.missed_percent, epc.unanswered, epc.late,
              epc.bench_lost);
  std::printf("per component in the window, s per wall s (/proc/PID/task/*/schedstat): CPU, waiting for a core; "
              "the thread that waited longest\n");
  for (const auto& [name, s] : sched) {
    std::printf("  %-12s CPU %5.2f  waiting %5.2f   %s: CPU %.2f, waiting %.2f\n", name.c_str(), s.cpu, s.wait,
                s.top_thread.c_str(), s.top_cpu, s.top_wait);
  }
  const bool jitter_met = epc.jitter.count > 0 && epc.jitter.p99 < 0.2;
  const bool missed_met = epc.world_steps > 0 && epc.missed_percent < 0.1;
  std::printf("goal EPC jitter p99 < 0.2 ms: %s; goal missed < 0.1 %%: %s\n", jitter_met ? "met" : "NOT met",
              missed_met ? "met" : "NOT met");

  if (!o.json.empty()) {
    std::ofstream j(o.json);
    char head[512];
    std::snprintf(head, sizeof(head), "{\n \"benchmark\": \"control_loop\", \"seconds\": %.1f, \"load_before\": \"%s\", "
                  "\"load_after\": \"%s\", \"ended_early\": %s, \"bench_cpu_s_per_s\": %.3f,\n",
                  window, load_before.c_str(), load_after.c_str(), ended_early ? "true" : "false", bench_cpu);
    j << head << " \"rt_priority\": " << o.rt << ",\n \"sched\": {";
    bool first = true;
    for (const auto& [name, s] : sched) {
      char row[256];
      std::snprintf(row, sizeof(row), "%s\n  \"%s\": {\"cpu\": %.3f, \"wait\": %.3f, \"top_thread\": \"%s\", \"top_cpu\": %.3f, "
                    "\"top_wait\": %.3f}", first ? "" : ",", name.c_str(), s.cpu, s.wait, s.top_thread.c_str(), s.top_cpu, s.top_wait);
      j << row;
      first = false;
    }
    j << "},\n \"paths\": [\n";
    const std::string fifo = std::string(o.rt > 0 ? " (SCHED_FIFO)" : "") + (o.kinect_off ? " (Kinect off)" : "");
    auto path = [&](const char* name, const Percentiles& p, const std::string& more, bool last = false) {
      j << "  {\"benchmark\": \"control_loop\", \"path\": \"" << name << fifo << "\", \"unit\": \"ms\", " << json_percentiles(p)
        << more << "}" << (last ? "\n" : ",\n");
    };
    char more[256];
    std::snprintf(more, sizeof(more), ", \"p99_at_write\": %.4f, \"rate_hz\": %.1f, \"ft_sensor_ms\": %.4f, "
                  "\"to_planner_step_ms\": %.4f, \"planner_step_ms\": %.4f, \"to_arm_torque_ms\": %.4f",
                  cl.per_sample_at_write.p99, cl.raw_rate_hz, cl.ft_sensor_ms, cl.to_planner_step_ms, cl.planner_step_ms,
                  cl.to_arm_torque_ms);
    path("control loop raw F/T -> torque cmd, per sample", cl.per_sample, more);
    std::snprintf(more, sizeof(more), ", \"p99_at_write\": %.4f, \"rate_hz\": %.1f", cl.freshest_at_write.p99, cl.ep_rate_hz);
    path("control loop per planner step, newest F/T -> torque", cl.freshest, more);
    path("EPC loop arm period (1 kHz, wall)", epc.period, "");
    std::snprintf(more, sizeof(more), ", \"world_steps\": %zu, \"unanswered\": %zu, \"late\": %zu, \"missed_percent\": %.4f, "
                  "\"bench_lost\": %zu", epc.world_steps, epc.unanswered, epc.late, epc.missed_percent, epc.bench_lost);
    path("EPC loop arm jitter |period - 1 ms|", epc.jitter, more);
    path("EPC loop world step jitter |period - 1 ms|", epc.world_jitter, "", true);
    char goals[640];
    std::snprintf(goals, sizeof(goals), " ],\n \"goals\": [\n  {\"goal\": \"EPC loop jitter p99 < 0.2 ms (wall, deployment running)%s\", "
                  "\"value\": \"%.3f ms\", \"met\": %s},\n  {\"goal\": \"EPC loop missed periods < 0.1 %%%s\", "
                  "\"value\": \"%.3f %% (%zu/%zu)\", \"met\": %s}\n ]\n}\n", fifo.c_str(), epc.jitter.p99,
                  jitter_met ? "true" : "false", fifo.c_str(), epc.missed_percent, epc.unanswered + epc.late, epc.world_steps,
                  missed_met ? "true" : "false");
    j << goals;
  }

  const bool measured = cl.per_sample.count > 0 && epc.period.count > 0;
  if (o.smoke) {
    std::string why;
    if (cl.per_sample.count < 20) why += " fewer than 20 F/T samples traced to a torque command;";
    if (epc.period.count < 500) why += " fewer than 500 arm periods;";
    if (measured && (cl.per_sample.p50 <= 0 || cl.per_sample.max >= 1000)) why += " a control-loop latency <= 0 or >= 1 s;";
    if (!why.empty()) {
      std::fprintf(stderr, "bench_control_loop --smoke:%s see %s\n", why.c_str(), o.log.c_str());
      return 1;
    }
  }
  return measured ? 0 : 1;
}
