// RDT bytes of the ATI Net F/T (ajar/ft_sensor/netft_rdt.hpp): request and record layouts against
// hand-written big-endian bytes, counts <-> units, lost-packet accounting, device addresses.
#include <gtest/gtest.h>

#include <limits>

#include "ajar/ft_sensor/netft_rdt.hpp"

namespace {

using namespace ajar::ft_sensor::netft;

TEST(NetFtRdt, StartRequestIsHeaderCommandCountBigEndian) {
  const auto b = encode_request(Command::kStartRealtime, 0);
  const std::array<std::uint8_t, 8> expected = {0x12, 0x34, 0x00, 0x02, 0x00, 0x00, 0x00, 0x00};
  EXPECT_EQ(b, expected);
  const auto stop = encode_request(Command::kStop, 0x01020304);
  const std::array<std::uint8_t, 8> expected_stop = {0x12, 0x34, 0x00, 0x00, 0x01, 0x02, 0x03, 0x04};
  EXPECT_EQ(stop, expected_stop);
  Request r;
  std::string error;
  ASSERT_TRUE(decode_request(stop.data(), stop.size(), r, error)) << error;
  EXPECT_EQ(r.command, 0u);
  EXPECT_EQ(r.sample_count, 0x01020304u);
}

TEST(NetFtRdt, RequestWithWrongHeaderOrLengthIsRefusedWithTheReason) {
  Request r;
  std::string error;
  const std::uint8_t wrong[8] = {0x34, 0x12, 0x00, 0x02, 0, 0, 0, 0};  // little-endian header
  EXPECT_FALSE(decode_request(wrong, 8, r, error));
  EXPECT_NE(error.find("0x3412"), std::string::npos) << error;
  EXPECT_FALSE(decode_request(wrong, 7, r, error));
  EXPECT_NE(error.find("7 bytes"), std::string::npos) << error;
}

TEST(NetFtRdt, RecordDecodesFromBigEndianBytesWithSignedCounts) {
  // rdt 1, ft 0x01000002, status 0, Fx = -1 000 000, Fy = 2, Fz = 0x7fffffff, Tx = INT32_MIN,
  // Ty = 256, Tz = -2.
  const std::uint8_t bytes[36] = {0, 0, 0, 1,  1, 0, 0, 2,  0, 0, 0, 0,
                                  0xff, 0xf0, 0xbd, 0xc0,  0, 0, 0, 2,  0x7f, 0xff, 0xff, 0xff,
                                  0x80, 0, 0, 0,  0, 0, 1, 0,  0xff, 0xff, 0xff, 0xfe};
  Record r;
  std::string error;
  ASSERT_TRUE(decode_record(bytes, 36, r, error)) << error;
  EXPECT_EQ(r.rdt_sequence, 1u);
  EXPECT_EQ(r.ft_sequence, 0x01000002u);
  EXPECT_EQ(r.status, 0u);
  const std::array<std::int32_t, 6> counts = {-1000000, 2, std::numeric_limits<std::int32_t>::max(),
                                              std::numeric_limits<std::int32_t>::min(), 256, -2};
  EXPECT_EQ(r.counts, counts);
  // And back to the same bytes.
  const auto again = encode_record(r);
  EXPECT_TRUE(std::equal(again.begin(), again.end(), bytes));
  EXPECT_FALSE(decode_record(bytes, 35, r, error));
  EXPECT_NE(error.find("35 bytes"), std::string::npos) << error;
  EXPECT_FALSE(decode_record(bytes, 0, r, error));
}

TEST(NetFtRdt, CountsBecomeNewtonsAndNewtonMetresWithTheCalibration) {
  Record r;
  r.counts = {12346, -3250, 40000, 1000, -500, 2250};
  const Calibration c{1000.0, 2000.0};  // counts per N, counts per N m
  const auto w = wrench_of(r, c);
  EXPECT_DOUBLE_EQ(w[0], 12.346);
  EXPECT_DOUBLE_EQ(w[1], -3.25);
  EXPECT_DOUBLE_EQ(w[2], 40.0);
  EXPECT_DOUBLE_EQ(w[3], 0.5);
  EXPECT_DOUBLE_EQ(w[4], -0.25);
  EXPECT_DOUBLE_EQ(w[5], 1.125);
  // The emulator's direction rounds to whole counts and holds at the int32 limits.
  const auto counts = counts_of({12.3456, -3.25, 40.0, 0.5, -0.25, 1.125}, c);
  EXPECT_EQ(counts, r.counts);
  const auto held = counts_of({1e9, -1e9, std::numeric_limits<double>::quiet_NaN(), 0, 0, 0}, Calibration{});
  EXPECT_EQ(held[0], std::numeric_limits<std::int32_t>::max());
  EXPECT_EQ(held[1], std::numeric_limits<std::int32_t>::min());
  EXPECT_EQ(held[2], 0);
}

TEST(NetFtRdt, SequenceGapsAreCountedAsLostPackets) {
  SequenceTracker t;
  EXPECT_EQ(t.observe(7), SequenceTracker::Verdict::kFirst);
  EXPECT_EQ(t.observe(8), SequenceTracker::Verdict::kInOrder);
  EXPECT_EQ(t.observe(11), SequenceTracker::Verdict::kGap);  // 9 and 10 lost
  EXPECT_EQ(t.last_gap(), 2u);
  EXPECT_EQ(t.observe(12), SequenceTracker::Verdict::kInOrder);
  EXPECT_EQ(t.last_gap(), 0u);
  EXPECT_EQ(t.observe(12), SequenceTracker::Verdict::kOutOfOrder);  // duplicate
  EXPECT_EQ(t.observe(10), SequenceTracker::Verdict::kOutOfOrder);  // late: already counted lost
  EXPECT_EQ(t.received(), 4u);
  EXPECT_EQ(t.lost(), 2u);
  EXPECT_EQ(t.out_of_order(), 2u);
}

TEST(NetFtRdt, SequenceWrapIsNoGapAndACounterStartedAgainIsANewRun) {
  SequenceTracker t;
  t.observe(0xfffffffeu);
  EXPECT_EQ(t.observe(0xffffffffu), SequenceTracker::Verdict::kInOrder);
  EXPECT_EQ(t.observe(0u), SequenceTracker::Verdict::kInOrder);
  EXPECT_EQ(t.observe(2u), SequenceTracker::Verdict::kGap);
  EXPECT_EQ(t.lost(), 1u);
}

TEST(NetFtRdt, RebootedBoxCountingFromOneAgainIsTakenAsANewRunNotLosses) {
  SequenceTracker t;
  for (std::uint32_t s = 5000; s <= 5010; ++s) t.observe(s);
  std::vector<SequenceTracker::Verdict> v;
  for (std::uint32_t s = 1; s <= SequenceTracker::kRestartAfterBehind + 2; ++s) v.push_back(t.observe(s));
  for (std::uint32_t i = 0; i + 1 < SequenceTracker::kRestartAfterBehind; ++i) EXPECT_EQ(v[i], SequenceTracker::Verdict::kOutOfOrder) << i;
  EXPECT_EQ(v[SequenceTracker::kRestartAfterBehind - 1], SequenceTracker::Verdict::kFirst);
  EXPECT_EQ(v[SequenceTracker::kRestartAfterBehind], SequenceTracker::Verdict::kInOrder);
  EXPECT_EQ(t.lost(), 0u);
  EXPECT_EQ(t.restarts(), 1u);
  // A jump far ahead (more than kMaxGap) is a new run too, not a million losses.
  EXPECT_EQ(t.observe(10 + SequenceTracker::kMaxGap * 2), SequenceTracker::Verdict::kFirst);
  EXPECT_EQ(t.lost(), 0u);
  // restart(): after the host re-requested the stream, the next packet starts a run.
  t.restart();
  EXPECT_EQ(t.observe(1), SequenceTracker::Verdict::kFirst);
  EXPECT_EQ(t.observe(2), SequenceTracker::Verdict::kInOrder);
}

TEST(NetFtRdt, AddressesNameHostAndPortOrSayWhatIsExpected) {
  Address a;
  std::string error;
  ASSERT_TRUE(parse_address("netft://192.168.1.1", a, error)) << error;
  EXPECT_EQ(a.host, "192.168.1.1");
  EXPECT_EQ(a.port, 49152);
  ASSERT_TRUE(parse_address("netft://127.0.0.1:49311", a, error)) << error;
  EXPECT_EQ(a.port, 49311);
  ASSERT_TRUE(parse_address("netft://ft-box.lab", a, error)) << error;
  EXPECT_EQ(a.host, "ft-box.lab");
  for (const char* bad : {"192.168.1.1", "netft://", "netft://:49152", "netft://host:0", "netft://host:70000",
                          "netft://host:12ab", "netft://host:"}) {
    EXPECT_FALSE(parse_address(bad, a, error)) << bad;
    EXPECT_NE(error.find("expected netft://HOST[:PORT]"), std::string::npos) << bad << ": " << error;
  }
}

}  // namespace
