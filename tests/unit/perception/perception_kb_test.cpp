// Knowledge base: build (a few objects), save / load round trip, patterns per type, the matcher
// on its own templates, and the `ajar kb build` / `ajar kb info` verbs. Door motion detector and
// LaserScan to points.
#include <gtest/gtest.h>

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>

#include "ajar/perception/cli.hpp"
#include "ajar/perception/door_motion.hpp"
#include "ajar/perception/kb_builder.hpp"
#include "ajar/perception/scan.hpp"
#include "ajar/perception/template_library.hpp"
#include "config/knowledge_base.pb.h"

namespace ajar::perception {
namespace {

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / (name + "_" + std::to_string(::getpid()))).string();
}

TEST(KnowledgeBase, BuildSaveLoadMatch) {
  KbBuildOptions opt;
  opt.objects = {"lever_round_13", "knob_sphere_55", "thermostat"};
  opt.views_per_object = 3;
  const auto kb = build_knowledge_base(opt, nullptr);
  ASSERT_EQ(kb.templates_size(), 3);
  for (const auto& t : kb.templates()) {
    EXPECT_EQ(t.views_size(), 3) << t.object();
    for (const auto& v : t.views()) {
      EXPECT_EQ(v.vfh_size(), 308);
      EXPECT_GT(v.points_d_size(), 30 * 3);
      EXPECT_GT(v.extent_y(), 0.02f);
    }
  }
  ASSERT_EQ(kb.types_size(), 4);
  const std::string path = temp_path("kb.pb");
  save_knowledge_base(kb, path);
  const auto lib = TemplateLibrary::load(path);
  std::remove(path.c_str());
  EXPECT_EQ(lib->objects(), 3u);
  EXPECT_EQ(lib->views(), 9u);
  // A template matches itself at distance 0.
  Histogram308 h;
  for (int i = 0; i < 308; ++i) h[static_cast<std::size_t>(i)] = kb.templates(1).views(2).vfh(i);
  const auto m = lib->match_vfh(h);
  ASSERT_TRUE(m);
  EXPECT_EQ(m->object, "knob_sphere_55");
  EXPECT_EQ(m->handle_type, "knob");
  EXPECT_NEAR(m->distance, 0.0, 1e-6);
  EXPECT_NEAR(m->confidence, 1.0, 1e-6);
  // Seed 002 grasp patterns: lever type 2 (alpha from the free end), knob type 1 (centre).
  const auto lever = lib->grasp_rule("lever");
  ASSERT_TRUE(lever);
  EXPECT_TRUE(lever->from_free_end);
  EXPECT_GE(lever->alpha, 0.2);
  EXPECT_LE(lever->alpha, 0.5);
  EXPECT_FALSE(lib->grasp_rule("knob")->from_free_end);
  EXPECT_FALSE(lib->grasp_rule("pull")->fingers_vertical);
}

TEST(KnowledgeBase, RejectsGarbage) {
  const std::string path = temp_path("garbage.pb");
  {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    std::fputs("\xff\xff\xff not a protobuf", f);
    std::fclose(f);
  }
  EXPECT_THROW(TemplateLibrary::load(path), std::runtime_error);
  std::remove(path.c_str());
}

TEST(KnowledgeBase, CliBuildAndInfo) {
  const std::string path = temp_path("cli_kb.pb");
  {
    CLI::App app;
    add_cli_verbs(app);
    std::vector<std::string> args = {"ajar", "kb", "build", "-o", path, "--views", "2", "--objects",
                                     "lever_round_13,cube_6", "--no-points"};
    std::vector<const char*> argv;
    for (auto& a : args) argv.push_back(a.c_str());
    EXPECT_NO_THROW(app.parse(static_cast<int>(argv.size()), argv.data()));
  }
  const auto lib = TemplateLibrary::load(path);
  EXPECT_EQ(lib->objects(), 2u);
  EXPECT_EQ(lib->views(), 4u);
  EXPECT_EQ(lib->proto().templates(0).views(0).points_d_size(), 0);
  {
    CLI::App app;
    add_cli_verbs(app);
    std::vector<std::string> args = {"ajar", "kb", "info", path};
    std::vector<const char*> argv;
    for (auto& a : args) argv.push_back(a.c_str());
    testing::internal::CaptureStdout();
    EXPECT_NO_THROW(app.parse(static_cast<int>(argv.size()), argv.data()));
    const std::string out = testing::internal::GetCapturedStdout();
    EXPECT_NE(out.find("lever_round_13 (lever): 2 views"), std::string::npos) << out;
    EXPECT_NE(out.find("TWIST_LEVER"), std::string::npos) << out;
  }
  {
    CLI::App app;
    add_cli_verbs(app);
    const char* argv[] = {"ajar", "kb", "info", "/nonexistent.pb"};
    EXPECT_THROW(app.parse(4, argv), CLI::RuntimeError);
  }
  std::remove(path.c_str());
}

TEST(DoorMotion, CountsBeamsMovedMoreThanThreshold) {
  DoorMotionDetector d(0.005);
  const float inf = std::numeric_limits<float>::infinity();
  const ScanLayout layout{-0.1, 0.05, 0.1, 5.0};
  std::vector<float> ref = {1.0f, 1.0f, 1.0f, inf, 1.0f};
  EXPECT_FALSE(d.compare(ref, layout).reference_valid);
  d.set_reference(ref, layout);
  auto c = d.compare(ref, layout);
  EXPECT_TRUE(c.reference_valid);
  EXPECT_EQ(c.moved, 0u);
  EXPECT_EQ(c.compared, 4u);
  std::vector<float> now = {1.004f, 1.006f, 0.9f, 1.0f, std::nanf("")};
  c = d.compare(now, layout);
  EXPECT_EQ(c.compared, 3u);  // beam 3 invalid in the reference, beam 4 now
  EXPECT_EQ(c.moved, 2u);     // 6 mm and 10 cm; 4 mm is within the threshold
  EXPECT_EQ(c.receded, 1u);   // the 6 mm farther; the 10 cm nearer (the arm, say) is not
  EXPECT_FALSE(d.compare({1.0f}, layout).reference_valid);  // another scan layout
}

// A flat door 1 m ahead, 61 beams over +-30 degrees; the gripper at the door's centre line,
// 5 cm in front of it, its forearm coming back towards the sensor.
std::vector<float> flat_door(double door_x, const ScanLayout& l, std::size_t n) {
  std::vector<float> r(n);
  for (std::size_t i = 0; i < n; ++i) r[i] = static_cast<float>(door_x / std::cos(l.angle_min + i * l.angle_increment));
  return r;
}

TEST(DoorMotion, TheRobotsOwnGripperPushingIsNotTheDoorMoving) {
  const ScanLayout layout{-M_PI / 6, M_PI / 180, 0.1, 5.0};
  const std::size_t n = 61;
  BodyInScan body;
  body.segments.push_back({0.95, 0.0, 0.50, 0.0});
  body.radius = 0.10;
  // In the reference the gripper (a 6 cm wide block at 0.93-0.95 m) hides the door's centre;
  // now it has pushed 3 cm on towards the (locked) door, which has not moved.
  std::vector<float> ref = flat_door(1.0, layout, n), now = ref;
  for (std::size_t i = 0; i < n; ++i) {
    const double a = layout.angle_min + i * layout.angle_increment;
    if (std::abs(std::tan(a)) < 0.03) {
      ref[i] = static_cast<float>(0.93 / std::cos(a));
      now[i] = static_cast<float>(0.96 / std::cos(a));
    }
  }
  DoorMotionDetector unmasked(0.005), masked(0.005);
  unmasked.set_reference(ref, layout);
  EXPECT_GE(unmasked.compare(now, layout).receded, 3u) << "without the mask the gripper looks like the door";
  masked.set_reference(ref, layout, body);
  BodyInScan body_now = body;
  body_now.segments[0].ax += 0.03;
  body_now.segments[0].bx += 0.03;
  const MotionCount still = masked.compare(now, layout, body_now);
  EXPECT_EQ(still.moved, 0u);
  EXPECT_GT(still.masked, 0u);
  EXPECT_EQ(still.compared + still.masked, n);
  // The door itself swinging away (a push door giving way, 2 cm everywhere) is still seen.
  const MotionCount opening = masked.compare(flat_door(1.02, layout, n), layout, body_now);
  EXPECT_GE(opening.receded, 40u);
  EXPECT_EQ(opening.receded, opening.compared);
}

// A request and the scan of the same lockstep step reach perception in either order: on sim time
// both orders must give the same reference, the first scan stamped after the request.
TEST(DoorMotion, TheReferenceIsTheFirstScanAfterTheRequestWhicheverArrivesFirst) {
  constexpr std::int64_t t = 11'900'000'000, frame = 33'333'333;  // [ns] a request at a frame's stamp
  ReferenceRequest scan_first;
  EXPECT_FALSE(scan_first.take(t)) << "no request yet";
  scan_first.request(t, /*by_stamp=*/true);
  ReferenceRequest request_first;
  request_first.request(t, /*by_stamp=*/true);
  EXPECT_FALSE(request_first.take(t)) << "the scan of the request's own step is not after it";
  EXPECT_TRUE(request_first.take(t + frame));
  EXPECT_TRUE(scan_first.take(t + frame));
  EXPECT_FALSE(scan_first.pending());
  EXPECT_FALSE(scan_first.take(t + 2 * frame)) << "one reference per request";
  // On the wall clock (device stamps in their own time base): the next scan, whatever its stamp.
  ReferenceRequest wall;
  wall.request(t, /*by_stamp=*/false);
  EXPECT_TRUE(wall.take(5));
}

TEST(Scan, LaserScanToWorldPoints) {
  const float inf = std::numeric_limits<float>::infinity();
  const auto pts = scan_points_W({1.0f, inf, 2.0f}, -M_PI / 2, M_PI / 2, 0.1, 5.0, ScanPose{1.0, 0.5, M_PI / 2});
  ASSERT_EQ(pts.size(), 2u);  // the +Inf beam is no return
  EXPECT_NEAR(pts[0].x(), 2.0, 1e-9);  // beam -90 deg from a sensor facing +y: +x
  EXPECT_NEAR(pts[0].y(), 0.5, 1e-9);
  EXPECT_NEAR(pts[1].x(), 1.0 - 2.0, 1e-9);  // beam +90 deg: -x
  EXPECT_NEAR(pts[1].y(), 0.5, 1e-9);
}

}  // namespace
}  // namespace ajar::perception
