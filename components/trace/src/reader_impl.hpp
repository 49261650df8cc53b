// Internals of McapReader shared by the indexed open, the scan, the cursor and the check.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "ajar/trace/mcap_reader.hpp"
#include "byte_io.hpp"
#include "compression.hpp"

namespace ajar::trace::detail {

struct MappedFile {
  explicit MappedFile(const std::string& path);
  // Borrows a buffer that outlives the reader (fuzzing, tests).
  MappedFile(const uint8_t* borrowed, uint64_t n) : data(borrowed), size(n), owned(false) {}
  ~MappedFile();
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;
  const uint8_t* data = nullptr;
  uint64_t size = 0;
  bool owned = true;
};

// One record in a byte range: opcode, content span and the offset of its opcode byte.
struct RecordRef {
  uint8_t opcode = 0;
  uint64_t offset = 0;  // of the opcode byte, in the range's coordinates
  const uint8_t* content = nullptr;
  uint64_t length = 0;
};

// Reads the record at `pos` of [data, data + size). Throws TraceError at base + pos when the
// prefix or the declared length runs past the end.
RecordRef read_record(const uint8_t* data, uint64_t size, uint64_t pos, uint64_t base, const char* where);

// True for opcodes this version of the format defines; 0x80-0xFF are application extensions the
// specification tells readers to skip; 0x00 and 0x10-0x7F are errors.
inline bool is_known_opcode(uint8_t op) { return op >= 0x01 && op <= 0x0F; }
inline bool is_extension_opcode(uint8_t op) { return op >= 0x80; }
std::string hex_byte(uint8_t b);

// The uncompressed records of a chunk (or a loose run), CRC-checked when options say so.
struct ChunkRecords {
  const uint8_t* data = nullptr;
  uint64_t size = 0;
  uint64_t chunk_offset = 0;    // file offset of the Chunk record (or of the loose run)
  bool in_file = false;         // data points into the file (uncompressed chunk, loose run)
  uint64_t data_file_offset = 0;  // file offset of data[0] when in_file
};
ChunkRecords read_chunk_records(const MappedFile& file, const ChunkInfo& info,
                                const ReaderOptions& options, Decompressor& decompressor,
                                std::vector<uint8_t>& buffer);

// Walks the records of a chunk. Calls `on_message` for each Message (offset within the records);
// Schema and Channel records go to `on_schema`/`on_channel` when given, others are skipped.
// Errors inside compressed data name the chunk's file offset and the offset within the chunk.
void walk_chunk_records(const ChunkRecords& records,
                        const std::function<void(uint64_t, const Message&)>& on_message,
                        const std::function<void(uint64_t, const Schema&)>& on_schema = nullptr,
                        const std::function<void(uint64_t, const Channel&)>& on_channel = nullptr);

// Turns an error whose offset is relative to the chunk's records into one naming a file offset:
// the exact one for data in the file, the chunk's (plus the offset within it) for decompressed.
[[noreturn]] void rethrow_in_records(const ChunkRecords& records, const TraceError& e);

// Registers a schema/channel seen in the data, checking it agrees with an earlier one of that id.
void register_schema(TraceSummary& s, const Schema& schema, uint64_t offset);
void register_channel(TraceSummary& s, const Channel& channel, uint64_t offset);

// Scans the data section from the header on. With `recovering`, the first problem ends the scan
// (what came before stays readable, recovery_note says where); otherwise it throws.
void scan_data_section(const MappedFile& file, const ReaderOptions& options, TraceSummary& out,
                       bool recovering);

}  // namespace ajar::trace::detail

namespace ajar::trace::detail {

// The (log_time, offset) entries of the MessageIndex record at `offset` for `channel`.
std::vector<std::pair<uint64_t, uint64_t>> read_message_index(const MappedFile& file, uint64_t offset,
                                                              uint16_t channel);
// The Message record at `offset` within a chunk's records (checked).
Message message_at(const ChunkRecords& records, uint64_t offset);

}  // namespace ajar::trace::detail
