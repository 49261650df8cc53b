#include "ajar/trace/mcap_reader.hpp"

#include <algorithm>
#include <cstring>

#include "ajar/trace/crc32.hpp"
#include "reader_impl.hpp"
#include "records_io.hpp"

namespace ajar::trace {

using namespace detail;

McapReader::McapReader(const std::string& path, ReaderOptions options)
    : path_(path), options_(options) {
  try {
    file_ = std::make_unique<MappedFile>(path);
  } catch (const TraceError& e) {
    throw e.in_file(path);
  }
  open();
}

McapReader::McapReader(const uint8_t* data, uint64_t size, const std::string& name, ReaderOptions options)
    : path_(name), options_(options), file_(std::make_unique<MappedFile>(data, size)) {
  open();
}

void McapReader::open() {
  const std::string& path = path_;
  try {
    summary_.file_bytes = file_->size;
    if (file_->size < sizeof(kMagic)) {
      throw TraceError(0, "the file has " + std::to_string(file_->size) +
                              " bytes, fewer than the 8-byte MCAP magic (empty, or not a trace)");
    }
    if (std::memcmp(file_->data, kMagic, sizeof(kMagic)) != 0) {
      std::string got;
      for (size_t i = 0; i < sizeof(kMagic); ++i) got += hex_byte(file_->data[i]) + (i < 7 ? " " : "");
      throw TraceError(0, "bad magic: not an MCAP file (it starts with " + got +
                              ", an MCAP file with 0x89 'MCAP0' CR LF)");
    }
    try {
      open_indexed();
    } catch (const TraceError& e) {
      if (options_.recover == RecoverMode::kNever) throw;
      summary_ = TraceSummary{};
      summary_.file_bytes = file_->size;
      summary_.recovered = true;
      summary_.recovery_note = e.what();
      scan_data_section(*file_, options_, summary_, true);
    }
  } catch (const TraceError& e) {
    throw e.in_file(path);
  }
}

McapReader::~McapReader() = default;

void McapReader::open_indexed() {
  const MappedFile& f = *file_;
  const uint64_t min_size = sizeof(kMagic) + kRecordPrefix + 8 + kFooterRecord + sizeof(kMagic);
  if (f.size < min_size) {
    throw TraceError(f.size, "the file has only " + std::to_string(f.size) +
                                 " bytes, too few for a header and a footer (truncated)");
  }
  if (std::memcmp(f.data + f.size - sizeof(kMagic), kMagic, sizeof(kMagic)) != 0) {
    throw TraceError(f.size - sizeof(kMagic),
                     "no footer: the file does not end with the MCAP magic (recording interrupted?)");
  }
  const uint64_t footer_at = f.size - sizeof(kMagic) - kFooterRecord;
  if (f.data[footer_at] != static_cast<uint8_t>(Opcode::kFooter)) {
    throw TraceError(footer_at, "no Footer record before the trailing magic (found opcode " +
                                    hex_byte(f.data[footer_at]) + ")");
  }
  RecordRef footer_rec = read_record(f.data, f.size - sizeof(kMagic), footer_at, 0, "footer");
  if (footer_rec.length != 20) {
    throw TraceError(footer_at, "Footer record declares " + std::to_string(footer_rec.length) +
                                    " bytes instead of 20");
  }
  ByteCursor fc(footer_rec.content, footer_rec.length, footer_at + kRecordPrefix, "Footer");
  Footer footer = parse_footer(fc);

  RecordRef header = read_record(f.data, f.size, sizeof(kMagic), 0, "header");
  if (header.opcode != static_cast<uint8_t>(Opcode::kHeader)) {
    throw TraceError(sizeof(kMagic), std::string("the first record is ") + opcode_name(header.opcode) +
                                         ", not the Header an MCAP file starts with");
  }
  ByteCursor hc(header.content, header.length, sizeof(kMagic) + kRecordPrefix, "Header");
  summary_.header = parse_header(hc);
  const uint64_t data_start = sizeof(kMagic) + kRecordPrefix + header.length;

  if (footer.summary_start == 0) {  // valid file without a summary: scan it (not a recovery)
    scan_data_section(f, options_, summary_, false);
    return;
  }
  if (footer.summary_start < data_start || footer.summary_start > footer_at) {
    throw TraceError(footer_at, "Footer says the summary starts at byte " + std::to_string(footer.summary_start) +
                                    ", outside the file's data (" + std::to_string(data_start) + ".." +
                                    std::to_string(footer_at) + ")");
  }
  if (footer.summary_offset_start != 0 &&
      (footer.summary_offset_start < footer.summary_start || footer.summary_offset_start > footer_at)) {
    throw TraceError(footer_at, "Footer says the summary offsets start at byte " +
                                    std::to_string(footer.summary_offset_start) + ", outside the summary");
  }
  if (options_.verify_crc && footer.summary_crc != 0) {
    uint32_t crc = crc32(f.data + footer.summary_start, footer_at + kRecordPrefix + 16 - footer.summary_start);
    if (crc != footer.summary_crc) {
      throw TraceError(footer.summary_start, "summary CRC mismatch (" + std::to_string(crc) + " vs " +
                                                 std::to_string(footer.summary_crc) + " in the footer): corrupt summary");
    }
  }
  const uint64_t summary_end = footer.summary_offset_start ? footer.summary_offset_start : footer_at;
  for (uint64_t pos = footer.summary_start; pos < summary_end;) {
    RecordRef r = read_record(f.data, summary_end, pos, 0, "summary");
    ByteCursor c(r.content, r.length, pos + kRecordPrefix, opcode_name(r.opcode));
    switch (static_cast<Opcode>(r.opcode)) {
      case Opcode::kSchema: register_schema(summary_, parse_schema(c), pos); break;
      case Opcode::kChannel: register_channel(summary_, parse_channel(c), pos); break;
      case Opcode::kStatistics:
        summary_.statistics = parse_statistics(c);
        summary_.has_statistics = true;
        break;
      case Opcode::kChunkIndex: {
        ChunkInfo info;
        info.index = parse_chunk_index(c);
        const ChunkIndex& ci = info.index;
        if (ci.chunk_start_offset < data_start || ci.chunk_length < kRecordPrefix ||
            ci.chunk_start_offset > footer.summary_start ||
            ci.chunk_length > footer.summary_start - ci.chunk_start_offset) {
          throw TraceError(pos, "ChunkIndex points to bytes " + std::to_string(ci.chunk_start_offset) + "+" +
                                    std::to_string(ci.chunk_length) + ", outside the data section");
        }
        if (ci.uncompressed_size > options_.max_chunk_bytes) {
          throw TraceError(pos, "ChunkIndex declares an uncompressed size of " + std::to_string(ci.uncompressed_size) +
                                    " bytes, above the reader's limit of " + std::to_string(options_.max_chunk_bytes));
        }
        for (const auto& [channel, off] : ci.message_index_offsets) {
          if (off < ci.chunk_start_offset + ci.chunk_length || off >= footer.summary_start) {
            throw TraceError(pos, "ChunkIndex puts the message index of channel " + std::to_string(channel) +
                                      " at byte " + std::to_string(off) + ", not after its chunk in the data section");
          }
          if (summary_.channels.count(channel) == 0) {
            throw TraceError(pos, "ChunkIndex refers to channel " + std::to_string(channel) +
                                      " which the summary does not define");
          }
        }
        summary_.chunks.push_back(std::move(info));
        break;
      }
      case Opcode::kAttachmentIndex:
      case Opcode::kMetadataIndex:
        break;
      default:
        if (is_extension_opcode(r.opcode)) break;
        if (is_known_opcode(r.opcode)) {
          throw TraceError(pos, std::string(opcode_name(r.opcode)) + " record is not allowed in the summary");
        }
        throw TraceError(pos, "unknown record opcode " + hex_byte(r.opcode) +
                                  " in the summary (not defined by MCAP version 0; corrupt data?)");
    }
    pos += kRecordPrefix + r.length;
  }
  // DataEnd sits right before the summary (13 bytes: prefix + crc).
  const uint64_t data_end_at = footer.summary_start - (kRecordPrefix + 4);
  if (footer.summary_start >= data_start + kRecordPrefix + 4 &&
      f.data[data_end_at] == static_cast<uint8_t>(Opcode::kDataEnd)) {
    uint64_t len;
    std::memcpy(&len, f.data + data_end_at + 1, 8);
    if (len == 4) {
      summary_.data_end_offset = data_end_at;
      std::memcpy(&summary_.data_section_crc, f.data + data_end_at + kRecordPrefix, 4);
    }
  }
  if (summary_.chunks.empty() && (!summary_.has_statistics || summary_.statistics.message_count > 0)) {
    // Messages written outside chunks (other writers): the summary cannot index them.
    scan_data_section(f, options_, summary_, false);
    return;
  }
  if (!summary_.has_statistics) {
    Statistics& st = summary_.statistics;
    st.chunk_count = static_cast<uint32_t>(summary_.chunks.size());
    st.channel_count = static_cast<uint32_t>(summary_.channels.size());
    st.schema_count = static_cast<uint16_t>(summary_.schemas.size());
    bool first = true;
    for (const ChunkInfo& c : summary_.chunks) {
      if (c.index.message_index_offsets.empty()) continue;
      st.message_start_time = first ? c.index.message_start_time : std::min(st.message_start_time, c.index.message_start_time);
      st.message_end_time = first ? c.index.message_end_time : std::max(st.message_end_time, c.index.message_end_time);
      first = false;
    }
  }
  summary_.indexed = true;
  summary_.readable_bytes = f.size;
  std::stable_sort(summary_.chunks.begin(), summary_.chunks.end(), [](const ChunkInfo& a, const ChunkInfo& b) {
    return a.index.message_start_time < b.index.message_start_time;
  });
}

}  // namespace ajar::trace
