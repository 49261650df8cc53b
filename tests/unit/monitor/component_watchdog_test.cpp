// ComponentWatchdog alone: writers lost since the last step.
#include <gtest/gtest.h>

#include "ajar/monitor/detectors/component_watchdog.hpp"

namespace ajar::monitor {
namespace {

TEST(MonitorComponentWatchdog, RaisedOnceWithEveryWriterLostInThatStep) {
  ComponentWatchdog d;
  EXPECT_FALSE(d.step(true, {}));
  auto f = d.step(true, {"arm/equilibrium_point (planner)", "tactile/features (tactile) writer gone"});
  ASSERT_TRUE(f);
  EXPECT_EQ(f->kind, EventKind::kComponentLost);
  EXPECT_TRUE(f->final);
  EXPECT_EQ(f->source, "arm/equilibrium_point (planner), tactile/features (tactile) writer gone");
  EXPECT_EQ(f->evidence,
            "writer liveliness lost on arm/equilibrium_point (planner), tactile/features (tactile) writer gone");
  EXPECT_FALSE(d.step(true, {"ft/wrench_world (ft_sensor) writer gone"}));
}

TEST(MonitorComponentWatchdog, ALossOutsideATaskIsNotTheTasks) {
  ComponentWatchdog d;
  EXPECT_FALSE(d.step(false, {"arm/equilibrium_point (planner)"}));
  EXPECT_TRUE(d.step(true, {"arm/equilibrium_point (planner)"}));
}

}  // namespace
}  // namespace ajar::monitor
