#include "records_io.hpp"

namespace ajar::trace {

const char* opcode_name(uint8_t op) {
  switch (static_cast<Opcode>(op)) {
    case Opcode::kHeader: return "Header";
    case Opcode::kFooter: return "Footer";
    case Opcode::kSchema: return "Schema";
    case Opcode::kChannel: return "Channel";
    case Opcode::kMessage: return "Message";
    case Opcode::kChunk: return "Chunk";
    case Opcode::kMessageIndex: return "MessageIndex";
    case Opcode::kChunkIndex: return "ChunkIndex";
    case Opcode::kAttachment: return "Attachment";
    case Opcode::kAttachmentIndex: return "AttachmentIndex";
    case Opcode::kStatistics: return "Statistics";
    case Opcode::kMetadata: return "Metadata";
    case Opcode::kMetadataIndex: return "MetadataIndex";
    case Opcode::kSummaryOffset: return "SummaryOffset";
    case Opcode::kDataEnd: return "DataEnd";
  }
  return "unknown";
}

const char* compression_name(Compression c) {
  switch (c) {
    case Compression::kNone: return "";
    case Compression::kZstd: return "zstd";
    case Compression::kLz4: return "lz4";
  }
  return "";
}

Compression compression_from_name(const std::string& name) {
  if (name.empty() || name == "none") return Compression::kNone;
  if (name == "zstd") return Compression::kZstd;
  if (name == "lz4") return Compression::kLz4;
  throw TraceError("unknown compression '" + name + "' (expected none, zstd or lz4)");
}

}  // namespace ajar::trace

namespace ajar::trace::detail {

void write_header(ByteWriter& w, const Header& h) {
  size_t at = w.begin_record(static_cast<uint8_t>(Opcode::kHeader));
  w.str(h.profile);
  w.str(h.library);
  w.end_record(at);
}

void write_schema(ByteWriter& w, const Schema& s) {
  size_t at = w.begin_record(static_cast<uint8_t>(Opcode::kSchema));
  w.u16(s.id);
  w.str(s.name);
  w.str(s.encoding);
  w.str(s.data);  // uint32 length-prefixed bytes
  w.end_record(at);
}

void write_channel(ByteWriter& w, const Channel& c) {
  size_t at = w.begin_record(static_cast<uint8_t>(Opcode::kChannel));
  w.u16(c.id);
  w.u16(c.schema_id);
  w.str(c.topic);
  w.str(c.message_encoding);
  w.string_map(c.metadata);
  w.end_record(at);
}

void write_message(ByteWriter& w, uint16_t channel_id, uint32_t sequence, uint64_t log_time,
                   uint64_t publish_time, const uint8_t* data, uint64_t size) {
  w.u8(static_cast<uint8_t>(Opcode::kMessage));
  w.u64(2 + 4 + 8 + 8 + size);
  w.u16(channel_id);
  w.u32(sequence);
  w.u64(log_time);
  w.u64(publish_time);
  w.raw(data, size);
}

void write_message_index(ByteWriter& w, uint16_t channel_id,
                         const std::vector<std::pair<uint64_t, uint64_t>>& entries) {
  size_t at = w.begin_record(static_cast<uint8_t>(Opcode::kMessageIndex));
  w.u16(channel_id);
  w.u32(static_cast<uint32_t>(entries.size() * 16));
  for (const auto& [t, off] : entries) {
    w.u64(t);
    w.u64(off);
  }
  w.end_record(at);
}

void write_chunk_index(ByteWriter& w, const ChunkIndex& ci) {
  size_t at = w.begin_record(static_cast<uint8_t>(Opcode::kChunkIndex));
  w.u64(ci.message_start_time);
  w.u64(ci.message_end_time);
  w.u64(ci.chunk_start_offset);
  w.u64(ci.chunk_length);
  w.u16_u64_map(ci.message_index_offsets);
  w.u64(ci.message_index_length);
  w.str(ci.compression);
  w.u64(ci.compressed_size);
  w.u64(ci.uncompressed_size);
  w.end_record(at);
}

void write_statistics(ByteWriter& w, const Statistics& s) {
  size_t at = w.begin_record(static_cast<uint8_t>(Opcode::kStatistics));
  w.u64(s.message_count);
  w.u16(s.schema_count);
  w.u32(s.channel_count);
  w.u32(s.attachment_count);
  w.u32(s.metadata_count);
  w.u32(s.chunk_count);
  w.u64(s.message_start_time);
  w.u64(s.message_end_time);
  w.u16_u64_map(s.channel_message_counts);
  w.end_record(at);
}

void write_data_end(ByteWriter& w, uint32_t crc) {
  size_t at = w.begin_record(static_cast<uint8_t>(Opcode::kDataEnd));
  w.u32(crc);
  w.end_record(at);
}

void write_summary_offset(ByteWriter& w, uint8_t opcode, uint64_t start, uint64_t length) {
  size_t at = w.begin_record(static_cast<uint8_t>(Opcode::kSummaryOffset));
  w.u8(opcode);
  w.u64(start);
  w.u64(length);
  w.end_record(at);
}

Header parse_header(ByteCursor& c) {
  Header h;
  h.profile = c.str("profile");
  h.library = c.str("library");
  return h;
}

Schema parse_schema(ByteCursor& c) {
  Schema s;
  s.id = c.u16("id");
  s.name = c.str("name");
  s.encoding = c.str("encoding");
  s.data = c.str("data");
  return s;
}

Channel parse_channel(ByteCursor& c) {
  Channel ch;
  ch.id = c.u16("id");
  ch.schema_id = c.u16("schema_id");
  ch.topic = c.str("topic");
  ch.message_encoding = c.str("message_encoding");
  ch.metadata = c.string_map("metadata");
  return ch;
}

Message parse_message(ByteCursor& c) {
  Message m;
  m.channel_id = c.u16("channel_id");
  m.sequence = c.u32("sequence");
  m.log_time = c.u64("log_time");
  m.publish_time = c.u64("publish_time");
  m.size = c.remaining();
  m.data = c.take(m.size, "data");
  return m;
}

ChunkIndex parse_chunk_index(ByteCursor& c) {
  ChunkIndex ci;
  ci.message_start_time = c.u64("message_start_time");
  ci.message_end_time = c.u64("message_end_time");
  ci.chunk_start_offset = c.u64("chunk_start_offset");
  ci.chunk_length = c.u64("chunk_length");
  ci.message_index_offsets = c.u16_u64_map("message_index_offsets");
  ci.message_index_length = c.u64("message_index_length");
  ci.compression = c.str("compression");
  ci.compressed_size = c.u64("compressed_size");
  ci.uncompressed_size = c.u64("uncompressed_size");
  return ci;
}

Statistics parse_statistics(ByteCursor& c) {
  Statistics s;
  s.message_count = c.u64("message_count");
  s.schema_count = c.u16("schema_count");
  s.channel_count = c.u32("channel_count");
  s.attachment_count = c.u32("attachment_count");
  s.metadata_count = c.u32("metadata_count");
  s.chunk_count = c.u32("chunk_count");
  s.message_start_time = c.u64("message_start_time");
  s.message_end_time = c.u64("message_end_time");
  s.channel_message_counts = c.u16_u64_map("channel_message_counts");
  return s;
}

Footer parse_footer(ByteCursor& c) {
  Footer f;
  f.summary_start = c.u64("summary_start");
  f.summary_offset_start = c.u64("summary_offset_start");
  f.summary_crc = c.u32("summary_crc");
  return f;
}

std::vector<std::pair<uint64_t, uint64_t>> parse_message_index(ByteCursor& c,
                                                               uint16_t& channel_id) {
  channel_id = c.u16("channel_id");
  uint64_t start = c.file_offset();
  uint64_t n = 0;
  const uint8_t* p = c.bytes("records", n, false);
  if (n % 16 != 0) {
    throw TraceError(start, "MessageIndex: records array of " + std::to_string(n) +
                                " bytes is not a whole number of (log_time, offset) pairs");
  }
  ByteCursor inner(p, n, start + 4, "MessageIndex");
  std::vector<std::pair<uint64_t, uint64_t>> out;
  out.reserve(n / 16);
  while (inner.remaining() > 0) {
    uint64_t t = inner.u64("log_time");
    out.emplace_back(t, inner.u64("offset"));
  }
  return out;
}

ChunkHeader parse_chunk_header(ByteCursor& c) {
  ChunkHeader h;
  h.message_start_time = c.u64("message_start_time");
  h.message_end_time = c.u64("message_end_time");
  h.uncompressed_size = c.u64("uncompressed_size");
  h.uncompressed_crc = c.u32("uncompressed_crc");
  h.compression = c.str("compression");
  h.records_file_offset = c.file_offset() + 8;
  h.records = c.bytes("records", h.records_size, true);
  return h;
}

}  // namespace ajar::trace::detail
