// Truncated, corrupted and hostile files: recovery up to the last complete chunk, and errors that
// name the byte offset instead of crashing.
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "ajar/trace/mcap_reader.hpp"
#include "ajar/trace/mcap_writer.hpp"
#include "test_util.hpp"

namespace ajar::trace {
namespace {

const ReaderOptions kStrict{true, uint64_t{1} << 30, RecoverMode::kNever};

// A small trace: 400 messages of 100 bytes on two channels, chunks of ~4 KiB.
std::vector<uint8_t> small_trace(const std::string& path, Compression c, size_t* chunks = nullptr) {
  WriterOptions opts;
  opts.compression = c;
  opts.chunk_size = 4096;
  {
    McapWriter w(path, opts);
    uint16_t s = w.add_schema("t::msg::X", "omgidl", "module t { module msg { struct X { uint8 a[100]; }; }; };");
    w.add_channel("a", "cdr", s, {});
    w.add_channel("b", "cdr", s, {});
    std::vector<uint8_t> payload(100);
    for (uint32_t i = 0; i < 400; ++i) {
      for (size_t k = 0; k < payload.size(); ++k) payload[k] = static_cast<uint8_t>(i + k);
      w.write(i % 2, i, 1000 + i, 1000 + i, payload.data(), payload.size());
    }
    w.close();
    if (chunks) *chunks = w.stats().chunks;
  }
  return test::read_bytes(path);
}

size_t count_messages(const McapReader& r) {
  size_t n = 0;
  MessageView v;
  auto cur = r.messages();
  uint32_t expect = 0;
  while (cur.next(v)) {
    EXPECT_EQ(v.sequence, expect++);  // a recovered trace is a prefix of what was written
    ++n;
  }
  return n;
}

uint64_t u64_at(const std::vector<uint8_t>& b, size_t at) {
  uint64_t v;
  std::memcpy(&v, b.data() + at, 8);
  return v;
}
void put_u64(std::vector<uint8_t>& b, size_t at, uint64_t v) { std::memcpy(b.data() + at, &v, 8); }

TEST(McapRecovery, WriterKilledBeforeCloseLeavesEveryFlushedChunkReadable) {
  test::TempPath path("killed.mcap");
  test::TempPath copy("killed_copy.mcap");
  WriterOptions opts;
  opts.chunk_size = 4096;
  McapWriter w(path.str(), opts);
  uint16_t s = w.add_schema("t::msg::X", "omgidl", "struct X { uint8 a[100]; };");
  w.add_channel("a", "cdr", s, {});
  std::vector<uint8_t> payload(100, 7);
  for (uint32_t i = 0; i < 1000; ++i) w.write(0, i, 1000 + i, 1000 + i, payload.data(), payload.size());
  // The process "dies" here: what is on disk is the flushed chunks, nothing after them.
  test::write_bytes(copy.str(), test::read_bytes(path.str()));
  const uint64_t flushed = w.stats().messages - 0;  // upper bound; the open chunk is lost
  const uint64_t chunks = w.stats().chunks;
  ASSERT_GT(chunks, 3u);

  EXPECT_THROW(McapReader(copy.str(), kStrict), TraceError);
  McapReader r(copy.str());
  EXPECT_TRUE(r.summary().recovered);
  EXPECT_NE(r.summary().recovery_note.find("no footer"), std::string::npos) << r.summary().recovery_note;
  EXPECT_EQ(r.summary().chunks.size(), chunks);
  size_t n = count_messages(r);
  EXPECT_GT(n, 0u);
  EXPECT_LT(n, flushed);
  EXPECT_EQ(n, r.summary().statistics.message_count);
  CheckReport report = r.check();
  EXPECT_TRUE(report.ok);
  EXPECT_FALSE(report.notes.empty());
}

TEST(McapRecovery, EveryTruncationRecoversAPrefixOrFailsCleanly) {
  test::TempPath path("full.mcap");
  test::TempPath cut("cut.mcap");
  size_t chunks = 0;
  auto bytes = small_trace(path.str(), Compression::kZstd, &chunks);
  size_t last = 0;
  for (size_t len = 0; len < bytes.size(); len += (len < 300 ? 1 : 97)) {
    test::write_bytes(cut.str(), std::vector<uint8_t>(bytes.begin(), bytes.begin() + len));
    try {
      McapReader r(cut.str());
      size_t n = count_messages(r);
      EXPECT_GE(n, last) << "cut at " << len;  // more bytes never recover fewer messages
      last = n;
    } catch (const TraceError& e) {
      EXPECT_LT(len, 8u + 9u + 25u) << "cut at " << len << ": " << e.what();  // only without a whole header
      EXPECT_NE(std::string(e.what()).find("at byte"), std::string::npos);
    }
  }
  EXPECT_GT(last, 350u);
}

TEST(McapHostile, BadMagicNamesOffsetZero) {
  test::TempPath path("magic.mcap");
  auto bytes = small_trace(path.str(), Compression::kNone);
  bytes[1] = 'X';
  test::write_bytes(path.str(), bytes);
  try {
    McapReader r(path.str());
    FAIL() << "bad magic accepted";
  } catch (const TraceError& e) {
    EXPECT_EQ(e.offset(), 0u);
    EXPECT_NE(std::string(e.what()).find("bad magic"), std::string::npos) << e.what();
  }
  test::write_bytes(path.str(), {});
  EXPECT_THROW(McapReader(path.str()), TraceError);
}

TEST(McapHostile, CrcMismatchInAChunkIsReportedAtThatChunk) {
  test::TempPath path("crc.mcap");
  auto bytes = small_trace(path.str(), Compression::kNone);
  McapReader good(path.str());
  const ChunkInfo chunk = good.summary().chunks.at(2);
  bytes[chunk.index.chunk_start_offset + chunk.index.chunk_length - 5] ^= 0x55;  // inside a payload
  test::write_bytes(path.str(), bytes);
  McapReader r(path.str(), kStrict);  // the summary is intact
  try {
    count_messages(r);
    FAIL() << "corrupt chunk read without error";
  } catch (const TraceError& e) {
    EXPECT_EQ(e.offset(), chunk.index.chunk_start_offset) << e.what();
    EXPECT_NE(std::string(e.what()).find("CRC mismatch"), std::string::npos) << e.what();
  }
  CheckReport report = r.check();
  EXPECT_FALSE(report.ok);
  ASSERT_FALSE(report.problems.empty());
  EXPECT_NE(report.problems.front().find(std::to_string(chunk.index.chunk_start_offset)), std::string::npos);
}

TEST(McapHostile, HugeDeclaredChunkSizeIsRefusedWithoutAllocating) {
  test::TempPath path("huge.mcap");
  auto bytes = small_trace(path.str(), Compression::kZstd);
  McapReader good(path.str());
  const uint64_t at = good.summary().chunks.at(0).index.chunk_start_offset;
  put_u64(bytes, at + 9 + 16, uint64_t{1} << 50);  // uncompressed_size
  test::write_bytes(path.str(), bytes);
  McapReader r(path.str());
  try {
    count_messages(r);
    FAIL() << "1 PiB chunk accepted";
  } catch (const TraceError& e) {
    EXPECT_EQ(e.offset(), at);
    EXPECT_NE(std::string(e.what()).find("limit"), std::string::npos) << e.what();
  }
}

TEST(McapHostile, LengthPastTheEndIsTruncationNotAReadPastTheBuffer) {
  test::TempPath path("length.mcap");
  auto bytes = small_trace(path.str(), Compression::kLz4);
  McapReader good(path.str());
  const uint64_t at = good.summary().chunks.at(1).index.chunk_start_offset;
  ASSERT_EQ(bytes[at], 0x06);
  put_u64(bytes, at + 1, u64_at(bytes, at + 1) + (uint64_t{1} << 40));
  test::write_bytes(path.str(), bytes);
  McapReader r(path.str());  // indexed: the chunk index length no longer matches
  EXPECT_THROW(count_messages(r), TraceError);
  // Without the footer the scan stops at that chunk and keeps the first one.
  bytes.resize(bytes.size() - 8);
  test::write_bytes(path.str(), bytes);
  McapReader rec(path.str());
  EXPECT_TRUE(rec.summary().recovered);
  EXPECT_EQ(rec.summary().chunks.size(), 1u);
  EXPECT_NE(rec.summary().recovery_note.find("at byte " + std::to_string(at)), std::string::npos)
      << rec.summary().recovery_note;
}

TEST(McapHostile, UnknownOpcodeInTheDataSectionNamesItsOffset) {
  test::TempPath path("opcode.mcap");
  auto bytes = small_trace(path.str(), Compression::kNone);
  McapReader good(path.str());
  const uint64_t at = good.summary().chunks.at(1).index.chunk_start_offset;
  bytes[at] = 0x42;
  bytes.resize(bytes.size() - 8);  // no footer: the data section is scanned
  test::write_bytes(path.str(), bytes);
  try {
    McapReader strict(path.str(), kStrict);
    FAIL();
  } catch (const TraceError& e) {
    EXPECT_NE(std::string(e.what()).find("no footer"), std::string::npos) << e.what();
  }
  McapReader r(path.str());
  EXPECT_NE(r.summary().recovery_note.find("unknown record opcode 0x42"), std::string::npos)
      << r.summary().recovery_note;
  EXPECT_NE(r.summary().recovery_note.find("at byte " + std::to_string(at)), std::string::npos);
  EXPECT_EQ(r.summary().chunks.size(), 1u);
}

TEST(McapHostile, CorruptSummaryFallsBackToTheScan) {
  test::TempPath path("summary.mcap");
  auto bytes = small_trace(path.str(), Compression::kZstd);
  const uint64_t footer_at = bytes.size() - 8 - 29;
  const uint64_t summary_start = u64_at(bytes, footer_at + 9);
  bytes[summary_start + 12] ^= 0xFF;
  test::write_bytes(path.str(), bytes);
  try {
    McapReader strict(path.str(), kStrict);
    FAIL();
  } catch (const TraceError& e) {
    EXPECT_EQ(e.offset(), summary_start);
    EXPECT_NE(std::string(e.what()).find("summary CRC mismatch"), std::string::npos) << e.what();
  }
  McapReader r(path.str());
  EXPECT_TRUE(r.summary().recovered);
  EXPECT_EQ(count_messages(r), 400u);  // the data section itself is intact
}

}  // namespace
}  // namespace ajar::trace
