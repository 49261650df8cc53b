// Campaign planning, summary statistics, shards and merge (ajar/eval/campaign.hpp, summary.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <set>

#include "ajar/eval/campaign.hpp"
#include "ajar/eval/summary.hpp"
#include "ajar/eval/tables.hpp"

namespace ajar::eval {
namespace {

using ajar::config::Trial;

Trial trial(uint32_t i, ajar::config::TrialOutcome o, bool openable, double t_open, double force,
            const std::string& type = "lever", const std::string& dir = "pull") {
  Trial t;
  t.set_index(i);
  t.set_world("w" + std::to_string(i));
  t.set_fixture("door");
  t.set_handle_type(type);
  t.set_direction(dir);
  t.set_strategy("fused");
  t.set_openable(openable);
  t.set_locked(!openable);
  t.set_outcome(o);
  t.set_time_to_open(t_open);
  t.set_peak_force(force);
  t.set_wall_time(100 + i);
  return t;
}

ajar::config::EvalReport campaign(const std::vector<Trial>& trials, const std::string& shard = "") {
  ajar::config::EvalReport r;
  r.mutable_options()->set_seed(1);
  r.mutable_options()->set_worlds(10);
  r.mutable_options()->set_total_trials(10);
  r.mutable_options()->set_shard(shard);
  for (const auto& t : trials) *r.add_trials() = t;
  *r.mutable_summary() = summarize(r);
  return r;
}

TEST(Summary, RatesOverOpenableAndLocked) {
  const auto r = campaign({trial(0, ajar::config::OPENED, true, 10, 20), trial(1, ajar::config::OPENED, true, 30, 40),
                           trial(2, ajar::config::FALSE_LOCKED, true, -1, 47, "knob"),
                           trial(3, ajar::config::FAILED, true, -1, 10, "knob", "push"),
                           trial(4, ajar::config::REPORTED_LOCKED, false, -1, 30),
                           trial(5, ajar::config::TIMED_OUT, false, -1, 5)});
  const auto& a = r.summary().all();
  EXPECT_EQ(a.trials(), 6u);
  EXPECT_EQ(a.openable(), 4u);
  EXPECT_DOUBLE_EQ(a.success_rate(), 0.5);
  EXPECT_DOUBLE_EQ(a.false_locked_rate(), 0.25);
  EXPECT_DOUBLE_EQ(a.locked_detection_rate(), 0.5);
  EXPECT_DOUBLE_EQ(a.mean_time_to_open(), 20);
  EXPECT_DOUBLE_EQ(a.p90_time_to_open(), 30);
  EXPECT_DOUBLE_EQ(a.max_peak_force(), 47);
  EXPECT_DOUBLE_EQ(a.p90_peak_force(), 47);  // nearest rank: ceil(0.9 * 6) = 6th of 6
  EXPECT_EQ(a.above_force_limit(), 1u);
  EXPECT_EQ(a.timed_out(), 1u);
  ASSERT_EQ(r.summary().by_handle_type_size(), 2);
  EXPECT_EQ(r.summary().by_handle_type(0).key(), "door/knob");
  EXPECT_EQ(r.summary().by_handle_type(0).openable(), 2u);
  EXPECT_DOUBLE_EQ(r.summary().by_handle_type(1).success_rate(), 1.0);
  ASSERT_EQ(r.summary().by_direction_size(), 2);
  EXPECT_EQ(r.summary().by_direction(1).key(), "door/push");
  EXPECT_DOUBLE_EQ(r.summary().wall_time_total(), 100 * 6 + 15);
}

TEST(Summary, Percentile) {
  EXPECT_DOUBLE_EQ(percentile({}, 90), 0);
  EXPECT_DOUBLE_EQ(percentile({5}, 90), 5);
  std::vector<double> v;
  for (int i = 10; i >= 1; --i) v.push_back(i);
  EXPECT_DOUBLE_EQ(percentile(v, 90), 9);
  EXPECT_DOUBLE_EQ(percentile(v, 100), 10);
}

TEST(Shard, ParseAndSelect) {
  const Shard s = parse_shard("1/3");
  std::vector<uint32_t> got;
  for (uint32_t i = 0; i < 10; ++i) if (s.selects(i)) got.push_back(i);
  EXPECT_EQ(got, (std::vector<uint32_t>{1, 4, 7}));
  EXPECT_TRUE(parse_shard("").selects(5));
  // Every trial in exactly one shard.
  std::multiset<uint32_t> all;
  for (uint32_t k = 0; k < 4; ++k) {
    const Shard sk = parse_shard(std::to_string(k) + "/4");
    for (uint32_t i = 0; i < 17; ++i) if (sk.selects(i)) all.insert(i);
  }
  EXPECT_EQ(all.size(), 17u);
  for (uint32_t i = 0; i < 17; ++i) EXPECT_EQ(all.count(i), 1u);
}

TEST(Shard, BadSpecsAreClearErrors) {
  for (const char* bad : {"3", "3/3", "4/3", "a/3", "1/0", "-1/3", "1/", "/2", "1/2/3"}) {
    try {
      parse_shard(bad);
      ADD_FAILURE() << bad << " accepted";
    } catch (const EvalError& e) {
      EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
    }
  }
}

TEST(Campaign, StrategiesPerceptionAndSeeds) {
  EXPECT_EQ(parse_strategies("all").size(), 3u);
  EXPECT_EQ(parse_strategies("ft_only"), (std::vector<std::string>{"ft_only"}));
  EXPECT_THROW(parse_strategies("fuzed"), EvalError);
  EXPECT_THROW(check_perception("lidar"), EvalError);
  EXPECT_NO_THROW(check_perception("colour"));
  EXPECT_NE(world_seed(1, 0), world_seed(1, 1));
  EXPECT_NE(world_seed(1, 0), world_seed(2, 0));
}

TEST(Campaign, DesignatedPointWithinTwoCentimetresAndSeeded) {
  ajar::sim::HandleTruth t;
  t.grip_point_W = {0.7, -0.2, 1.0};
  double largest = 0;
  for (uint64_t s = 1; s <= 200; ++s) {
    const auto p = designated_point(t, s);
    const double d = std::hypot(p[0] - 0.7, p[1] + 0.2, p[2] - 1.0);
    largest = std::max(largest, d);
    EXPECT_LE(d, 0.02 + 1e-12);
    EXPECT_EQ(p, designated_point(t, s));
  }
  EXPECT_GT(largest, 0.015);  // the noise uses the ball, not a point
  EXPECT_NE(designated_point(t, 1), designated_point(t, 2));
}

TEST(Merge, JoinsShardsSortedAndRecomputes) {
  const auto a = campaign({trial(0, ajar::config::OPENED, true, 10, 20), trial(2, ajar::config::FAILED, true, -1, 5)}, "0/2");
  const auto b = campaign({trial(1, ajar::config::OPENED, true, 20, 30)}, "1/2");
  const auto m = merge({b, a});
  ASSERT_EQ(m.trials_size(), 3);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(m.trials(i).index(), static_cast<uint32_t>(i));
  EXPECT_TRUE(m.options().shard().empty());
  EXPECT_NEAR(m.summary().all().success_rate(), 2.0 / 3.0, 1e-12);
  // Round trip through the JSON files.
  const std::string path = ::testing::TempDir() + "eval_merge.json";
  write_report(m, path);
  const auto back = read_report(path);
  EXPECT_EQ(back.SerializeAsString(), m.SerializeAsString());
  EXPECT_NE(to_json(m).find("\"success_rate\""), std::string::npos);  // snake_case
  EXPECT_NE(to_json(m).find("\"OPENED\""), std::string::npos);        // enums by name
}

TEST(Merge, OverlapAndOtherCampaignsAreRefused) {
  const auto a = campaign({trial(0, ajar::config::OPENED, true, 10, 20)}, "0/2");
  EXPECT_THROW(merge({a, a}), EvalError);
  auto other = campaign({trial(1, ajar::config::OPENED, true, 10, 20)}, "1/2");
  other.mutable_options()->set_seed(2);
  EXPECT_THROW(merge({a, other}), EvalError);
  EXPECT_THROW(merge({}), EvalError);
}

TEST(Merge, BadJsonIsAClearError) {
  const std::string path = ::testing::TempDir() + "eval_bad.json";
  std::ofstream(path) << "{ \"trials\": 3 }";
  try {
    read_report(path);
    ADD_FAILURE() << "accepted";
  } catch (const EvalError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
  }
}

TEST(Report, WithoutWallTimesKeepsEverythingElse) {
  auto a = campaign({trial(0, ajar::config::OPENED, true, 10, 20)});
  auto b = a;
  b.mutable_trials(0)->set_wall_time(999);
  *b.mutable_summary() = summarize(b);
  EXPECT_NE(a.SerializeAsString(), b.SerializeAsString());
  EXPECT_EQ(without_wall_times(a).SerializeAsString(), without_wall_times(b).SerializeAsString());
}

TEST(Tables, PrintEveryTrialAndGroup) {
  const auto r = campaign({trial(0, ajar::config::OPENED, true, 10, 20), trial(1, ajar::config::REPORTED_LOCKED, false, -1, 30, "knob")});
  const std::string t = trials_table(r), s = summary_table(r), st = stage_table(r);
  EXPECT_NE(t.find("REPORTED_LOCKED"), std::string::npos);
  EXPECT_NE(s.find("door/knob"), std::string::npos);
  EXPECT_NE(st.find("door/lever/pull"), std::string::npos);
  EXPECT_NE(strategy_table(r).find("fused"), std::string::npos);
  EXPECT_NE(perception_table(r).find("door/lever"), std::string::npos);
}

}  // namespace
}  // namespace ajar::eval
