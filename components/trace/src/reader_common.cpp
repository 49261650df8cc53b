#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "ajar/trace/crc32.hpp"
#include "reader_impl.hpp"
#include "records_io.hpp"

namespace ajar::trace::detail {

MappedFile::MappedFile(const std::string& path) {
  int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw TraceError("cannot open trace '" + path + "': " + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    int err = errno;
    ::close(fd);
    throw TraceError("cannot stat trace '" + path + "': " + std::strerror(err));
  }
  size = static_cast<uint64_t>(st.st_size);
  if (size > 0) {
    // MAP_SHARED (read-only, so the same bytes as MAP_PRIVATE): MADV_POPULATE_READ maps its pages
    // in advance (the prefetching cursor), which it does not do for a private mapping.
    void* p = ::mmap(nullptr, size, PROT_READ, MAP_SHARED, fd, 0);
    if (p == MAP_FAILED) {
      int err = errno;
      ::close(fd);
      throw TraceError("cannot map trace '" + path + "': " + std::strerror(err));
    }
    ::madvise(p, size, MADV_SEQUENTIAL);
    data = static_cast<const uint8_t*>(p);
  }
  ::close(fd);
}

MappedFile::~MappedFile() {
  if (data && owned) ::munmap(const_cast<uint8_t*>(data), size);
}

std::string hex_byte(uint8_t b) {
  static const char* digits = "0123456789ABCDEF";
  return std::string("0x") + digits[b >> 4] + digits[b & 15];
}

RecordRef read_record(const uint8_t* data, uint64_t size, uint64_t pos, uint64_t base, const char* where) {
  if (pos > size || size - pos < kRecordPrefix) {
    throw TraceError(base + pos, std::string(where) + ": " + std::to_string(size - std::min(pos, size)) +
                                     " bytes left, too few for a record prefix (truncated)");
  }
  RecordRef r;
  r.opcode = data[pos];
  r.offset = pos;
  std::memcpy(&r.length, data + pos + 1, 8);
  if (r.length > size - pos - kRecordPrefix) {
    throw TraceError(base + pos, std::string(where) + ": " + opcode_name(r.opcode) + " record (opcode " +
                                     hex_byte(r.opcode) + ") declares " + std::to_string(r.length) +
                                     " bytes but only " + std::to_string(size - pos - kRecordPrefix) +
                                     " remain (truncated or corrupt length)");
  }
  r.content = data + pos + kRecordPrefix;
  return r;
}

ChunkRecords read_chunk_records(const MappedFile& file, const ChunkInfo& info,
                                const ReaderOptions& options, Decompressor& decompressor,
                                std::vector<uint8_t>& buffer) {
  ChunkRecords out;
  if (info.loose) {
    if (info.loose_offset > file.size || info.loose_size > file.size - info.loose_offset) {
      throw TraceError(info.loose_offset, "message run lies past the end of the file");
    }
    out.data = file.data + info.loose_offset;
    out.size = info.loose_size;
    out.chunk_offset = info.loose_offset;
    out.in_file = true;
    out.data_file_offset = info.loose_offset;
    return out;
  }
  const uint64_t at = info.index.chunk_start_offset;
  RecordRef rec = read_record(file.data, file.size, at, 0, "chunk");
  if (rec.opcode != static_cast<uint8_t>(Opcode::kChunk)) {
    throw TraceError(at, std::string("the chunk index points to a ") + opcode_name(rec.opcode) +
                             " record (opcode " + hex_byte(rec.opcode) + "), not a Chunk");
  }
  if (info.index.chunk_length != 0 && info.index.chunk_length != rec.length + kRecordPrefix) {
    throw TraceError(at, "Chunk record is " + std::to_string(rec.length + kRecordPrefix) +
                             " bytes but its chunk index says " + std::to_string(info.index.chunk_length));
  }
  ByteCursor c(rec.content, rec.length, at + kRecordPrefix, "Chunk");
  ChunkHeader h = parse_chunk_header(c);
  if (h.uncompressed_size > options.max_chunk_bytes) {
    throw TraceError(at, "Chunk declares an uncompressed size of " + std::to_string(h.uncompressed_size) +
                             " bytes, above the reader's limit of " + std::to_string(options.max_chunk_bytes) +
                             " (corrupt, or raise ReaderOptions::max_chunk_bytes)");
  }
  out.chunk_offset = at;
  if (h.compression.empty()) {
    if (h.records_size != h.uncompressed_size) {
      throw TraceError(at, "uncompressed Chunk holds " + std::to_string(h.records_size) +
                               " bytes of records but declares " + std::to_string(h.uncompressed_size));
    }
    out.data = h.records;
    out.size = h.records_size;
    out.in_file = true;
    out.data_file_offset = h.records_file_offset;
  } else {
    buffer.resize(h.uncompressed_size);
    decompressor.decompress(h.compression, h.records, h.records_size, buffer.data(), buffer.size(),
                            h.records_file_offset);
    out.data = buffer.data();
    out.size = buffer.size();
  }
  if (options.verify_crc && h.uncompressed_crc != 0) {
    uint32_t crc = crc32(out.data, out.size);
    if (crc != h.uncompressed_crc) {
      throw TraceError(at, "Chunk CRC mismatch: records hash to " + std::to_string(crc) +
                               " but the chunk says " + std::to_string(h.uncompressed_crc) +
                               " (corrupt data)");
    }
  }
  return out;
}

void rethrow_in_records(const ChunkRecords& records, const TraceError& e) {
  if (records.in_file) throw TraceError(records.data_file_offset + e.offset(), e.detail());
  throw TraceError(records.chunk_offset, "inside the chunk's records at uncompressed byte " +
                                             std::to_string(e.offset()) + ": " + e.detail());
}

void walk_chunk_records(const ChunkRecords& records,
                        const std::function<void(uint64_t, const Message&)>& on_message,
                        const std::function<void(uint64_t, const Schema&)>& on_schema,
                        const std::function<void(uint64_t, const Channel&)>& on_channel) {
  // Offsets are relative to the records until the catch below turns them into file offsets.
  uint64_t pos = 0;
  try {
    while (pos < records.size) {
      RecordRef r = read_record(records.data, records.size, pos, 0, "chunk records");
      ByteCursor c(r.content, r.length, pos + kRecordPrefix, opcode_name(r.opcode));
      switch (static_cast<Opcode>(r.opcode)) {
        case Opcode::kMessage:
          on_message(pos, parse_message(c));
          break;
        case Opcode::kSchema:
          if (on_schema) on_schema(pos, parse_schema(c));
          break;
        case Opcode::kChannel:
          if (on_channel) on_channel(pos, parse_channel(c));
          break;
        default:
          if (is_extension_opcode(r.opcode)) break;  // application extension: skipped
          if (!is_known_opcode(r.opcode)) {
            throw TraceError(pos, "unknown record opcode " + hex_byte(r.opcode) +
                                      " (not defined by MCAP version 0; corrupt data?)");
          }
          throw TraceError(pos, std::string(opcode_name(r.opcode)) +
                                    " record is not allowed inside a chunk");
          break;
      }
      pos += kRecordPrefix + r.length;
    }
  } catch (const TraceError& e) {
    rethrow_in_records(records, e);
  }
}

void register_schema(TraceSummary& s, const Schema& schema, uint64_t offset) {
  if (schema.id == 0) return;  // the specification says to ignore id 0
  auto [it, inserted] = s.schemas.emplace(schema.id, schema);
  if (!inserted && (it->second.name != schema.name || it->second.encoding != schema.encoding ||
                    it->second.data != schema.data)) {
    throw TraceError(offset, "Schema " + std::to_string(schema.id) + " '" + schema.name.substr(0, 80) +
                                 "' differs from an earlier Schema with the same id");
  }
}

void register_channel(TraceSummary& s, const Channel& channel, uint64_t offset) {
  if (channel.schema_id != 0 && s.schemas.count(channel.schema_id) == 0) {
    throw TraceError(offset, "Channel " + std::to_string(channel.id) + " '" + channel.topic.substr(0, 80) +
                                 "' refers to schema " + std::to_string(channel.schema_id) +
                                 " which no earlier Schema record defines");
  }
  auto [it, inserted] = s.channels.emplace(channel.id, channel);
  if (!inserted && (it->second.topic != channel.topic || it->second.schema_id != channel.schema_id ||
                    it->second.message_encoding != channel.message_encoding ||
                    it->second.metadata != channel.metadata)) {
    throw TraceError(offset, "Channel " + std::to_string(channel.id) + " '" + channel.topic.substr(0, 80) +
                                 "' differs from an earlier Channel with the same id");
  }
}

}  // namespace ajar::trace::detail
