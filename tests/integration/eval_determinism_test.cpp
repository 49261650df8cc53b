// `ajar eval` twice on two small worlds (issue 12: "same seed and options, same JSON but for wall
// times"): the real deployment of each trial (every component a process, the world in lockstep,
// the Kinect rendered, camera and perception in the loop), first two trials at once (--jobs 2,
// each in its own DDS domain), then one at a time. A short sim-time limit keeps it to a few
// minutes; by then perception has answered and the planner has approached and touched the handle,
// so the compared JSON holds the perception errors, phases, forces and truth of a real run.
// Domains kEvalDeterminismFirst.. (tests/support/domains.hpp; `ajar eval --domain` claims them).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "../support/child_process.hpp"
#include "../support/domains.hpp"
#include "../support/process.hpp"
#include "ajar/eval/campaign.hpp"

namespace {

using ajar::test::bin;
using ajar::test::source_dir;

constexpr const char* kTimeLimit = "12";  // [s] sim time per trial

std::string report_dir(const std::string& name) { return testing::TempDir() + "ajar_eval_" + name; }

// `ajar eval` of the two worlds into report_dir(name); its exit code. `fresh`: the folder is
// emptied first (a --resume run keeps what is there).
int eval_exit_code(const std::string& name, const std::string& jobs, const std::vector<std::string>& extra = {},
                   bool fresh = true) {
  const std::string dir = report_dir(name);
  if (fresh) std::filesystem::remove_all(dir);
  const std::string src = source_dir();
  std::vector<std::string> args = {bin("ajar"), "eval", "--world", src + "/hw_emulators/worlds/lever_push.pbtxt",
                                   src + "/hw_emulators/worlds/drawer.pbtxt", "--seed", "3", "--time-limit", kTimeLimit,
                                   "--jobs", jobs, "--domain", std::to_string(ajar::test::domain::kEvalDeterminismFirst),
                                   "--deployment", src + "/deployments/sim.pbtxt", "--report", dir, "--json", dir + "/eval.json"};
  args.insert(args.end(), extra.begin(), extra.end());
  ajar::test::ChildProcess eval(args);
  EXPECT_TRUE(eval.started());
  int code = -1;
  const bool ended = eval.wait_for_exit(std::chrono::minutes(8), code);
  if (!ended) eval.stop();
  EXPECT_TRUE(ended) << "ajar eval did not end";
  return code;
}

ajar::config::EvalReport run_eval(const std::string& name, const std::string& jobs) {
  EXPECT_EQ(eval_exit_code(name, jobs), 0) << "ajar eval failed (its output is above)";
  return ajar::eval::read_report(report_dir(name) + "/eval.json");
}

TEST(EvalDeterminism, SameSeedSameJsonButForWallTimes) {
  const auto parallel = run_eval("jobs2", "2");
  const auto serial = run_eval("jobs1", "1");
  ASSERT_EQ(parallel.trials_size(), 2);
  ASSERT_EQ(serial.trials_size(), 2);
  for (const auto& t : serial.trials()) {
    std::printf("EVAL trial %u %s: %s, monitor '%s', max opening %.4f, peak %.2f N, perception found %u, error %.4f m, "
                "wall %.1f s\n", t.index(), t.world().c_str(), ajar::config::TrialOutcome_Name(t.outcome()).c_str(),
                t.monitor_final_event().c_str(), t.max_opening(), t.peak_force(), t.perception_check().found(),
                t.perception_check().handle_position_error(), t.wall_time());
    EXPECT_TRUE(t.error().empty()) << t.error();
    EXPECT_GE(t.sim_time(), 11.0) << "the trial ran to its limit";
    EXPECT_GT(t.phases_size(), 1) << "the planner went past PERCEIVE";
  }
  EXPECT_GT(serial.trials(0).wall_time(), 0.0);
  // What the lockstep holds today, asserted: the same outcomes, verdicts, phases at the same sim
  // times, variants, perception counts and the same world.
  for (int i = 0; i < 2; ++i) {
    const auto& p = parallel.trials(i);
    const auto& q = serial.trials(i);
    EXPECT_EQ(p.outcome(), q.outcome()) << p.world();
    EXPECT_EQ(p.monitor_final_event(), q.monitor_final_event()) << p.world();
    EXPECT_EQ(p.phases_size(), q.phases_size()) << p.world();
    for (int k = 0; k < std::min(p.phases_size(), q.phases_size()); ++k) {
      EXPECT_EQ(p.phases(k).SerializeAsString(), q.phases(k).SerializeAsString()) << p.world() << " phase " << k;
    }
    EXPECT_EQ(p.perception_check().found(), q.perception_check().found()) << p.world();
    EXPECT_EQ(p.designated_point_w(0), q.designated_point_w(0)) << p.world();
    EXPECT_NEAR(p.perception_check().handle_position_error(), q.perception_check().handle_position_error(), 1e-3);
    EXPECT_NEAR(p.peak_force(), q.peak_force(), 2.0) << p.world();
    EXPECT_NEAR(p.max_opening(), q.max_opening(), 1e-3) << p.world();
  }
  // The whole JSON but for wall times (issue 12): every force, opening and error to the bit.
  const std::string a = ajar::eval::to_json(ajar::eval::without_wall_times(parallel));
  const std::string b = ajar::eval::to_json(ajar::eval::without_wall_times(serial));
  if (a != b) {
    size_t at = 0;
    while (at < a.size() && at < b.size() && a[at] == b[at]) ++at;
    const size_t from = a.rfind('\n', at) == std::string::npos ? 0 : a.rfind('\n', at) + 1;
    ADD_FAILURE() << "the eval JSON of the two runs differs first at:\n  " << a.substr(from, at - from + 40)
                  << "\n  " << b.substr(from, at - from + 40);
  }
}

// A campaign cut short (here: the serial run's report with its second trial taken out) is finished
// by `--resume`: the kept trial is not run again (its wall time is the one written), the missing
// one runs, and the report is the whole campaign's. Other options are refused at once.
TEST(EvalDeterminism, ResumeRunsOnlyTheTrialsTheReportLacks) {
  const auto whole = run_eval("resume_whole", "1");
  ASSERT_EQ(whole.trials_size(), 2);
  const std::string dir = report_dir("resume_cut");
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  ajar::config::EvalReport cut = whole;
  cut.mutable_trials()->RemoveLast();
  ajar::eval::write_report(cut, dir + "/eval.json");

  EXPECT_EQ(eval_exit_code("resume_cut", "1", {"--strategy", "ft_only", "--resume"}, false), 2)
      << "a report of other options (another strategy) is refused";
  EXPECT_EQ(ajar::eval::read_report(dir + "/eval.json").trials_size(), 1) << "and left as it was";

  ASSERT_EQ(eval_exit_code("resume_cut", "1", {"--resume"}, false), 0);
  const auto resumed = ajar::eval::read_report(dir + "/eval.json");
  ASSERT_EQ(resumed.trials_size(), 2);
  EXPECT_EQ(resumed.trials(0).wall_time(), whole.trials(0).wall_time()) << "the kept trial was run again";
  EXPECT_EQ(ajar::eval::to_json(ajar::eval::without_wall_times(resumed)),
            ajar::eval::to_json(ajar::eval::without_wall_times(whole)));
}

}  // namespace
