// MCAP records (format version 0, https://mcap.dev/spec), as plain structs.
// Integers are little-endian on disk; timestamps are uint64 nanoseconds. In ajar traces log_time
// is the receive time and publish_time the DDS source timestamp, both on the recorder's clock
// (wall time since the Unix epoch, or sim time when the bus runs on a sim clock).
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace ajar::trace {

// 0x89 'M' 'C' 'A' 'P' '0' '\r' '\n'
inline constexpr uint8_t kMagic[8] = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};

enum class Opcode : uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kAttachment = 0x09,
  kAttachmentIndex = 0x0A,
  kStatistics = 0x0B,
  kMetadata = 0x0C,
  kMetadataIndex = 0x0D,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};
const char* opcode_name(uint8_t opcode);

// Chunk compression. The names are the MCAP strings: "" (none), "zstd", "lz4" (LZ4 frame format).
enum class Compression { kNone, kZstd, kLz4 };
const char* compression_name(Compression c);
// Throws TraceError for a name other than "", "none", "zstd", "lz4".
Compression compression_from_name(const std::string& name);

struct Header {
  std::string profile;  // "ros2" for ajar traces
  std::string library;
};

struct Schema {
  uint16_t id = 0;
  std::string name;      // for omgidl: the fully qualified IDL struct, e.g. "device::msg::RawWrench"
  std::string encoding;  // "omgidl", "" when unknown
  std::string data;      // the schema text (bytes)
};

struct Channel {
  uint16_t id = 0;
  uint16_t schema_id = 0;  // 0 = no schema
  std::string topic;
  std::string message_encoding;  // "cdr"
  std::map<std::string, std::string> metadata;
};

struct Message {
  uint16_t channel_id = 0;
  uint32_t sequence = 0;
  uint64_t log_time = 0;
  uint64_t publish_time = 0;
  const uint8_t* data = nullptr;
  uint64_t size = 0;
};

struct ChunkIndex {
  uint64_t message_start_time = 0;
  uint64_t message_end_time = 0;
  uint64_t chunk_start_offset = 0;
  uint64_t chunk_length = 0;
  std::map<uint16_t, uint64_t> message_index_offsets;
  uint64_t message_index_length = 0;
  std::string compression;
  uint64_t compressed_size = 0;
  uint64_t uncompressed_size = 0;
};

struct Statistics {
  uint64_t message_count = 0;
  uint16_t schema_count = 0;
  uint32_t channel_count = 0;
  uint32_t attachment_count = 0;
  uint32_t metadata_count = 0;
  uint32_t chunk_count = 0;
  uint64_t message_start_time = 0;
  uint64_t message_end_time = 0;
  std::map<uint16_t, uint64_t> channel_message_counts;
};

struct Footer {
  uint64_t summary_start = 0;
  uint64_t summary_offset_start = 0;
  uint32_t summary_crc = 0;
};

// Sizes fixed by the format.
inline constexpr uint64_t kRecordPrefix = 9;   // opcode + uint64 length
inline constexpr uint64_t kFooterRecord = 29;  // prefix + 8 + 8 + 4

}  // namespace ajar::trace
