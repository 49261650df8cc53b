// ajar_package_check: a program of another project, built against an installed ajar only
// (find_package(ajar), tests/package/CMakeLists.txt). It checks what such a project relies on:
//   1. the installed deployment loads, and the paths inside it (QoS profiles, the world, the
//      robot) resolve to installed files: share/ajar keeps the source layout;
//   2. the planner core (ajar::planner_core) resolves the deployment's planner parameters;
//   3. the runtime (ajar::runtime) with the installed QoS profiles carries one task/goal sample
//      between two participants on this test's own domain (kPackageOutside).
// Exit 0 when all hold; else 1, with what failed on stderr.
#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <string>

#include "ajar/TaskGoalPubSubTypes.h"
#include "ajar/planner/settings.hpp"
#include "ajar/runtime/config.hpp"
#include "ajar/runtime/data_files.hpp"
#include "ajar/runtime/participant.hpp"
#include "domains.hpp"

namespace {

namespace fs = std::filesystem;
int failures = 0;

void check(bool ok, const std::string& what) {
  std::cout << (ok ? "ok    " : "FAIL  ") << what << "\n";
  if (!ok) ++failures;
}

}  // namespace

int main() {
  const std::string data = AJAR_DATA_DIR;
  const std::string deployment_file = data + "/deployments/sim.pbtxt";

  // 1. The installed deployment and the files it names.
  ajar::config::Deployment d;
  try {
    d = ajar::runtime::load_deployment(deployment_file);
  } catch (const std::exception& e) {
    std::cerr << "cannot load the installed deployment: " << e.what() << "\n";
    return 1;
  }
  const std::string qos = ajar::runtime::resolve_relative_to(deployment_file, d.qos_file());
  check(fs::is_regular_file(qos), "QoS profiles at " + qos);
  const auto& sim = ajar::runtime::find_component(d, "sim", deployment_file);
  const std::string world = ajar::runtime::resolve_relative_to(deployment_file, sim.sim().world());
  check(fs::is_regular_file(world), "world at " + world);
  const auto& arm = ajar::runtime::find_component(d, "arm", deployment_file);
  const std::string robot = ajar::runtime::resolve_relative_to(deployment_file, arm.arm().robot());
  check(fs::is_regular_file(robot), "robot at " + robot);
  // An installed binary finds the same folder from its own path (<prefix>/bin/NAME).
  const std::string prefix = fs::path(data).parent_path().parent_path().string();
  check(ajar::runtime::installed_data_dir(prefix + "/bin/ajar") == fs::path(data).lexically_normal().string(),
        "installed_data_dir() of " + prefix + "/bin/ajar is " + data);

  // 2. The planner core on the deployment's parameters.
  const auto& planner = ajar::runtime::find_component(d, "planner", deployment_file);
  ajar::planner::PlannerSettings settings;
  std::string error;
  const bool resolved = ajar::planner::resolve_settings(planner.planner(), settings, error);
  check(resolved, "planner settings resolve" + (error.empty() ? "" : ": " + error));
  check(resolved && settings.loop_period > 0 && settings.loop_period <= 0.1,
        "planner loop period " + std::to_string(settings.loop_period) + " s");

  // 3. One sample over DDS with the installed profiles.
  ajar::test::domain::Claim claim(ajar::test::domain::kPackageOutside);
  if (!claim.ok()) {
    std::cerr << claim.error() << "\n";
    return 1;
  }
  ajar::runtime::ParticipantOptions options;
  options.domain_id = ajar::test::domain::kPackageOutside;
  options.qos_file = qos;
  options.name = "package_writer";
  ajar::runtime::Participant writer_side(options);
  options.name = "package_reader";
  ajar::runtime::Participant reader_side(options);

  std::mutex mutex;
  std::condition_variable cv;
  std::string received;
  auto reader = reader_side.make_reader<ajar::msg::TaskGoalPubSubType>(
      "task/goal", "event", [&](const ajar::msg::TaskGoal& g) {
        std::lock_guard<std::mutex> lock(mutex);
        received = g.task_id();
        cv.notify_all();
      });
  auto writer = writer_side.make_writer<ajar::msg::TaskGoalPubSubType>("task/goal", "event");
  check(writer->wait_for_matched(1, std::chrono::seconds(10)), "task/goal writer matched the reader");
  ajar::msg::TaskGoal goal;
  goal.task_id("outside-project-1");
  goal.strategy("fused");
  check(writer->publish(goal), "task/goal published");
  {
    std::unique_lock<std::mutex> lock(mutex);
    cv.wait_for(lock, std::chrono::seconds(10), [&] { return !received.empty(); });
  }
  check(received == "outside-project-1", "task/goal received with task_id '" + received + "'");

  std::cout << (failures ? "FAILED" : "PASSED") << " (" << failures << " failed)\n";
  return failures ? 1 : 0;
}
