// `source: SOURCE_REPLAY` through `ajar launch` (issue 15): tests/integration/data/replay_launch.pbtxt
// runs the tactile and F/T drivers on the shipped trace hw_emulators/traces/door.mcap. The
// launcher starts a replay emulator per driver (`ajar_play --component <driver>`, playing that
// driver's hw/* topics of the trace at the recorded rate); the test checks that the drivers'
// outputs reach the bus and come from the trace: their header stamps are the recorded run's sim
// times (the drivers stamp each output with its raw sample's stamp), not this machine's clock,
// and the values are finite. The one exception is the trace's first raw sample of each device, at
// sim time 0 exactly: a driver takes stamp 0 for a device without time stamps and stamps that
// output with its own clock (FtSensorNode::on_raw, TactileNode::on_raw). What the values must be, sample by sample, is
// trace_golden_driver_test's job (it replays in lockstep with the driver); this is the deployment
// path a user takes. Domain kReplayLaunch; waits on samples, never on time.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <mutex>

#include "../support/child_process.hpp"
#include "../support/domains.hpp"
#include "../support/participant.hpp"
#include "../support/process.hpp"
#include "ajar/TactileFeaturesPubSubTypes.h"
#include "ajar/TactileFramePubSubTypes.h"
#include "e2e_support.hpp"
#include "geometry_msgs/WrenchStampedPubSubTypes.h"

namespace {

using namespace std::chrono_literals;

// The door trace's sim time runs from the goal to the planner's exit: about 30 s (its README).
constexpr double kTraceSeconds = 60.0;
constexpr size_t kWrenches = 200;  // 0.2 s of the 1 kHz F/T stream
constexpr size_t kTactile = 10;

double seconds(const builtin_interfaces::msg::Time& t) { return t.sec() + t.nanosec() * 1e-9; }

struct Seen {
  size_t wrenches = 0, frames = 0, features = 0;  // stamped with the trace's sim time
  size_t wall_stamped = 0;  // outputs stamped outside the trace's sim time (at most one per topic)
  size_t non_finite = 0;
  double first_wrench_t = -1, last_wrench_t = -1;
};

TEST(ReplayLaunch, DriversOnAShippedTracePublishTheirOutputs) {
  ajar::test::domain::Claim claim(ajar::test::domain::kReplayLaunch);
  ASSERT_TRUE(claim.ok()) << claim.error();
  auto participant = ajar::test::test_participant(ajar::test::domain::kReplayLaunch, "replay_launch_test");
  ajar::test::Box box;
  Seen seen;
  auto stamp_ok = [](double t) { return t > 0 && t <= kTraceSeconds; };
  auto wrench = participant->make_reader<geometry_msgs::msg::WrenchStampedPubSubType>(
      "ft/wrench", "sensor_1khz_owned", [&](const geometry_msgs::msg::WrenchStamped& w) {
        const auto& f = w.wrench().force();
        const double t = seconds(w.header().stamp());
        box.update([&] {
          if (!std::isfinite(f.x()) || !std::isfinite(f.y()) || !std::isfinite(f.z())) ++seen.non_finite;
          if (!stamp_ok(t)) {
            ++seen.wall_stamped;
            return;
          }
          ++seen.wrenches;
          if (seen.first_wrench_t < 0) seen.first_wrench_t = t;
          seen.last_wrench_t = t;
        });
      });
  auto frame = participant->make_reader<ajar::msg::TactileFramePubSubType>(
      "tactile/frame", "sensor", [&](const ajar::msg::TactileFrame& m) {
        box.update([&] { ++(stamp_ok(seconds(m.header().stamp())) ? seen.frames : seen.wall_stamped); });
      });
  auto features = participant->make_reader<ajar::msg::TactileFeaturesPubSubType>(
      "tactile/features", "sensor", [&](const ajar::msg::TactileFeatures& m) {
        box.update([&] { ++(stamp_ok(seconds(m.header().stamp())) ? seen.features : seen.wall_stamped); });
      });

  ajar::test::ChildProcess launch({ajar::test::bin("ajar"), "launch",
                                   ajar::test::source_dir() + "/tests/integration/data/replay_launch.pbtxt"});
  ASSERT_TRUE(launch.started());
  const bool got = box.wait([&] { return seen.wrenches >= kWrenches && seen.frames >= kTactile && seen.features >= kTactile; },
                            120s);
  const Seen s = box.read([&] { return seen; });
  std::printf("REPLAY ft/wrench %zu (stamps %.3f-%.3f s) tactile/frame %zu tactile/features %zu off-trace stamps %zu\n",
              s.wrenches, s.first_wrench_t, s.last_wrench_t, s.frames, s.features, s.wall_stamped);
  EXPECT_TRUE(got) << "within 120 s: ft/wrench " << s.wrenches << " of " << kWrenches << ", tactile/frame " << s.frames
                   << " and tactile/features " << s.features << " of " << kTactile;
  EXPECT_LE(s.wall_stamped, 3u) << "outputs stamped outside the trace's sim time (beyond each topic's sample at 0 s): "
                                    "not made from the trace";
  EXPECT_EQ(s.non_finite, 0u);
  EXPECT_GT(s.last_wrench_t, s.first_wrench_t) << "the replay's time does not advance";
  EXPECT_EQ(launch.stop(), 0) << "ajar launch did not stop cleanly on SIGTERM";
}

}  // namespace
