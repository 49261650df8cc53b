// Golden traces (hw_emulators/traces/*.mcap, recorded from the emulated world by ajar_trace_world):
// the shipped files are sound (check, every sample decodes from its schema), hold the drivers'
// inputs and outputs the golden driver tests use, and tell their case apart from sim/truth and the
// F/T outputs alone. The synthetic device emulators (ajar_trace_synth, the fallback of
// regenerate.sh --synthetic) stay deterministic: two runs give the same samples, and their
// scenario shows in the raw data. (tests/integration/trace_golden_driver_test.cpp replays the
// shipped traces into the drivers.)
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <vector>

#include "ajar/trace/cdr.hpp"
#include "ajar/trace/idl.hpp"
#include "ajar/trace/mcap_reader.hpp"
#include "ajar/trace/synth.hpp"

namespace ajar::trace {
namespace {

std::string golden(const std::string& scenario) {
  std::string root = ".";
#ifdef AJAR_SOURCE_DIR_DEFAULT
  root = AJAR_SOURCE_DIR_DEFAULT;
#endif
  if (const char* src = std::getenv("AJAR_SOURCE_DIR")) root = src;
  return root + "/hw_emulators/traces/" + scenario + ".mcap";
}

SynthOptions shipped_options(Scenario s) {  // as regenerate.sh --synthetic
  SynthOptions o;
  o.scenario = s;
  o.duration_s = 6;
  o.kinect_hz = 1;
  o.seed = 1;
  return o;
}

struct Series {
  std::vector<std::map<std::string, double>> values;  // decoded numbers per sample
  std::vector<std::vector<uint8_t>> raw;              // bytes (Kinect frames)
};

std::map<std::string, Series> decode(const std::string& path) {
  McapReader r(path, ReaderOptions{true, uint64_t{1} << 30, RecoverMode::kNever});
  std::map<uint16_t, idl::Schema> schemas;
  for (const auto& [id, s] : r.summary().schemas) schemas[id] = idl::parse(s.data);
  std::map<std::string, Series> out;
  auto cur = r.messages();
  MessageView m;
  while (cur.next(m)) {
    Series& s = out[m.channel->topic];
    if (m.size > 100000) {
      s.raw.emplace_back(m.data, m.data + m.size);
    } else {
      s.values.push_back(cdr::flatten_numbers(schemas.at(m.schema->id), m.schema->name, m.data, m.size));
    }
  }
  return out;
}

class GoldenTrace : public ::testing::TestWithParam<Scenario> {};

double max_of(const Series& s, const std::string& field) {
  double m = -1e300;
  for (const auto& v : s.values) m = std::max(m, v.at(field));
  return m;
}

TEST_P(GoldenTrace, ShippedTraceIsSoundAndShowsItsCase) {
  const std::string path = golden(scenario_name(GetParam()));
  ASSERT_TRUE(std::filesystem::exists(path)) << path;
  McapReader r(path);
  CheckReport report = r.check();
  EXPECT_TRUE(report.ok) << (report.problems.empty() ? "" : report.problems.front());
  EXPECT_FALSE(r.summary().recovered);
  auto shipped = decode(path);  // throws if a sample does not decode from its schema
  for (const char* t : {"/hw/ft/raw", "/hw/tactile/raw", "/hw/gripper/state", "/hw/kinect/frame", "/arm/gripper_pose",
                        "/tactile/frame", "/tactile/features", "/ft/wrench", "/ft/wrench_world", "/ft/status",
                        "/sim/truth", "/task/status", "/task/event"}) {
    ASSERT_TRUE(shipped.count(t)) << path << " has no " << t;
  }
  EXPECT_GT(shipped.at("/hw/ft/raw").values.size(), 10000u);  // > 10 s at 1 kHz
  EXPECT_GT(shipped.at("/tactile/features").values.size(), 1000u);
  EXPECT_GE(shipped.at("/hw/kinect/frame").raw.size(), 1u);
  const Series& truth = shipped.at("/sim/truth");
  double peak_force = 0;  // |F| on the gripper [N]
  for (const auto& v : shipped.at("/ft/wrench_world").values) {
    peak_force = std::max(peak_force, std::hypot(v.at("wrench.force.x"), v.at("wrench.force.y"), v.at("wrench.force.z")));
  }
  switch (GetParam()) {
    case Scenario::kDoor:
      EXPECT_GT(max_of(truth, "door_angle"), 0.5);  // opened (35 deg in the recorded run)
      break;
    case Scenario::kSlip: {
      EXPECT_GT(max_of(truth, "door_angle"), 0.2);  // opened after the retry (19 deg in the recorded run)
      bool slip = false;
      for (const auto& v : shipped.at("/task/event").values) slip = slip || v.at("kind") == 3;  // SLIP
      EXPECT_TRUE(slip) << "no SLIP on task/event";
      break;
    }
    case Scenario::kDrawer:
      EXPECT_GT(max_of(truth, "drawer_travel"), 0.2);
      break;
    case Scenario::kLocked:
      EXPECT_LT(max_of(truth, "door_angle"), 0.02);  // nothing opened
      EXPECT_GT(peak_force, 20.0);                   // pressed past the probe force both ways (32 N recorded)
      break;
  }
}

TEST_P(GoldenTrace, SyntheticFallbackIsDeterministicAndShowsItsScenario) {
  const auto dir = std::filesystem::temp_directory_path();
  const auto a = dir / ("ajar_synth_a_" + std::to_string(::getpid()) + ".mcap");
  const auto b = dir / ("ajar_synth_b_" + std::to_string(::getpid()) + ".mcap");
  write_synthetic_trace(a.string(), shipped_options(GetParam()));
  write_synthetic_trace(b.string(), shipped_options(GetParam()));
  auto first = decode(a.string());
  auto second = decode(b.string());
  std::filesystem::remove(a);
  std::filesystem::remove(b);
  ASSERT_EQ(first.size(), 4u);
  ASSERT_EQ(first.size(), second.size());
  for (const auto& [topic, s] : first) {
    SCOPED_TRACE(topic);
    const Series& f = second.at(topic);
    ASSERT_EQ(s.values.size(), f.values.size());
    ASSERT_EQ(s.raw.size(), f.raw.size());
    for (size_t i = 0; i < s.values.size(); ++i) ASSERT_EQ(s.values[i], f.values[i]) << "sample " << i;
    for (size_t i = 0; i < s.raw.size(); ++i) ASSERT_TRUE(s.raw[i] == f.raw[i]) << "frame " << i;
  }

  // The scenario shows in the data: pull force from F/T z (bias 1.2 N, gripper 0.97 * 8.83 N),
  // arm motion, tactile contact.
  const Series& ft = first.at("/hw/ft/raw");
  const Series& arm = first.at("/hw/arm/state");
  const Series& tac = first.at("/hw/tactile/raw");
  double peak_pull = 0;
  for (const auto& v : ft.values) peak_pull = std::max(peak_pull, -(v.at("force_S[2]") - 1.2 + 0.97 * 0.9 * 9.81));
  double joint0_travel = std::fabs(arm.values.back().at("q[0]") - arm.values.front().at("q[0]"));
  auto max_count = [&](size_t i) {
    double m = 0;
    for (const auto& [k, v] : tac.values[i]) if (k.rfind("counts[", 0) == 0) m = std::max(m, v);
    return m;
  };
  const size_t mid_pull = tac.values.size() * 30 / 60;  // t = 3.0 s
  const size_t late_pull = tac.values.size() * 42 / 60;  // t = 4.2 s
  switch (GetParam()) {
    case Scenario::kDoor:
    case Scenario::kDrawer:
      EXPECT_GT(peak_pull, 8.0);
      EXPECT_LT(peak_pull, 22.2);  // under the ADA opening force
      EXPECT_GT(joint0_travel, 0.05);
      EXPECT_GT(max_count(late_pull), 1000);  // still grasped
      break;
    case Scenario::kSlip:
      EXPECT_GT(max_count(mid_pull), 1000);
      EXPECT_LT(max_count(late_pull), 200);  // contact lost
      break;
    case Scenario::kLocked:
      EXPECT_NEAR(peak_pull, 45.0, 1.0);  // up to the force limit
      EXPECT_LT(joint0_travel, 1e-9);     // nothing moves
      break;
  }
}

INSTANTIATE_TEST_SUITE_P(Shipped, GoldenTrace,
                         ::testing::Values(Scenario::kDoor, Scenario::kDrawer, Scenario::kSlip, Scenario::kLocked),
                         [](const auto& info) { return std::string(scenario_name(info.param)); });

}  // namespace
}  // namespace ajar::trace
