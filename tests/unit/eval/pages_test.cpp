// The HTML pages: `ajar report` of a shipped trace (hw_emulators/traces/door.mcap, recorded from
// the emulated world) and `ajar eval --report`'s index, checked for drawn plots (polylines with
// points, bars) and the tables; the page is self-contained (no script, no external reference).
#include <gtest/gtest.h>

#include <algorithm>

#include "ajar/eval/index_page.hpp"
#include "ajar/eval/summary.hpp"
#include "ajar/eval/trace_page.hpp"

#ifndef AJAR_SOURCE_DIR_DEFAULT
#define AJAR_SOURCE_DIR_DEFAULT "."
#endif

namespace ajar::eval {
namespace {

size_t count(const std::string& s, const std::string& what) {
  size_t n = 0;
  for (size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + 1)) ++n;
  return n;
}

void expect_self_contained(const std::string& html) {
  EXPECT_EQ(html.find("<script"), std::string::npos);
  for (const char* ref : {"src=\"http", "href=\"http", "src=\"//", "href=\"//"}) {
    EXPECT_EQ(html.find(ref), std::string::npos) << "a page refers to the network: " << ref;
  }
}

TEST(TracePage, ADoorTraceIsDrawn) {
  const TraceSeries s = read_trace(std::string(AJAR_SOURCE_DIR_DEFAULT) + "/hw_emulators/traces/door.mcap");
  EXPECT_GT(s.truth.size(), 100u);
  EXPECT_GT(s.wrench.size(), 100u);
  EXPECT_GT(s.gripper.size(), 100u);
  EXPECT_GT(s.phases.size(), 3u);
  EXPECT_FALSE(s.events.empty());
  EXPECT_FALSE(s.tactile.empty());
  double max_angle = 0;
  for (const auto& t : s.truth) max_angle = std::max(max_angle, t.door_angle);
  EXPECT_GT(max_angle, 0.3) << "the door trace opens the door";
  const std::string html = trace_page(s, "door");
  expect_self_contained(html);
  // Opening, forces, torques, gripper position: four line plots, each with drawn points.
  size_t drawn = 0;  // polylines of more than 50 points (std::regex recurses per character: not here)
  for (size_t at = html.find("<polyline"); at != std::string::npos; at = html.find("<polyline", at + 1)) {
    const size_t a = html.find("points=\"", at) + 8, b = html.find('"', a);
    if (std::count(html.begin() + static_cast<long>(a), html.begin() + static_cast<long>(b), ',') > 50) ++drawn;
  }
  EXPECT_GE(drawn, 4u);
  EXPECT_GT(count(html, "class=\"heat\""), 3u);  // tactile images
  EXPECT_NE(html.find("SUCCESS"), std::string::npos);
}

TEST(TracePage, NotATraceIsAClearError) {
  EXPECT_THROW(read_trace(std::string(AJAR_SOURCE_DIR_DEFAULT) + "/README.md"), std::exception);
}

TEST(IndexPage, TablesBarsHistogramsAndALinePerTrial) {
  ajar::config::EvalReport r;
  r.mutable_options()->set_seed(1);
  r.mutable_options()->set_worlds(2);
  r.mutable_options()->set_total_trials(2);
  r.mutable_options()->add_strategies("fused");
  for (int i = 0; i < 2; ++i) {
    auto& t = *r.add_trials();
    t.set_index(i);
    t.set_world("w" + std::to_string(i));
    t.set_fixture("door");
    t.set_handle_type(i ? "knob" : "lever");
    t.set_direction("pull");
    t.set_openable(true);
    t.set_outcome(i ? ajar::config::FAILED : ajar::config::OPENED);
    t.set_time_to_open(i ? -1 : 18.0);
    t.set_peak_force(20 + i);
    t.set_trace("traces/000" + std::to_string(i) + "_w_fused.mcap");
  }
  *r.mutable_summary() = summarize(r);
  const std::string html = index_page(r);
  expect_self_contained(html);
  EXPECT_EQ(count(html, "<tr class="), 2u);
  EXPECT_NE(html.find("href=\"traces/0000_w_fused.html\""), std::string::npos);
  EXPECT_GE(count(html, "<svg"), 4u);           // two bar charts, two histograms
  EXPECT_GT(count(html, "fill=\"#4a7fb5\""), 3u);  // bars drawn
  EXPECT_NE(html.find("door/lever"), std::string::npos);
}

}  // namespace
}  // namespace ajar::eval
