// LockedDetector alone: the planner's variants one after the other, each pushing or pulling at a
// force with or without door motion, then retreating. Default locked_force 27 N.
#include <gtest/gtest.h>

#include "ajar/monitor/detectors/locked.hpp"
#include "variants.hpp"

namespace ajar::monitor {
namespace {

using namespace test;

struct Planner {
  LockedDetector d{MonitorSettings{}};
  TaskView t, prev;
  std::vector<Finding> found;

  explicit Planner(uint32_t variants_total = 4) { t.variants_total = variants_total; }
  void step(Phase p, double force, bool moved = false) {
    t.phase = p;
    if (auto f = d.step(t, prev, force, moved)) found.push_back(*f);
    prev = t;
  }
  // One variant: 0.3 s operating the handle and 0.3 s opening at `force`, then 0.3 s retreat.
  void variant(VariantId v, double force, bool moved = false) {
    t.variant = v;
    for (int i = 0; i < 30; ++i) step(Phase::kOperateHandle, force, moved);
    for (int i = 0; i < 30; ++i) step(Phase::kOpen, force, moved);
    for (int i = 0; i < 30; ++i) step(Phase::kRetreat, 1.0);
  }
};

TEST(MonitorLockedDetector, RaisedWhenBothTipsReachTheForceWithoutMotion) {
  Planner s;
  s.variant(kPushLeft, 31.0);
  EXPECT_TRUE(s.found.empty());
  EXPECT_EQ(s.d.failed_variants(), (std::set<VariantId>{kPushLeft}));
  s.variant(kPushRight, 31.0);
  ASSERT_EQ(s.found.size(), 1u);  // when push/right retreated
  EXPECT_EQ(s.found[0].kind, EventKind::kLocked);
  EXPECT_TRUE(s.found[0].final);
  EXPECT_EQ(s.found[0].source, "ft/wrench_world, door/motion");
  EXPECT_EQ(s.found[0].evidence,
            "force reached locked_force 27 N without door motion on: push/left (31 N), push/right (31 N)");
}

TEST(MonitorLockedDetector, TheEvidenceListsTheFailedVariantsByName) {
  Planner s;
  s.variant(kPushLeft, 31.0);
  s.variant(kPullDown, 32.0);
  ASSERT_EQ(s.found.size(), 1u);
  EXPECT_EQ(s.found[0].evidence,
            "force reached locked_force 27 N without door motion on: pull/down (32 N), push/left (31 N)");
}

TEST(MonitorLockedDetector, DecidedWhenTheVariantEndsNotWhileItPushes) {
  Planner s;
  s.variant(kPushLeft, 31.0);
  s.t.variant = kPullDown;
  for (int i = 0; i < 30; ++i) s.step(Phase::kOpen, 40.0);
  EXPECT_TRUE(s.found.empty());
  s.step(Phase::kRetreat, 1.0);
  EXPECT_EQ(s.found.size(), 1u);
}

TEST(MonitorLockedDetector, NotRaisedWhenAVariantMovedTheDoorOrStayedBelowTheForce) {
  Planner moved;
  moved.variant(kPushLeft, 31.0);
  moved.variant(kPullDown, 31.0, true);
  EXPECT_TRUE(moved.found.empty());
  EXPECT_EQ(moved.d.failed_variants(), (std::set<VariantId>{kPushLeft}));
  Planner weak;
  weak.variant(kPushLeft, 26.9);
  weak.variant(kPushRight, 26.9);
  EXPECT_TRUE(weak.found.empty());
  EXPECT_TRUE(weak.d.failed_variants().empty());
}

TEST(MonitorLockedDetector, ForceOutsideTheActingPhasesDoesNotCount) {
  Planner s;
  for (const VariantId v : {kPushLeft, kPushRight}) {
    s.t.variant = v;
    for (int i = 0; i < 30; ++i) s.step(Phase::kApproach, 40.0);
    for (int i = 0; i < 30; ++i) s.step(Phase::kRetreat, 40.0);
  }
  EXPECT_TRUE(s.found.empty());
  EXPECT_TRUE(s.d.failed_variants().empty());
}

TEST(MonitorLockedDetector, TheSameVariantTwiceIsOneVariant) {
  Planner s;
  s.variant(kPushLeft, 31.0);
  s.variant(kPushRight, 5.0);
  s.variant(kPushLeft, 31.0);  // the planner's retry after a slip
  EXPECT_TRUE(s.found.empty());
}

TEST(MonitorLockedDetector, AWrongDirectionIsAMistakeUnlessEveryVariantFailed) {
  Planner four;
  four.variant(kPullUp, 31.0);
  four.d.mark_wrong_direction(kPullUp);
  four.variant(kPullDown, 31.0);
  EXPECT_TRUE(four.found.empty());  // only pull/down counts
  Planner two(2);
  two.variant(kPullUp, 31.0);
  two.d.mark_wrong_direction(kPullUp);
  two.variant(kPullDown, 31.0);
  ASSERT_EQ(two.found.size(), 1u);  // every variant of the pattern failed
}

TEST(MonitorLockedDetector, TheCurrentVariantIsEmptyOutsideATask) {
  Planner s;
  s.t.variant = kPushLeft;
  s.step(Phase::kOpen, 5.0);
  EXPECT_EQ(s.d.current_variant(), kPushLeft);
  s.step(Phase::kDone, 5.0);
  EXPECT_TRUE(s.d.current_variant().empty());
}

}  // namespace
}  // namespace ajar::monitor
