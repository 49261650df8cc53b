// ajar_trace_world: records a golden trace from the emulated world (hw_emulators/traces/*.mcap).
//   ajar_trace_world --case door|drawer|slip|locked -o FILE [--bin DIR] [--source DIR]
//                    [--domain N] [--kinect-hz HZ] [--max-seconds S] [--timeout S]
//   ajar_trace_world --reencode FILE     (an existing trace: the shipped sampling, zstd 19)
//
// Runs `ajar launch` of a deployment it writes: the MuJoCo world in lockstep (seed 1) with the
// case's world file, the arm, tactile (bus) and F/T (bus, tare on start) drivers, the planner
// (task from designated_point_W, exit_when_done) and the monitor, each a separate process. This
// tool plays perception (camera and perception are not run: the door observation is computed from
// the world file's geometry and published on the planner's task/goal), as the e2e test does, and
// records with the Recorder (raw CDR, recorded QoS):
//   device data   hw/ft/raw, hw/tactile/raw, hw/gripper/state, hw/kinect/frame, hw/gripper/cmd
//                 (not the arm's 1 kHz joint link hw/arm/state and hw/arm/torque_cmd: 8 MB a
//                 door opening after compression; the arm's effect is in arm/gripper_pose)
//   drivers       tactile/frame, tactile/features (tactile), ft/wrench, ft/wrench_world, ft/status
//                 (ft_sensor; kept at 100 Hz, golden_sampling.hpp), arm/gripper_pose (arm: the
//                 F/T driver's pose input)
//   task          task/goal, task/status, task/event, door/observation, sim/truth
// until the planner ends the launch (or --max-seconds of wall time: the trace then holds the
// first part of the task). Kinect frames at --kinect-hz (default 0.1, the world's least: a few frames) so a trace
// stays a few MB; the file is then re-encoded at zstd level 19.
// The world is deterministic in lockstep (same commands, same samples); the planner and drivers
// run on sim time but read their inputs as they arrive, so two runs agree closely, not bitwise.
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <CLI/CLI.hpp>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <iostream>
#include <thread>

#include "ajar/DoorObservationPubSubTypes.h"
#include "ajar/TaskGoalPubSubTypes.h"
#include "ajar/runtime/data_files.hpp"
#include "ajar/runtime/graph.hpp"
#include "ajar/sim/observed_door.hpp"
#include "ajar/runtime/participant.hpp"
#include "ajar/trace/golden_sampling.hpp"
#include "ajar/trace/mcap_reader.hpp"
#include "ajar/trace/mcap_writer.hpp"
#include "ajar/trace/recorder.hpp"

extern char** environ;

namespace {

namespace msg = ajar::msg;

// What this tool knows of each world file (its frame: door face at x = 0, handle mount at y = 0;
// W is the robot base at (robot_x, robot_y), yaw 0).
struct Case {
  std::string world;
  ajar::sim::DoorGeometry door;  // what the played perception reports (observed_door.hpp)
  // The task's direction: "pull" where the trace is of a pull (a door with auto direction tries
  // the push first, which doubles the trace); "auto" for the locked door, which tries both.
  std::string direction = "auto";
};

Case case_named(const std::string& name) {
  Case c;
  if (name == "door") {  // lever door pulled open, hinge on the robot's left
    c.world = "lever_pull.pbtxt"; c.door.robot_y = -0.25; c.door.hinge_right = false; c.direction = "pull";
  } else if (name == "drawer") {
    c.world = "drawer.pbtxt"; c.direction = "pull"; c.door.type = "bar"; c.door.robot_x = -0.92; c.door.robot_y = 0.3; c.door.height = 0.8; c.door.length = 0.14;
  } else if (name == "slip") {  // the default door whose handle turns slippery
    c.world = "slippery.pbtxt"; c.direction = "pull";
  } else if (name == "locked") {
    c.world = "locked.pbtxt";
  } else {
    throw std::invalid_argument("unknown case '" + name + "' (door, drawer, slip, locked)");
  }
  return c;
}

msg::DoorObservation observation(const Case& c, const std::string& task_id) {
  return ajar::sim::observed_door(c.door, task_id, "ajar_trace_world (world geometry)");
}

std::string write_deployment(const std::string& path, const Case& c, const std::string& src, int domain,
                             double kinect_hz) {
  const double gx = -c.door.robot_x - c.door.standoff, gy = -c.door.robot_y, gz = c.door.height;
  std::ofstream f(path);
  f << "name: \"golden\"\n"
    << "domain_id: " << domain << "\n"
    << "qos_file: \"" << src << "/deployments/qos/ajar_qos.xml\"\n"
    << "clock: CLOCK_SIM\n"
    << "components { name: \"sim\" kind: \"sim\" sim { world: \"" << src << "/hw_emulators/worlds/" << c.world
    << "\" lockstep: true seed: 1 overrides { kinect_rate_hz: " << (kinect_hz > 0 ? kinect_hz : -1) << " } } }\n"
    << "components { name: \"arm\" kind: \"arm\" arm { robot: \"" << src << "/deployments/robots/iiwa14.pbtxt\" } }\n"
    << "components { name: \"tactile\" kind: \"tactile\" source: SOURCE_BUS tactile { } }\n"
    << "components { name: \"ft_sensor\" kind: \"ft_sensor\" source: SOURCE_BUS ft_sensor { tare_on_start: true } }\n"
    << "components { name: \"planner\" kind: \"planner\" planner { designated_point_W: [" << gx << ", " << gy << ", "
    << gz << "] default_strategy: \"fused\" direction: \"" << c.direction
    << "\" exit_when_done: true perceive_timeout: 20 reach: 1.0 } }\n"
    << "components { name: \"monitor\" kind: \"monitor\" monitor { sensor_deadline: 2.0 } }\n"
    << "until_exit_of: \"planner\"\n";
  if (!f) throw std::runtime_error("cannot write the deployment " + path);
  return path;
}

// Re-encodes `in` into `out`: zstd level 19 in 8 MiB chunks (a shipped trace is written once and
// read often; the recorder itself compresses fast to keep up), channels and schemas in the same
// order, messages in log_time order, with the shipped sampling (golden_sampling.hpp: the F/T
// driver's outputs at 100 Hz).
void recompress(const std::string& in, const std::string& out) {
  ajar::trace::McapReader r(in);
  ajar::trace::WriterOptions wo;
  wo.compression = ajar::trace::Compression::kZstd;
  wo.compression_level = 19;
  wo.chunk_size = 8u << 20;
  ajar::trace::McapWriter w(out, wo);
  std::map<uint16_t, uint16_t> schema_ids, channel_ids;
  for (const auto& [id, sc] : r.summary().schemas) schema_ids[id] = w.add_schema(sc.name, sc.encoding, sc.data);
  for (const auto& [id, ch] : r.summary().channels) {
    channel_ids[id] = w.add_channel(ch.topic, ch.message_encoding, ch.schema_id ? schema_ids.at(ch.schema_id) : 0,
                                    ch.metadata);
  }
  auto cursor = r.messages();
  ajar::trace::MessageView m;
  while (cursor.next(m)) {
    if (!ajar::trace::golden_keeps(m.channel->topic, ajar::trace::leading_stamp_ns(m.data, m.size))) continue;
    w.write(channel_ids.at(m.channel->id), m.sequence, m.log_time, m.publish_time, m.data, m.size);
  }
  w.close();
}

std::atomic<bool> g_stop{false};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"record a golden trace from the emulated world (door, drawer, slip, locked)"};
  std::string name = "door", out, bin_dir, src;
  int domain = 39;
  double kinect_hz = 0.1, max_seconds = 0, timeout_s = 600;
  app.add_option("--case", name, "door, drawer, slip or locked")->check(CLI::IsMember({"door", "drawer", "slip", "locked"}));
  std::string reencode;
  app.add_option("-o,--output", out, "trace to write (.mcap)");
  app.add_option("--reencode", reencode,
                 "re-encode this trace in place with the shipped sampling and compression, then exit "
                 "(no run: for a trace recorded before a sampling change)");
  app.add_option("--bin", bin_dir, "folder of the ajar binaries (default: this tool's folder)");
  app.add_option("--source", src,
                 "root of the worlds, robots and QoS profiles (default: <prefix>/share/ajar of an "
                 "installed ajar, else the working directory, e.g. the source root)");
  app.add_option("--domain", domain, "DDS domain of the run (default 39)");
  app.add_option("--kinect-hz", kinect_hz, "Kinect frames per second of sim time (0 = camera off)");
  app.add_option("--max-seconds", max_seconds, "stop recording after this wall time (0 = when the task ends)");
  app.add_option("--timeout", timeout_s, "give up after this wall time [s]");
  CLI11_PARSE(app, argc, argv);
  if (!reencode.empty()) {
    try {
      const std::string tmp = reencode + ".reencoding";
      recompress(reencode, tmp);
      std::filesystem::rename(tmp, reencode);
      std::cout << reencode << ": " << std::filesystem::file_size(reencode) << " bytes\n";
      return 0;
    } catch (const std::exception& e) {
      std::cerr << "ajar_trace_world: --reencode " << reencode << ": " << e.what() << "\n";
      return 1;
    }
  }
  if (out.empty()) {
    std::cerr << "ajar_trace_world: -o FILE is required (the trace to record), or --reencode FILE\n";
    return 2;
  }
  if (bin_dir.empty()) bin_dir = std::filesystem::path(argv[0]).parent_path().string();
  if (src.empty()) src = ajar::runtime::installed_data_dir();
  if (src.empty()) src = ".";
  try {
    const Case c = case_named(name);
    const std::string deployment =
        write_deployment(out + ".deployment.pbtxt", c, std::filesystem::absolute(src).string(), domain, kinect_hz);
    ajar::runtime::ParticipantOptions po;
    po.domain_id = static_cast<uint32_t>(domain);
    po.qos_file = src + "/deployments/qos/ajar_qos.xml";
    po.name = "golden_perception";
    ajar::runtime::Participant perception(po);  // compiled types: plays perception
    auto obs = perception.make_writer<msg::DoorObservationPubSubType>("door/observation", "state");
    auto goals = perception.make_reader<msg::TaskGoalPubSubType>(
        "task/goal", "event", [&](const msg::TaskGoal& g) { obs->publish(observation(c, g.task_id())); });

    po.name = "golden_recorder";
    ajar::runtime::Participant rec_participant(po);  // raw CDR types: records
    ajar::runtime::GraphMonitor graph(static_cast<uint32_t>(domain), "golden_graph");
    ajar::trace::RecordOptions ro;
    const std::string raw = out + ".recording.mcap";
    ro.output = raw;
    ro.topics = {"hw/ft/raw", "hw/tactile/raw", "hw/gripper/state", "hw/kinect/frame", "hw/gripper/cmd", "tactile/frame", "tactile/features", "ft/wrench",
                 "ft/wrench_world", "ft/status", "arm/gripper_pose", "task/goal",
                 "task/status", "task/event", "door/observation", "sim/truth"};
    ro.writer.compression = ajar::trace::Compression::kZstd;
    ro.writer.compression_level = 9;  // small files; the recorder keeps up with lockstep rates
    ajar::trace::Recorder recorder(rec_participant, graph, ro);

    std::string launch_bin = bin_dir + "/ajar";
    std::vector<std::string> args = {launch_bin, "launch", deployment, "--domain", std::to_string(domain)};
    std::vector<char*> cargs;
    for (auto& a : args) cargs.push_back(a.data());
    cargs.push_back(nullptr);
    pid_t pid = -1;
    if (posix_spawn(&pid, launch_bin.c_str(), nullptr, nullptr, cargs.data(), environ) != 0) {
      throw std::runtime_error("cannot start " + launch_bin + " (build the ajar command, or pass --bin)");
    }
    ::signal(SIGINT, [](int) { g_stop = true; });
    ::signal(SIGTERM, [](int) { g_stop = true; });
    const auto t0 = std::chrono::steady_clock::now();
    int code = -1;
    for (;;) {
      recorder.poll();
      int status = 0;
      if (waitpid(pid, &status, WNOHANG) == pid) {
        code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
        pid = -1;
        break;
      }
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (g_stop || wall > timeout_s || (max_seconds > 0 && wall > max_seconds)) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));  // discovery polling period of a tool
    }
    recorder.close();
    if (pid > 0) {
      kill(pid, SIGTERM);
      waitpid(pid, nullptr, 0);
    }
    std::filesystem::remove(deployment);
    const auto s = recorder.stats();
    // The planner exits 0 on success and 3 on a failed task (the locked door); anything else is a
    // broken run, whose recording is kept next to the output for a look but not made a trace.
    if (code != 0 && code != 3) {
      std::cerr << "ajar_trace_world: the launch ended with " << code << " (see its log above); " << out
                << " not written, the recording is in " << raw << "\n";
      return 1;
    }
    recompress(raw, out);
    std::filesystem::remove(raw);
    std::cout << out << ": case " << name << " (" << c.world << "), launch exit " << code << ", " << s.messages
              << " messages on " << s.channels << " topics, " << s.file_bytes << " bytes\n";
  } catch (const std::exception& e) {
    std::cerr << "ajar_trace_world: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
