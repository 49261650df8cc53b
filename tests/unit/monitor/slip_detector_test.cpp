// SlipDetector alone: finger totals and grasp state at 100 Hz.
#include <gtest/gtest.h>

#include "ajar/monitor/detectors/slip.hpp"

namespace ajar::monitor {
namespace {

struct Fingers {
  SlipDetector d{MonitorSettings{}};  // 0.5 N, 0.05 s
  TaskView t;
  int step_count = 0;  // time = step_count * 10 ms
  int raised = 0;
  std::optional<Finding> last;

  Fingers() {
    t.phase = Phase::kOpen;
    t.operation = Operation::kPull;
    t.grasped = true;
  }
  // `steps` steps of 10 ms with these finger totals [N].
  void run(int steps, std::optional<double> a, std::optional<double> b) {
    for (int i = 0; i < steps; ++i, ++step_count) {
      if (auto f = d.step(t, a, b, step_count * 0.01)) {
        ++raised;
        last = f;
      }
    }
  }
};

TEST(MonitorSlipDetector, RaisedOnceWhenBothFingersStayBelowTheThresholdForThePersistence) {
  Fingers s;
  s.run(10, 10.0, 10.0);
  s.run(5, 0.2, 0.3);  // 0.04 s low: shorter than slip_persistence
  EXPECT_EQ(s.raised, 0);
  s.run(2, 0.2, 0.3);  // 0.06 s low
  ASSERT_EQ(s.raised, 1);
  s.run(100, 0.2, 0.3);  // still low, still grasped: once
  EXPECT_EQ(s.raised, 1);
  EXPECT_EQ(s.last->kind, EventKind::kSlip);
  EXPECT_FALSE(s.last->final);  // a mistake: the planner retries
  EXPECT_EQ(s.last->source, "tactile/features");
  EXPECT_NE(s.last->evidence.find("finger A 0.2 N and finger B 0.3 N"), std::string::npos);
  EXPECT_NE(s.last->evidence.find("slip_force_threshold 0.5 N"), std::string::npos);
  EXPECT_NE(s.last->evidence.find("in pull"), std::string::npos);
}

TEST(MonitorSlipDetector, OneLoadedFingerIsNoSlip) {
  Fingers s;
  s.run(100, 10.0, 0.1);
  s.run(100, 0.1, 0.5);  // at the threshold is not below it
  EXPECT_EQ(s.raised, 0);
}

TEST(MonitorSlipDetector, NotRaisedWhenNotGraspedOrNotLoadingTheHandleOrWithoutSamples) {
  Fingers s;
  s.t.grasped = false;
  s.run(100, 0.0, 0.0);
  s.t.grasped = true;
  for (Phase p : {Phase::kApproach, Phase::kGrasp, Phase::kRetreat, Phase::kDone}) {
    s.t.phase = p;
    s.run(100, 0.0, 0.0);
  }
  s.t.phase = Phase::kOpen;
  s.run(100, std::nullopt, 0.0);
  EXPECT_EQ(s.raised, 0);
  for (Phase p : {Phase::kOperateHandle, Phase::kOpen, Phase::kCheck}) {
    Fingers acting;
    acting.t.phase = p;
    acting.run(10, 0.0, 0.0);
    EXPECT_EQ(acting.raised, 1) << static_cast<int>(p);
  }
}

TEST(MonitorSlipDetector, ALoadedSampleRestartsThePersistence) {
  Fingers s;
  for (int i = 0; i < 20; ++i) {
    s.run(4, 0.1, 0.1);  // 0.03 s low
    s.run(1, 0.1, 3.0);
  }
  EXPECT_EQ(s.raised, 0);
}

TEST(MonitorSlipDetector, ReleasingTheHandleRearmsIt) {
  Fingers s;
  s.run(10, 0.1, 0.1);
  ASSERT_EQ(s.raised, 1);
  s.t.grasped = false;  // the planner backs off ...
  s.run(10, 0.0, 0.0);
  s.t.grasped = true;   // ... grasps again, and the new grasp slips too
  s.run(10, 10.0, 10.0);
  EXPECT_EQ(s.raised, 1);
  s.run(10, 0.1, 0.1);
  EXPECT_EQ(s.raised, 2);
}

TEST(MonitorSlipDetector, ThresholdAndPersistenceFromTheSettings) {
  MonitorSettings cfg;
  cfg.slip_force_threshold = 2.0;
  cfg.slip_persistence = 0.2;
  Fingers s;
  s.d = SlipDetector(cfg);
  s.run(19, 1.5, 1.9);  // 0.18 s below 2 N
  EXPECT_EQ(s.raised, 0);
  s.run(3, 1.5, 1.9);
  EXPECT_EQ(s.raised, 1);
}

}  // namespace
}  // namespace ajar::monitor
