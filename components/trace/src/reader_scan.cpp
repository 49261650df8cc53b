// Linear scan of the data section: for files without a summary, and to recover files whose
// footer or summary is missing (recorder killed, disk full) up to the last complete chunk.
#include <algorithm>

#include "reader_impl.hpp"
#include "records_io.hpp"

namespace ajar::trace::detail {
namespace {

struct LooseRun {
  bool open = false;
  ChunkInfo info;
  bool has_messages = false;
};

void note_time(Statistics& st, uint64_t t) {
  if (st.message_count == 0) {
    st.message_start_time = st.message_end_time = t;
  } else {
    st.message_start_time = std::min(st.message_start_time, t);
    st.message_end_time = std::max(st.message_end_time, t);
  }
  ++st.message_count;
}

}  // namespace

void scan_data_section(const MappedFile& file, const ReaderOptions& options, TraceSummary& out,
                       bool recovering) {
  // Indexed information that might have been half-read is dropped: the scan is the truth.
  out.chunks.clear();
  out.statistics = Statistics{};
  out.schemas.clear();
  out.channels.clear();
  out.indexed = false;
  out.has_statistics = true;

  uint64_t pos = sizeof(kMagic);
  RecordRef header = read_record(file.data, file.size, pos, 0, "header");
  if (header.opcode != static_cast<uint8_t>(Opcode::kHeader)) {
    throw TraceError(pos, std::string("the first record is ") + opcode_name(header.opcode) + " (opcode " +
                              hex_byte(header.opcode) + "), not the Header an MCAP file starts with");
  }
  {
    ByteCursor c(header.content, header.length, pos + kRecordPrefix, "Header");
    out.header = parse_header(c);
  }
  pos += kRecordPrefix + header.length;
  out.readable_bytes = pos;

  Decompressor decompressor;
  std::vector<uint8_t> buffer;
  LooseRun loose;
  auto close_loose = [&] {
    if (loose.open && loose.has_messages) out.chunks.push_back(loose.info);
    loose = LooseRun{};
  };
  auto count_message = [&](const Message& m, uint64_t at, ChunkIndex& ci, bool& first,
                           const std::map<uint16_t, Channel>& channels) {
    if (channels.count(m.channel_id) == 0) {
      throw TraceError(at, "Message refers to channel " + std::to_string(m.channel_id) +
                               " which no earlier Channel record defines");
    }
    note_time(out.statistics, m.log_time);
    ++out.statistics.channel_message_counts[m.channel_id];
    if (first) {
      ci.message_start_time = ci.message_end_time = m.log_time;
      first = false;
    } else {
      ci.message_start_time = std::min(ci.message_start_time, m.log_time);
      ci.message_end_time = std::max(ci.message_end_time, m.log_time);
    }
  };

  bool ended = false;
  try {
    while (!ended) {
      if (pos == file.size) {
        if (recovering) out.recovery_note += "; the file ends after the last complete record";
        break;
      }
      RecordRef r = read_record(file.data, file.size, pos, 0, "data section");
      ByteCursor c(r.content, r.length, pos + kRecordPrefix, opcode_name(r.opcode));
      const uint64_t next = pos + kRecordPrefix + r.length;
      switch (static_cast<Opcode>(r.opcode)) {
        case Opcode::kSchema:
        case Opcode::kChannel:
        case Opcode::kMessage: {
          if (!loose.open) {
            loose.open = true;
            loose.info.loose = true;
            loose.info.loose_offset = pos;
          }
          if (r.opcode == static_cast<uint8_t>(Opcode::kSchema)) {
            register_schema(out, parse_schema(c), pos);
          } else if (r.opcode == static_cast<uint8_t>(Opcode::kChannel)) {
            register_channel(out, parse_channel(c), pos);
          } else {
            bool first = !loose.has_messages;
            count_message(parse_message(c), pos, loose.info.index, first, out.channels);
            loose.has_messages = true;
          }
          loose.info.loose_size = next - loose.info.loose_offset;
          break;
        }
        case Opcode::kChunk: {
          close_loose();
          ChunkInfo info;
          info.index.chunk_start_offset = pos;
          info.index.chunk_length = kRecordPrefix + r.length;
          ChunkHeader h = parse_chunk_header(c);
          info.index.compression = h.compression;
          info.index.compressed_size = h.records_size;
          info.index.uncompressed_size = h.uncompressed_size;
          ChunkRecords records = read_chunk_records(file, info, options, decompressor, buffer);
          // Schemas and channels of a chunk only count once the whole chunk is valid.
          TraceSummary staged;
          staged.schemas = out.schemas;
          staged.channels = out.channels;
          Statistics stats_before = out.statistics;
          bool first = true;
          try {
            walk_chunk_records(
                records,
                [&](uint64_t at, const Message& m) {
                  count_message(m, at, info.index, first, staged.channels);
                },
                [&](uint64_t at, const Schema& s) { register_schema(staged, s, at); },
                [&](uint64_t at, const Channel& ch) { register_channel(staged, ch, at); });
          } catch (...) {
            out.statistics = stats_before;
            throw;
          }
          out.schemas = std::move(staged.schemas);
          out.channels = std::move(staged.channels);
          ++out.statistics.chunk_count;
          out.chunks.push_back(std::move(info));
          break;
        }
        case Opcode::kDataEnd: {
          close_loose();
          out.data_end_offset = pos;
          out.data_section_crc = c.u32("data_section_crc");
          ended = true;
          if (recovering) out.recovery_note += "; the data section is complete (DataEnd found)";
          break;
        }
        case Opcode::kFooter:
          ended = true;
          if (recovering) out.recovery_note += "; a Footer follows the data without a DataEnd";
          break;
        case Opcode::kMessageIndex:
        case Opcode::kAttachment:
        case Opcode::kMetadata:
          close_loose();
          break;
        case Opcode::kHeader:
          throw TraceError(pos, "a second Header record (corrupt data?)");
        default:
          if (is_extension_opcode(r.opcode)) break;
          if (is_known_opcode(r.opcode)) {
            // Summary records without a DataEnd before them: the data section is over.
            close_loose();
            ended = true;
            if (recovering) {
              out.recovery_note += std::string("; summary records (") + opcode_name(r.opcode) +
                                   ") follow the data without a DataEnd";
            }
            break;
          }
          throw TraceError(pos, "unknown record opcode " + hex_byte(r.opcode) +
                                    " in the data section (not defined by MCAP version 0; corrupt data?)");
      }
      if (!ended) {
        pos = next;
        out.readable_bytes = pos;
      } else {
        out.readable_bytes = next;
      }
    }
  } catch (const TraceError& e) {
    if (!recovering) throw;
    out.recovery_note += "; scan stopped " + std::string(e.what()) + "; everything before byte " +
                         std::to_string(out.readable_bytes) + " is kept";
  }
  close_loose();
  out.statistics.schema_count = static_cast<uint16_t>(out.schemas.size());
  out.statistics.channel_count = static_cast<uint32_t>(out.channels.size());
  std::stable_sort(out.chunks.begin(), out.chunks.end(), [](const ChunkInfo& a, const ChunkInfo& b) {
    return a.index.message_start_time < b.index.message_start_time;
  });
}

}  // namespace ajar::trace::detail
