// Golden traces (hw_emulators/traces/*.mcap): the shipped files are sound, tell their scenario
// apart (door, drawer, slip, locked) from the decoded samples alone, and are exactly what the
// synthetic device emulators produce: each is regenerated into a temporary file and compared
// sample by sample (numbers within 1e-9, frames byte for byte).
// AJAR_REGENERATE_GOLDEN=1 rewrites the shipped files instead (as hw_emulators/traces/regenerate.sh).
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

SynthOptions shipped_options(Scenario s) {  // as regenerate.sh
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

TEST_P(GoldenTrace, IsSoundAndMatchesTheEmulators) {
  const std::string path = golden(scenario_name(GetParam()));
  if (std::getenv("AJAR_REGENERATE_GOLDEN")) {
    write_synthetic_trace(path, shipped_options(GetParam()));
    GTEST_SKIP() << "regenerated " << path;
  }
  ASSERT_TRUE(std::filesystem::exists(path)) << path;
  McapReader r(path);
  CheckReport report = r.check();
  EXPECT_TRUE(report.ok) << (report.problems.empty() ? "" : report.problems.front());
  EXPECT_FALSE(r.summary().recovered);
  EXPECT_EQ(r.summary().channels.size(), 4u);

  const auto tmp = std::filesystem::temp_directory_path() / ("ajar_golden_" + std::to_string(::getpid()) + ".mcap");
  write_synthetic_trace(tmp.string(), shipped_options(GetParam()));
  auto shipped = decode(path);
  auto fresh = decode(tmp.string());
  std::filesystem::remove(tmp);
  ASSERT_EQ(shipped.size(), fresh.size());
  for (const auto& [topic, s] : shipped) {
    SCOPED_TRACE(topic);
    const Series& f = fresh.at(topic);
    ASSERT_EQ(s.values.size(), f.values.size());
    ASSERT_EQ(s.raw.size(), f.raw.size());
    for (size_t i = 0; i < s.values.size(); ++i) {
      for (const auto& [field, v] : s.values[i]) {
        ASSERT_NEAR(v, f.values[i].at(field), 1e-9) << "sample " << i << " " << field;
      }
    }
    for (size_t i = 0; i < s.raw.size(); ++i) ASSERT_TRUE(s.raw[i] == f.raw[i]) << "frame " << i;
  }

  // The scenario shows in the data: pull force from F/T z (bias 1.2 N, gripper 0.97 * 8.83 N),
  // arm motion, tactile contact.
  const Series& ft = shipped.at("/hw/ft/raw");
  const Series& arm = shipped.at("/hw/arm/state");
  const Series& tac = shipped.at("/hw/tactile/raw");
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
