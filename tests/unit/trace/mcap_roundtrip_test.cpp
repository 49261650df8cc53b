// Writer -> reader round trips: every compression, chunking, indexes, ordering, filters, seeks.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>
#include <vector>

#include "ajar/trace/mcap_reader.hpp"
#include "ajar/trace/mcap_writer.hpp"
#include "test_util.hpp"

namespace ajar::trace {
namespace {

struct Sample {
  uint16_t channel;
  uint32_t sequence;
  uint64_t log_time;
  uint64_t publish_time;
  std::vector<uint8_t> data;
};

std::vector<Sample> make_samples(size_t n, size_t big_every, uint32_t seed) {
  std::mt19937 rng(seed);
  std::vector<Sample> out;
  for (size_t i = 0; i < n; ++i) {
    Sample s;
    s.channel = static_cast<uint16_t>(i % 3);
    s.sequence = static_cast<uint32_t>(i);
    s.log_time = 1'000'000'000ull + i * 1'000'000ull;  // 1 kHz
    s.publish_time = s.log_time - 50'000;
    size_t size = (big_every && i % big_every == 0) ? 300'000 : 40 + (i % 17);
    s.data.resize(size);
    for (auto& b : s.data) b = static_cast<uint8_t>(rng() % 8);  // compressible
    out.push_back(std::move(s));
  }
  return out;
}

void write_trace(const std::string& path, const std::vector<Sample>& samples, WriterOptions opts) {
  McapWriter w(path, opts);
  uint16_t schema = w.add_schema("test::msg::Blob", "omgidl", "module test { module msg { struct Blob { sequence<uint8> b; }; }; };");
  for (int c = 0; c < 3; ++c) {
    w.add_channel("topic/" + std::to_string(c), "cdr", c == 2 ? 0 : schema,
                  {{"offered_qos_profiles", "- history: 1\n"}, {"dds_type", "test::msg::dds_::Blob_"}});
  }
  for (const Sample& s : samples) {
    w.write(s.channel, s.sequence, s.log_time, s.publish_time, s.data.data(), s.data.size());
  }
  w.close();
}

std::vector<Sample> read_all(const McapReader& r, const MessageFilter& f = {}) {
  std::vector<Sample> out;
  MessageCursor cur = r.messages(f);
  MessageView v;
  while (cur.next(v)) {
    out.push_back(Sample{v.channel->id, v.sequence, v.log_time, v.publish_time,
                         std::vector<uint8_t>(v.data, v.data + v.size)});
  }
  return out;
}

class RoundTrip : public ::testing::TestWithParam<Compression> {};

TEST_P(RoundTrip, EveryMessageComesBackInOrderWithSummaryAndIndexes) {
  test::TempPath path("roundtrip.mcap");
  auto samples = make_samples(3000, 500, 1);
  WriterOptions opts;
  opts.compression = GetParam();
  opts.chunk_size = 64 * 1024;
  write_trace(path.str(), samples, opts);

  McapReader r(path.str(), ReaderOptions{true, uint64_t{1} << 30, RecoverMode::kNever});
  const TraceSummary& s = r.summary();
  EXPECT_TRUE(s.indexed);
  EXPECT_FALSE(s.recovered);
  EXPECT_EQ(s.header.profile, "ros2");
  ASSERT_EQ(s.channels.size(), 3u);
  ASSERT_EQ(s.schemas.size(), 1u);
  EXPECT_EQ(s.channels.at(2).schema_id, 0);
  EXPECT_EQ(s.channels.at(1).metadata.at("dds_type"), "test::msg::dds_::Blob_");
  EXPECT_EQ(s.schemas.at(1).encoding, "omgidl");
  EXPECT_TRUE(s.has_statistics);
  EXPECT_EQ(s.statistics.message_count, samples.size());
  EXPECT_EQ(s.statistics.channel_message_counts.at(0), 1000u);
  EXPECT_EQ(s.statistics.message_start_time, samples.front().log_time);
  EXPECT_EQ(s.statistics.message_end_time, samples.back().log_time);
  EXPECT_GT(s.chunks.size(), 5u);
  if (GetParam() != Compression::kNone) {
    bool any_compressed = std::any_of(s.chunks.begin(), s.chunks.end(), [](const ChunkInfo& c) {
      return !c.index.compression.empty() && c.index.compressed_size < c.index.uncompressed_size;
    });
    EXPECT_TRUE(any_compressed);
  }

  auto got = read_all(r);
  ASSERT_EQ(got.size(), samples.size());
  for (size_t i = 0; i < got.size(); ++i) {
    ASSERT_EQ(got[i].sequence, samples[i].sequence) << i;
    ASSERT_EQ(got[i].channel, samples[i].channel) << i;
    ASSERT_EQ(got[i].log_time, samples[i].log_time) << i;
    ASSERT_EQ(got[i].publish_time, samples[i].publish_time) << i;
    ASSERT_EQ(got[i].data, samples[i].data) << i;
  }
  CheckReport report = r.check();
  EXPECT_TRUE(report.ok) << (report.problems.empty() ? "" : report.problems.front());
  EXPECT_EQ(report.messages, samples.size());

  // The prefetching cursor (replay) gives the same messages, also from a start time on.
  MessageFilter pf;
  pf.prefetch = true;
  auto prefetched = read_all(r, pf);
  ASSERT_EQ(prefetched.size(), samples.size());
  for (size_t i = 0; i < prefetched.size(); ++i) {
    ASSERT_EQ(prefetched[i].sequence, samples[i].sequence) << i;
    ASSERT_EQ(prefetched[i].data, samples[i].data) << i;
  }
  pf.start_time = samples[1234].log_time;
  auto tail = read_all(r, pf);
  ASSERT_EQ(tail.size(), samples.size() - 1234);
  EXPECT_EQ(tail.front().sequence, 1234u);
}

TEST(McapReader, PrefetchingCursorReportsACorruptChunk) {
  test::TempPath path("prefetch_corrupt.mcap");
  auto samples = make_samples(3000, 0, 2);
  WriterOptions opts;
  opts.compression = Compression::kZstd;
  opts.chunk_size = 16 * 1024;
  write_trace(path.str(), samples, opts);
  McapReader good(path.str());
  ASSERT_GT(good.summary().chunks.size(), 4u);
  // Flip a byte inside the third chunk's compressed data: the worker's error reaches next().
  const ChunkIndex& third = good.summary().chunks[2].index;
  std::vector<uint8_t> bytes = test::read_bytes(path.str());
  bytes[third.chunk_start_offset + third.chunk_length - 10] ^= 0xFF;
  test::TempPath bad_path("prefetch_corrupt_bad.mcap");
  test::write_bytes(bad_path.str(), bytes);
  McapReader bad(bad_path.str());
  MessageFilter pf;
  pf.prefetch = true;
  EXPECT_THROW(read_all(bad, pf), TraceError);
}

INSTANTIATE_TEST_SUITE_P(Compressions, RoundTrip,
                         ::testing::Values(Compression::kNone, Compression::kZstd, Compression::kLz4),
                         [](const auto& info) {
                           return std::string(info.param == Compression::kNone ? "none" : compression_name(info.param));
                         });

TEST(McapReader, MergesOutOfOrderTimesAcrossChunksByLogTime) {
  test::TempPath path("unordered.mcap");
  auto samples = make_samples(2000, 0, 2);
  // Two receive threads: log times jitter back and forth by up to 3 ms across chunk borders.
  std::mt19937 rng(3);
  for (auto& s : samples) s.log_time += rng() % 3'000'000;
  WriterOptions opts;
  opts.chunk_size = 4096;
  write_trace(path.str(), samples, opts);
  McapReader r(path.str());
  auto got = read_all(r);
  ASSERT_EQ(got.size(), samples.size());
  EXPECT_TRUE(std::is_sorted(got.begin(), got.end(), [](const Sample& a, const Sample& b) { return a.log_time < b.log_time; }));
  std::stable_sort(samples.begin(), samples.end(), [](const Sample& a, const Sample& b) { return a.log_time < b.log_time; });
  for (size_t i = 0; i < got.size(); ++i) ASSERT_EQ(got[i].log_time, samples[i].log_time);
}

TEST(McapReader, FiltersTopicsExcludesAndSeeksByTime) {
  test::TempPath path("filter.mcap");
  auto samples = make_samples(3000, 0, 4);
  WriterOptions opts;
  opts.chunk_size = 8192;
  write_trace(path.str(), samples, opts);
  McapReader r(path.str());

  MessageFilter only1;
  only1.topics = {"topic/1"};
  auto got = read_all(r, only1);
  ASSERT_EQ(got.size(), 1000u);
  for (const auto& s : got) EXPECT_EQ(s.channel, 1);

  MessageFilter no0;
  no0.exclude = {"topic/0"};
  EXPECT_EQ(read_all(r, no0).size(), 2000u);

  MessageFilter later;
  later.start_time = samples[2500].log_time;
  later.end_time = samples[2700].log_time;
  got = read_all(r, later);
  ASSERT_EQ(got.size(), 201u);
  EXPECT_EQ(got.front().sequence, 2500u);
  EXPECT_EQ(got.back().sequence, 2700u);
}

TEST(McapWriter, EmptyTraceIsValid) {
  test::TempPath path("empty.mcap");
  { McapWriter w(path.str()); w.close(); }
  McapReader r(path.str(), ReaderOptions{true, uint64_t{1} << 30, RecoverMode::kNever});
  EXPECT_EQ(r.summary().statistics.message_count, 0u);
  MessageView v;
  auto cur = r.messages();
  EXPECT_FALSE(cur.next(v));
  EXPECT_TRUE(r.check().ok);
}

TEST(McapWriter, RejectsUnknownChannelAndSchema) {
  test::TempPath path("bad_use.mcap");
  McapWriter w(path.str());
  uint8_t b = 0;
  EXPECT_THROW(w.write(3, 0, 0, 0, &b, 1), TraceError);
  EXPECT_THROW(w.add_channel("x", "cdr", 9, {}), TraceError);
}

}  // namespace
}  // namespace ajar::trace
