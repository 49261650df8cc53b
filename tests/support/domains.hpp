// Every DDS domain the tests use, in one place (DDS domains 0-232 on Fast DDS's default ports).
// Tests run in parallel (`ctest -j`): two that share a domain hear each other's samples, which
// once broke CI. So a test takes its domain from here, never a literal, and claims it while it
// runs (a Claim): a second process that claims the same domain at the same time fails at
// once, naming the domain, instead of failing later in a way that looks like a bug.
// Deployment files under tests/integration/data/ carry their domain_id as a literal: it must be
// the one named here for that test (domains_registry_test checks every file against this table).
#pragma once

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <cstdint>
#include <string>
#include <string_view>

namespace ajar::test::domain {

struct Entry {
  std::string_view name;           // what runs on it
  int id;                          // the domain, or the first of a range
  int count = 1;                   // a range reserves `count` domains from `id`
  std::string_view test = {};      // the CTest executable (or script) that uses it
  std::string_view data_file = {};  // tests/integration/data/<data_file> whose domain_id this is, if any
};

// Named entries, grouped by the parts' old blocks (foundation 1-9, tactile/ft 10-19, camera 20-29,
// traces 30-39, sim 40-49, arm 50-59, perception 60-69, planner 70-79, distributed 80-84,
// runtime/monitor/lockstep 85-99, e2e 100-139, cli 143-149). A new test takes a free id, adds a constant and a kEntries row, and claims
// it (Claim below) while it runs.
// foundation (tests/integration/foundation_launch_test.cpp, cyclone_interop_test.cpp)
inline constexpr int kFoundationTalk = 1;         // data/foundation_talk.pbtxt
inline constexpr int kFoundationQosMismatch = 2;  // data/foundation_qos_mismatch.pbtxt
inline constexpr int kFoundationTypo = 3;         // data/foundation_typo.pbtxt (stops at parsing)
inline constexpr int kFoundationDuration = 4;     // a deployment the test writes
inline constexpr int kCycloneInterop = 5;
inline constexpr int kRegistryClaim = 6;       // domains_registry_test: Claim's own test, never joined
inline constexpr int kRuntimeConfigParse = 7;  // runtime_unit_test: a domain_id parsed, never joined
inline constexpr int kLaunchRestart = 8;       // launch_restart_test: a deployment the test writes
inline constexpr int kPackageOutside = 9;      // tests/package: a project built on an installed ajar
// tactile and F/T drivers (tactile_driver_test.cpp, ft_sensor_driver_test.cpp)
inline constexpr int kTactileDriver = 10;         // data/tactile_driver.pbtxt
inline constexpr int kFtSensorDriver = 11;        // data/ft_sensor_driver.pbtxt
inline constexpr int kTactileHardware = 12;       // data/tactile_hardware.pbtxt
inline constexpr int kTactileBadParameters = 13;  // data/tactile_bad_parameters.pbtxt
inline constexpr int kFtSensorHardware = 14;      // data/ft_sensor_hardware.pbtxt
inline constexpr int kFtSensorReuse = 15;         // ft_sensor_driver.pbtxt on a domain used again and again
// F/T hardware path: the driver against the Net F/T emulator on loopback (netft_hardware_test.cpp)
inline constexpr int kNetFtValues = 16;           // data/netft_hardware.pbtxt
inline constexpr int kNetFtLossy = 17;            // the same file, --domain 17
inline constexpr int kNetFtSilent = 18;           // the same file, --domain 18
inline constexpr int kFtSensorNonsense = 19;      // ft_sensor_driver.pbtxt, --domain 19
// camera (camera_pipeline_test.cpp: one domain per case, camera_bus.pbtxt's overridden but for the first)
inline constexpr int kCameraPipelineFrame = 20;     // data/camera_bus.pbtxt
inline constexpr int kCameraHardware = 21;          // data/camera_hardware.pbtxt
inline constexpr int kCameraPipelineOdometry = 22;
inline constexpr int kCameraPipelineBadFrame = 23;
inline constexpr int kBenchCameraFirst = 24;  // bench_camera_frame_latency: one domain per path, 24-26
inline constexpr int kBenchCameraCount = 3;
// traces
inline constexpr int kTraceGoldenFirst = 30;  // trace_golden_driver_test: one per trace and driver, 30-37
inline constexpr int kTraceGoldenCount = 8;
inline constexpr int kBenchTrace = 38;         // bench_trace's replay
inline constexpr int kTraceWorldGolden = 39;   // hw_emulators/traces/regenerate.sh (ajar_trace_world --domain)
// emulated world
inline constexpr int kSimLockstep = 40;        // data/sim_lockstep.pbtxt
inline constexpr int kTraceRoundTrip = 41;     // trace_round_trip_test
inline constexpr int kBenchSimFirst = 42;      // bench_sim: one domain per lockstep figure, 42-49
inline constexpr int kBenchSimCount = 8;
// arm
inline constexpr int kArmNode = 50;            // data/arm_node.pbtxt
inline constexpr int kArmSimClosedLoop = 51;   // data/arm_sim_closed_loop.pbtxt
inline constexpr int kFaultKillFirst = 52;     // fault_kill_test: one per component killed, 52-58
inline constexpr int kFaultKillCount = 7;
// perception
inline constexpr int kPerceptionNode = 60;     // data/perception_node.pbtxt
// 61-64: issue 16's soak and sanitizer work
inline constexpr int kSecurityRecordPlay = 61;  // security_test: ajar record / play of a secure deployment
inline constexpr int kSoakCountLoss = 62;       // soak_count_test: the case that loses samples
// planner
inline constexpr int kPlannerNode = 70;        // data/planner_node.pbtxt
inline constexpr int kPlannerExit = 71;        // data/planner_exit.pbtxt
// issue 18's benchmarks of the whole deployment (tests/bench), 72-74
inline constexpr int kBenchControlLoop = 72;   // bench_control_loop: sim.pbtxt on wall time, --domain 72
inline constexpr int kBenchDeploymentResources = 73;  // bench_deployment_resources.py: sim.pbtxt --domain 73
// distributed (issue 15): hosts made as network namespaces (distributed_door_test.cpp)
inline constexpr int kDistributedSimple = 80;  // deployments/multi_host.pbtxt, simple discovery
inline constexpr int kDistributedServer = 81;  // the same over a Discovery Server, no multicast
inline constexpr int kReplayLaunch = 82;       // data/replay_launch.pbtxt (replay_launch_test.cpp)
inline constexpr int kDistributedTwoHosts = 83;  // distributed_door_test: talker and listener on two hosts
inline constexpr int kDistributedTwoHostsSimple = 84;  // the same over simple discovery (multicast)
// runtime, monitor
inline constexpr int kRuntimeLockstep = 85;    // runtime_lockstep_test
inline constexpr int kRuntimeReader = 86;      // runtime_reader_test
inline constexpr int kMonitorNode = 87;        // data/monitor_node.pbtxt
// lockstep and end to end
inline constexpr int kLockstepQuiet = 88;   // lockstep_determinism_test, first run
inline constexpr int kLockstepLoaded = 89;  // lockstep_determinism_test, run under stress-ng
// 90 is free (it was sim_deployment_runs_to_a_verdict's, folded into lockstep_determinism_test).
inline constexpr int kBenchSimDeployment = 91;  // bench_sim's deployments/sim.pbtxt figure
inline constexpr int kBenchWrenchFirst = 92;    // bench_wrench_latency: one domain per path, 92-99
inline constexpr int kBenchWrenchCount = 8;
inline constexpr int kE2eFirst = 100;       // e2e_door_test: one domain per case, 100-139
inline constexpr int kE2eCount = 40;
// ajar eval (components/eval): its trials claim their domains with the same lock files
inline constexpr int kEvalDeterminismFirst = 141;  // eval_determinism_test: `ajar eval --jobs 2` from 141 (140 kept free)
inline constexpr int kEvalDeterminismCount = 2;
// cli (tests/integration/cli_echo_test.cpp: one domain per case)
inline constexpr int kCliEchoDecode = 143;       // `ajar echo` prints what `ajar trace cat` prints
inline constexpr int kCliEchoUnknownType = 144;  // `ajar echo` of a type without an IDL schema
inline constexpr int kRuntimeDataSharing = 145;  // runtime_data_sharing_test
inline constexpr int kEvalDefaultFirst = 150;      // `ajar eval`'s default --domain: trial slots 150-199
inline constexpr int kEvalDefaultCount = 50;
// DDS-Security (tests/security/security_test.cpp, secure_door_e2e_test.cpp), 200-209
inline constexpr int kSecurityNoCertificate = 200;
inline constexpr int kSecuritySensorOnly = 201;
inline constexpr int kSecurityOtherCa = 202;
inline constexpr int kSecurityCapturePlain = 203;
inline constexpr int kSecurityCaptureSecure = 204;
inline constexpr int kSecurityTools = 205;
inline constexpr int kSecurityDoor = 209;  // the default door opened with sim_secure.pbtxt
// Soak (tests/bench/soak/: bench_soak), 206-208
inline constexpr int kSoak = 206;       // bench_soak's default: the 10-minute soak of deployments/sim.pbtxt
inline constexpr int kSoakSmoke = 207;  // bench_soak_smoke (CTest, label bench)
inline constexpr int kSoakCount = 208;  // soak_count_test: the reliable-sample count on one participant
// Foxglove bridge (tests/integration/bridge_foxglove_test.cpp), 210-219
inline constexpr int kBridgeLive = 210;     // data/bridge_live.pbtxt: a Foxglove client during a run
inline constexpr int kBridgeRefusal = 211;  // `ajar bridge --publish arm/...` refused at start (never joins)
inline constexpr int kBridgePlanner = 212;  // data/bridge_planner.pbtxt: the planner takes a goal from Foxglove
inline constexpr int kBridgeBench = 213;    // tests/bench/bridge_forwarding.sh (bridge_live.pbtxt --domain 213)
// Standby drivers and swaps (tests/integration/swap_standby_test.cpp), 220-221
inline constexpr int kSwapStandby = 220;     // the F/T driver killed mid-pull, its standby takes over
inline constexpr int kSwapPerception = 221;  // perception strategies swapped mid-task
// Network cut, nonsense and floods, owned driver outputs (issue 15), 222-231
inline constexpr int kNetworkCut = 222;     // network_cut_test: arm_pc's cable pulled mid-pull
inline constexpr int kFtSensorFlood = 223;  // ft_sensor_driver.pbtxt, --domain 223: hw/ft/raw at 10x
inline constexpr int kTactileNonsense = 224;  // tactile_driver.pbtxt, --domain 224: nonsense and a flood
inline constexpr int kArmNodeFlood = 225;     // arm_node.pbtxt, --domain 225: hw/arm/state at 10x
inline constexpr int kCameraPipelineNonsense = 226;  // camera_bus.pbtxt, --domain 226: stamps back, a flood
inline constexpr int kPerceptionNonsense = 227;      // perception_node.pbtxt, --domain 227: nonsense inputs
inline constexpr int kStandbyTactile = 228;          // standby_tactile_test: the tactile driver killed, its standby on

inline constexpr int kMaxDomain = 232;  // the highest domain Fast DDS's default port mapping allows

inline constexpr std::array<Entry, 81> kEntries{{
    {"foundation talk", kFoundationTalk, 1, "foundation_launch_test", "foundation_talk.pbtxt"},
    {"foundation QoS mismatch", kFoundationQosMismatch, 1, "foundation_launch_test", "foundation_qos_mismatch.pbtxt"},
    {"foundation typo", kFoundationTypo, 1, "foundation_launch_test", "foundation_typo.pbtxt"},
    {"foundation duration", kFoundationDuration, 1, "foundation_launch_test"},
    {"cyclone interop", kCycloneInterop, 1, "cyclone_interop_test"},
    {"registry Claim test", kRegistryClaim, 1, "domains_registry_test"},
    {"runtime config parse", kRuntimeConfigParse, 1, "runtime_unit_test"},
    {"launch restart policy", kLaunchRestart, 1, "launch_restart_test"},
    {"package outside project", kPackageOutside, 1, "package_outside_project"},
    {"tactile driver", kTactileDriver, 1, "tactile_driver_test", "tactile_driver.pbtxt"},
    {"ft_sensor driver", kFtSensorDriver, 1, "ft_sensor_driver_test", "ft_sensor_driver.pbtxt"},
    {"tactile hardware", kTactileHardware, 1, "tactile_driver_test", "tactile_hardware.pbtxt"},
    {"tactile bad parameters", kTactileBadParameters, 1, "tactile_driver_test", "tactile_bad_parameters.pbtxt"},
    {"ft_sensor hardware", kFtSensorHardware, 1, "ft_sensor_driver_test", "ft_sensor_hardware.pbtxt"},
    {"ft_sensor domain reuse", kFtSensorReuse, 1, "ft_sensor_driver_test"},
    {"netft hardware values", kNetFtValues, 1, "netft_hardware_test", "netft_hardware.pbtxt"},
    {"netft hardware lost packets", kNetFtLossy, 1, "netft_hardware_test"},
    {"netft hardware silent device", kNetFtSilent, 1, "netft_hardware_test"},
    {"ft_sensor nonsense input", kFtSensorNonsense, 1, "ft_sensor_driver_test"},
    {"camera pipeline frame", kCameraPipelineFrame, 1, "camera_pipeline_test", "camera_bus.pbtxt"},
    {"camera hardware", kCameraHardware, 1, "camera_hardware_test", "camera_hardware.pbtxt"},
    {"camera pipeline odometry", kCameraPipelineOdometry, 1, "camera_pipeline_test"},
    {"camera pipeline bad frame", kCameraPipelineBadFrame, 1, "camera_pipeline_test"},
    {"bench camera frame latency", kBenchCameraFirst, kBenchCameraCount, "bench_camera_frame_latency"},
    {"trace golden drivers", kTraceGoldenFirst, kTraceGoldenCount, "trace_golden_driver_test"},
    {"bench trace", kBenchTrace, 1, "bench_trace"},
    {"trace world golden (regenerate.sh)", kTraceWorldGolden, 1, "regenerate.sh"},
    {"sim lockstep", kSimLockstep, 1, "sim_lockstep_test", "sim_lockstep.pbtxt"},
    {"trace round trip", kTraceRoundTrip, 1, "trace_round_trip_test"},
    {"bench sim", kBenchSimFirst, kBenchSimCount, "bench_sim"},
    {"arm node", kArmNode, 1, "arm_node_test", "arm_node.pbtxt"},
    {"arm sim closed loop", kArmSimClosedLoop, 1, "arm_sim_closed_loop_test", "arm_sim_closed_loop.pbtxt"},
    {"fault: kill -9 mid-task", kFaultKillFirst, kFaultKillCount, "fault_kill_test"},
    {"perception node", kPerceptionNode, 1, "perception_node_test", "perception_node.pbtxt"},
    {"planner node", kPlannerNode, 1, "planner_node_test", "planner_node.pbtxt"},
    {"planner exit", kPlannerExit, 1, "planner_node_test", "planner_exit.pbtxt"},
    {"bench control loop (wall-time sim.pbtxt)", kBenchControlLoop, 1, "bench_control_loop"},
    {"bench deployment resources (sim.pbtxt)", kBenchDeploymentResources, 1, "bench_deployment_resources.py"},
    {"distributed simple discovery", kDistributedSimple, 1, "distributed_door_test"},
    {"distributed discovery server", kDistributedServer, 1, "distributed_door_test"},
    {"replay through ajar launch", kReplayLaunch, 1, "replay_launch_test", "replay_launch.pbtxt"},
    {"distributed two hosts end together", kDistributedTwoHosts, 1, "distributed_door_test"},
    {"distributed two hosts, simple discovery", kDistributedTwoHostsSimple, 1, "distributed_door_test"},
    {"runtime lockstep", kRuntimeLockstep, 1, "runtime_lockstep_test"},
    {"runtime reader", kRuntimeReader, 1, "runtime_reader_test"},
    {"monitor node", kMonitorNode, 1, "monitor_node_test", "monitor_node.pbtxt"},
    {"lockstep_determinism quiet", kLockstepQuiet, 1, "lockstep_determinism_test"},
    {"lockstep_determinism loaded", kLockstepLoaded, 1, "lockstep_determinism_test"},
    {"bench sim deployment", kBenchSimDeployment, 1, "bench_sim"},
    {"bench wrench latency", kBenchWrenchFirst, kBenchWrenchCount, "bench_wrench_latency"},
    {"e2e (first of 40)", kE2eFirst, kE2eCount, "e2e_door_test"},
    {"eval determinism (2 job slots)", kEvalDeterminismFirst, kEvalDeterminismCount, "eval_determinism_test"},
    {"ajar echo decodes as trace cat", kCliEchoDecode, 1, "cli_echo_test"},
    {"ajar echo of an unknown type", kCliEchoUnknownType, 1, "cli_echo_test"},
    {"runtime data sharing off for external participants", kRuntimeDataSharing, 1, "runtime_data_sharing_test"},
    {"ajar eval default trial slots", kEvalDefaultFirst, kEvalDefaultCount, "ajar eval (not a test: its default --domain)"},
    {"Foxglove client during a run", kBridgeLive, 1, "bridge_foxglove_test", "bridge_live.pbtxt"},
    {"bridge refuses robot commands", kBridgeRefusal, 1, "bridge_foxglove_test"},
    {"planner takes a goal from Foxglove", kBridgePlanner, 1, "bridge_foxglove_test", "bridge_planner.pbtxt"},
    {"bridge forwarding benchmark", kBridgeBench, 1, "tests/bench/bridge_forwarding.sh"},
    {"security: no certificate", kSecurityNoCertificate, 1, "security_test"},
    {"security: sensor-only identity", kSecuritySensorOnly, 1, "security_test"},
    {"security: another CA", kSecurityOtherCa, 1, "security_test"},
    {"security: capture without security", kSecurityCapturePlain, 1, "security_test"},
    {"security: capture with security", kSecurityCaptureSecure, 1, "security_test"},
    {"security: tools join as ajar_tools", kSecurityTools, 1, "security_test"},
    {"security: the default door, secure", kSecurityDoor, 1, "secure_door_e2e_test"},
    {"soak benchmark", kSoak, 1, "bench_soak"},
    {"soak benchmark smoke", kSoakSmoke, 1, "bench_soak"},
    {"soak reliable-sample count", kSoakCount, 1, "soak_count_test"},
    {"soak reliable-sample count, samples lost", kSoakCountLoss, 1, "soak_count_test"},
    {"security: ajar record and play join a secure deployment", kSecurityRecordPlay, 1, "security_test"},
    {"standby F/T driver takes over", kSwapStandby, 1, "swap_standby_test"},
    {"perception swapped mid-task", kSwapPerception, 1, "swap_standby_test"},
    {"network cut mid-task", kNetworkCut, 1, "network_cut_test"},
    {"ft_sensor flood", kFtSensorFlood, 1, "ft_sensor_driver_test"},
    {"tactile nonsense and flood", kTactileNonsense, 1, "tactile_driver_test"},
    {"arm state flood", kArmNodeFlood, 1, "arm_node_test"},
    {"camera stamps back and flood", kCameraPipelineNonsense, 1, "camera_pipeline_test"},
    {"perception nonsense inputs", kPerceptionNonsense, 1, "perception_node_test"},
    {"standby tactile driver takes over", kStandbyTactile, 1, "standby_tactile_test"},
}};

/// The index in kEntries of the entry whose domains hold `id`, or -1.
constexpr int index_of(int id) {
  for (size_t i = 0; i < kEntries.size(); ++i) {
    if (id >= kEntries[i].id && id < kEntries[i].id + kEntries[i].count) return static_cast<int>(i);
  }
  return -1;
}
/// The entry whose domains hold `id`, or nullptr.
inline const Entry* find(int id) {
  const int i = index_of(id);
  return i < 0 ? nullptr : &kEntries[static_cast<size_t>(i)];
}

/// Every entry a valid domain range, and no two ranges overlapping (a single domain is a range of 1).
constexpr bool all_distinct() {
  for (size_t i = 0; i < kEntries.size(); ++i) {
    const Entry& a = kEntries[i];
    if (a.name.empty() || a.test.empty()) return false;  // also: kEntries' size larger than its rows
    if (a.count < 1 || a.id < 0 || a.id + a.count - 1 > kMaxDomain) return false;
    for (size_t j = i + 1; j < kEntries.size(); ++j) {
      const Entry& b = kEntries[j];
      if (a.id < b.id + b.count && b.id < a.id + a.count) return false;
    }
  }
  return true;
}
static_assert(all_distinct(), "two tests share a DDS domain in tests/support/domains.hpp");
static_assert(index_of(kE2eFirst + kE2eCount - 1) == index_of(kE2eFirst) &&
                  index_of(kTraceGoldenFirst + kTraceGoldenCount - 1) == index_of(kTraceGoldenFirst) &&
                  index_of(kE2eFirst) >= 0 && index_of(kTraceGoldenFirst) >= 0,
              "ranges are looked up by any of their domains");
static_assert(index_of(kMaxDomain) == -1, "a free domain belongs to no entry");

/// Holds domain `id` for this process (an exclusive lock on /tmp/ajar_test_domain_<id>.lock, freed
/// when the process ends, even by a crash). ok() is false while another Claim on `id` lives, in
/// this process or another.
class Claim {
 public:
  explicit Claim(int id) : id_(id) {
    const std::string path = "/tmp/ajar_test_domain_" + std::to_string(id) + ".lock";
    fd_ = ::open(path.c_str(), O_CREAT | O_RDWR | O_CLOEXEC, 0666);
    if (fd_ < 0) {
      open_error_ = "cannot open " + path + ": " + std::strerror(errno);
      return;
    }
    // flock's lock belongs to the open file description: a second Claim, even in this process,
    // opens its own and is refused until the first is destroyed.
    ok_ = ::flock(fd_, LOCK_EX | LOCK_NB) == 0;
  }
  ~Claim() {
    if (fd_ >= 0) ::close(fd_);
  }
  Claim(const Claim&) = delete;
  Claim& operator=(const Claim&) = delete;
  bool ok() const { return ok_; }
  int id() const { return id_; }
  std::string error() const {
    if (!open_error_.empty()) return "DDS domain " + std::to_string(id_) + " not claimed: " + open_error_;
    return "DDS domain " + std::to_string(id_) + " is in use by another test running now: give this test " +
           "its own domain in tests/support/domains.hpp";
  }

 private:
  int id_;
  int fd_ = -1;
  bool ok_ = false;
  std::string open_error_;
};

}  // namespace ajar::test::domain
