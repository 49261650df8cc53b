// Serialisation of whole MCAP records (opcode, length, content) and parsing of record contents.
// Internal to ajar_mcap. Parsers take a cursor over exactly one record's content; fields added by
// later format versions after the known ones are ignored, as the specification asks.
#pragma once

#include "ajar/trace/mcap_records.hpp"
#include "byte_io.hpp"

namespace ajar::trace::detail {

void write_header(ByteWriter& w, const Header& h);
void write_schema(ByteWriter& w, const Schema& s);
void write_channel(ByteWriter& w, const Channel& c);
// Writes a message record; returns nothing, the caller knows the offset (w.size() before).
void write_message(ByteWriter& w, uint16_t channel_id, uint32_t sequence, uint64_t log_time,
                   uint64_t publish_time, const uint8_t* data, uint64_t size);
void write_message_index(ByteWriter& w, uint16_t channel_id,
                         const std::vector<std::pair<uint64_t, uint64_t>>& entries);
void write_chunk_index(ByteWriter& w, const ChunkIndex& ci);
void write_statistics(ByteWriter& w, const Statistics& s);
void write_data_end(ByteWriter& w, uint32_t crc);
void write_summary_offset(ByteWriter& w, uint8_t opcode, uint64_t start, uint64_t length);

Header parse_header(ByteCursor& c);
Schema parse_schema(ByteCursor& c);
Channel parse_channel(ByteCursor& c);
Message parse_message(ByteCursor& c);  // data points into the cursor's buffer
ChunkIndex parse_chunk_index(ByteCursor& c);
Statistics parse_statistics(ByteCursor& c);
Footer parse_footer(ByteCursor& c);
// Message index entries: (log_time, offset in the uncompressed chunk records).
std::vector<std::pair<uint64_t, uint64_t>> parse_message_index(ByteCursor& c, uint16_t& channel_id);

// The fixed part of a Chunk record before its records; `records`/`records_size` point into the
// cursor's buffer (still compressed).
struct ChunkHeader {
  uint64_t message_start_time = 0;
  uint64_t message_end_time = 0;
  uint64_t uncompressed_size = 0;
  uint32_t uncompressed_crc = 0;
  std::string compression;
  const uint8_t* records = nullptr;
  uint64_t records_size = 0;
  uint64_t records_file_offset = 0;
};
ChunkHeader parse_chunk_header(ByteCursor& c);

}  // namespace ajar::trace::detail
