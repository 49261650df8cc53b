// McapWriter: writes an MCAP file (https://mcap.dev/spec) with chunks (zstd, lz4 or none), a CRC
// per chunk, message indexes after each chunk, and at close a summary (schemas, channels,
// statistics, chunk indexes), summary offsets and the footer, so readers seek by time without a
// scan.
//
// Crash safety: each chunk is written and flushed to the OS when it fills, so a recorder killed
// or interrupted before close() leaves a file that McapReader recovers up to the last complete
// chunk (everything but the open chunk survives).
//
// Not thread-safe: callers that write from several threads (the DDS recorder) hold a mutex.
#pragma once

#include <cstdint>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "ajar/trace/mcap_records.hpp"

namespace ajar::trace {

namespace detail {
class Compressor;
}

struct WriterOptions {
  Compression compression = Compression::kZstd;
  int compression_level = 1;           // zstd: 1 is the fastest level, a recorder must keep up
  uint64_t chunk_size = 4u << 20;      // [bytes] of uncompressed records before a chunk is closed
  std::string profile = "ros2";        // header profile; ajar traces follow the ros2 conventions
  std::string library = "ajar_mcap 0.1";
  bool flush_each_chunk = true;        // fflush after each chunk (crash safety)
  // CRC of the whole data section in DataEnd: a second pass over every byte, while each chunk has
  // its own CRC already; off by default (0 = "not available", as the specification allows).
  bool data_section_crc = false;
};

struct WriterStats {
  uint64_t messages = 0;
  uint64_t message_bytes = 0;      // payload bytes written
  uint64_t chunks = 0;
  uint64_t uncompressed_bytes = 0;  // chunk records before compression
  uint64_t compressed_bytes = 0;
  uint64_t file_bytes = 0;
};

class McapWriter {
 public:
  // Creates (truncates) `path`. Throws TraceError when it cannot be opened.
  McapWriter(const std::string& path, WriterOptions options = {});
  ~McapWriter();  // closes if still open; errors at that point are swallowed, call close()
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  // Registers a schema; returns its id (1, 2, ...). Same name and encoding twice = same id.
  uint16_t add_schema(const std::string& name, const std::string& encoding, const std::string& data);
  // Registers a channel; schema_id 0 = no schema. Returns its id (0, 1, ...).
  uint16_t add_channel(const std::string& topic, const std::string& message_encoding,
                       uint16_t schema_id, const std::map<std::string, std::string>& metadata);
  // Appends one message. Times are nanoseconds. Throws TraceError for an unknown channel.
  void write(uint16_t channel_id, uint32_t sequence, uint64_t log_time, uint64_t publish_time,
             const uint8_t* data, uint64_t size);
  // Closes the open chunk, writes DataEnd, the summary and the footer. Idempotent.
  void close();

  const WriterStats& stats() const { return stats_; }
  const std::string& path() const { return path_; }

 private:
  void put(const void* data, size_t n);        // to the file, counting offset and data CRC
  void flush_chunk();

  std::string path_;
  WriterOptions options_;
  std::FILE* file_ = nullptr;
  uint64_t offset_ = 0;
  uint32_t data_crc_ = 0;
  bool closed_ = false;

  std::vector<Schema> schemas_;
  std::vector<Channel> channels_;
  Statistics statistics_;
  std::vector<ChunkIndex> chunk_indexes_;

  std::unique_ptr<detail::Compressor> compressor_;
  std::vector<uint8_t> chunk_records_;
  std::vector<uint8_t> compressed_;
  std::vector<uint8_t> scratch_;
  std::map<uint16_t, std::vector<std::pair<uint64_t, uint64_t>>> chunk_message_index_;
  uint64_t chunk_start_time_ = 0;
  uint64_t chunk_end_time_ = 0;
  bool chunk_has_messages_ = false;
  WriterStats stats_;
};

}  // namespace ajar::trace
