// The F/T driver's Net F/T backend (make_wrench_device with "netft://...") against the emulated
// box (hw_emulators/netft, NetFtBox) on loopback, in one thread: the box takes the driver's
// request with serve(), each sample() is one UDP record the driver reads. Values through the
// calibration, dropped packets counted, a faulty status word refused, a silent box noticed and
// a rebooted one streaming again after restart(). No DDS.
#include <gtest/gtest.h>

#include "ajar/ft_sensor/device.hpp"
#include "ajar/netft/box.hpp"

namespace {

using namespace std::chrono_literals;
using ajar::ft_sensor::WrenchDevice;
using ajar::ft_sensor::WrenchReading;
using Read = WrenchDevice::Read;

struct Rig {
  explicit Rig(ajar::netft::BoxFaults faults = {})
      : box("127.0.0.1", 0, ajar::ft_sensor::netft::Calibration{1000.0, 2000.0}, faults) {
    std::string error;
    opened = box.open(error);
    EXPECT_TRUE(opened) << error;
    ajar::config::FtSensorParameters p;
    p.set_hardware_device("netft://127.0.0.1:" + std::to_string(box.port()));
    p.set_counts_per_force(1000.0);
    p.set_counts_per_torque(2000.0);
    device = ajar::ft_sensor::make_wrench_device(p);
    EXPECT_TRUE(device->open(error)) << error;
    EXPECT_TRUE(box.serve(5s, error)) << error;  // the start request
    EXPECT_TRUE(box.counters().streaming);
  }
  ajar::netft::NetFtBox box;
  std::unique_ptr<WrenchDevice> device;
  bool opened = false;
};

TEST(NetFtLoopback, RecordsArriveInNewtonsAndNewtonMetresThroughTheCalibration) {
  Rig rig;
  ASSERT_TRUE(rig.opened);
  rig.box.sample({12.3456, -3.25, 40.0, 0.5, -0.25, 1.125}, 77);
  WrenchReading r;
  std::string error;
  ASSERT_EQ(rig.device->read(r, 5s, error), Read::kSample) << error;
  // 12.3456 N is 12345.6 counts at 1000 counts/N: the box reports whole counts.
  EXPECT_DOUBLE_EQ(r.wrench_S[0], 12.346);
  EXPECT_DOUBLE_EQ(r.wrench_S[1], -3.25);
  EXPECT_DOUBLE_EQ(r.wrench_S[2], 40.0);
  EXPECT_DOUBLE_EQ(r.wrench_S[3], 0.5);
  EXPECT_DOUBLE_EQ(r.wrench_S[4], -0.25);
  EXPECT_DOUBLE_EQ(r.wrench_S[5], 1.125);
  EXPECT_EQ(r.sequence_number, 77u);
  EXPECT_EQ(r.lost_before, 0u);
  // The stop request on close reaches the box.
  rig.device->close();
  ASSERT_TRUE(rig.box.serve(5s, error)) << error;
  EXPECT_FALSE(rig.box.counters().streaming);
}

TEST(NetFtLoopback, EveryFifthPacketDroppedIsCountedAsLost) {
  ajar::netft::BoxFaults faults;
  faults.drop_every = 5;
  Rig rig(faults);
  ASSERT_TRUE(rig.opened);
  std::string error;
  int readings = 0;
  std::uint32_t lost_seen = 0;
  for (std::uint32_t i = 1; i <= 21; ++i) {
    rig.box.sample({double(i), 0, 0, 0, 0, 0}, i);
    if (i % 5 == 0) continue;  // dropped: nothing to read
    WrenchReading r;
    ASSERT_EQ(rig.device->read(r, 5s, error), Read::kSample) << i << ": " << error;
    EXPECT_DOUBLE_EQ(r.wrench_S[0], double(i));
    EXPECT_EQ(r.lost_before, i % 5 == 1 && i > 1 ? 1u : 0u) << i;
    lost_seen += r.lost_before;
    ++readings;
  }
  EXPECT_EQ(readings, 17);
  EXPECT_EQ(lost_seen, 4u);
  EXPECT_EQ(rig.device->counters().lost, 4u);
  EXPECT_EQ(rig.box.counters().dropped, 4u);
  EXPECT_EQ(rig.device->counters().readings, 17u);
}

TEST(NetFtLoopback, ANonzeroStatusWordIsReportedAndItsSampleNotUsed) {
  ajar::netft::BoxFaults faults;
  faults.status_every = 2;
  faults.status_word = 0x80001000u;
  Rig rig(faults);
  ASSERT_TRUE(rig.opened);
  std::string error;
  WrenchReading r;
  rig.box.sample({1, 0, 0, 0, 0, 0}, 1);
  rig.box.sample({2, 0, 0, 0, 0, 0}, 2);
  rig.box.sample({3, 0, 0, 0, 0, 0}, 3);
  ASSERT_EQ(rig.device->read(r, 5s, error), Read::kSample) << error;
  EXPECT_DOUBLE_EQ(r.wrench_S[0], 1.0);
  ASSERT_EQ(rig.device->read(r, 5s, error), Read::kFailed);
  EXPECT_NE(error.find("0x80001000"), std::string::npos) << error;
  ASSERT_EQ(rig.device->read(r, 5s, error), Read::kSample) << error;
  EXPECT_DOUBLE_EQ(r.wrench_S[0], 3.0);
  EXPECT_EQ(r.lost_before, 0u);  // the faulty record arrived: not a lost packet
  EXPECT_EQ(rig.device->counters().bad_status, 1u);
  EXPECT_EQ(rig.device->counters().last_bad_status, 0x80001000u);
}

TEST(NetFtLoopback, ASilentBoxTimesOutAndARebootedOneStreamsAgainAfterRestart) {
  ajar::netft::BoxFaults faults;
  faults.silent_after = 3;
  faults.silent_for = 1ms;  // over before the driver's 50 ms timeout below has run out
  Rig rig(faults);
  ASSERT_TRUE(rig.opened);
  std::string error;
  WrenchReading r;
  for (int i = 1; i <= 4; ++i) rig.box.sample({double(i), 0, 0, 0, 0, 0}, i);  // the 4th: silent
  for (int i = 1; i <= 3; ++i) ASSERT_EQ(rig.device->read(r, 5s, error), Read::kSample) << error;
  EXPECT_EQ(rig.device->read(r, 50ms, error), Read::kTimeout);
  // Back from its silence the box is idle (a rebooted box forgets the stream) until asked again.
  rig.box.sample({5, 0, 0, 0, 0, 0}, 5);
  EXPECT_FALSE(rig.box.counters().streaming);
  ASSERT_TRUE(rig.device->restart(error)) << error;
  ASSERT_TRUE(rig.box.serve(5s, error)) << error;
  ASSERT_TRUE(rig.box.counters().streaming);
  rig.box.sample({6, 0, 0, 0, 0, 0}, 6);
  ASSERT_EQ(rig.device->read(r, 5s, error), Read::kSample) << error;
  EXPECT_DOUBLE_EQ(r.wrench_S[0], 6.0);
  EXPECT_EQ(r.lost_before, 0u);  // a new stream from rdt_sequence 1: no false gap
  EXPECT_EQ(rig.device->counters().lost, 0u);
  EXPECT_EQ(rig.device->counters().restarts, 1u);
}

TEST(NetFtLoopback, BadDeviceParametersFailOpenWithWhatToDo) {
  ajar::config::FtSensorParameters p;
  p.set_hardware_device("netft://127.0.0.1:49152");
  p.set_counts_per_force(-5);
  std::string error;
  EXPECT_FALSE(ajar::ft_sensor::make_wrench_device(p)->open(error));
  EXPECT_NE(error.find("counts_per_force"), std::string::npos) << error;
  p.set_counts_per_force(0);
  p.set_hardware_device("netft://127.0.0.1:99999");
  EXPECT_FALSE(ajar::ft_sensor::make_wrench_device(p)->open(error));
  EXPECT_NE(error.find("expected netft://HOST[:PORT]"), std::string::npos) << error;
  p.set_hardware_device("can0");
  EXPECT_FALSE(ajar::ft_sensor::make_wrench_device(p)->open(error));
  EXPECT_NE(error.find("netft://HOST[:PORT]"), std::string::npos) << error;
}

}  // namespace
