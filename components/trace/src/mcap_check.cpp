// McapReader::check: reads every chunk and compares it with what the summary claims, so `ajar
// trace check` can say a trace is sound (or exactly where it is not) before it is used in a test.
#include <algorithm>

#include "ajar/trace/crc32.hpp"
#include "reader_impl.hpp"
#include "records_io.hpp"

namespace ajar::trace {

using namespace detail;

CheckReport McapReader::check() const {
  CheckReport report;
  const TraceSummary& s = summary_;
  auto problem = [&](const std::string& what) {
    report.ok = false;
    report.problems.push_back(what);
  };
  if (s.recovered) {
    report.notes.push_back("footer/summary unusable, recovered by scanning: " + s.recovery_note);
    report.notes.push_back("readable: " + std::to_string(s.readable_bytes) + " of " +
                           std::to_string(s.file_bytes) + " bytes; " +
                           std::to_string(s.file_bytes - s.readable_bytes) + " bytes after that are lost");
  }
  Decompressor decompressor;
  std::vector<uint8_t> buffer;
  std::map<uint16_t, uint64_t> counts;
  for (const ChunkInfo& info : s.chunks) {
    try {
      ChunkRecords records = read_chunk_records(*file_, info, options_, decompressor, buffer);
      std::map<uint16_t, std::vector<std::pair<uint64_t, uint64_t>>> found;
      walk_chunk_records(records, [&](uint64_t at, const Message& m) {
        if (s.channels.count(m.channel_id) == 0) {
          throw TraceError(at, "Message refers to undefined channel " + std::to_string(m.channel_id));
        }
        if (m.log_time < info.index.message_start_time || m.log_time > info.index.message_end_time) {
          throw TraceError(at, "Message log_time " + std::to_string(m.log_time) +
                                   " lies outside its chunk's time range");
        }
        found[m.channel_id].emplace_back(m.log_time, at);
        ++counts[m.channel_id];
        ++report.messages;
      });
      ++report.chunks;
      if (s.indexed && !info.loose) {
        for (const auto& [channel, entries] : found) {
          auto it = info.index.message_index_offsets.find(channel);
          if (it == info.index.message_index_offsets.end()) {
            throw TraceError(info.index.chunk_start_offset,
                             "chunk has messages of channel " + std::to_string(channel) + " but no message index for it");
          }
          auto indexed = read_message_index(*file_, it->second, channel);
          auto sorted = entries;
          std::sort(indexed.begin(), indexed.end());
          std::sort(sorted.begin(), sorted.end());
          if (indexed != sorted) {
            throw TraceError(it->second, "MessageIndex of channel " + std::to_string(channel) +
                                             " does not match the chunk's messages (" +
                                             std::to_string(indexed.size()) + " entries, " +
                                             std::to_string(sorted.size()) + " messages)");
          }
        }
      }
    } catch (const TraceError& e) {
      problem(e.in_file(path_).what());
    }
  }
  if (s.has_statistics && !s.recovered) {
    if (s.statistics.message_count != report.messages) {
      problem("Statistics says " + std::to_string(s.statistics.message_count) + " messages, the chunks hold " +
              std::to_string(report.messages));
    }
    for (const auto& [channel, n] : s.statistics.channel_message_counts) {
      uint64_t got = counts.count(channel) ? counts.at(channel) : 0;
      if (got != n) {
        problem("Statistics says channel " + std::to_string(channel) + " has " + std::to_string(n) +
                " messages, the chunks hold " + std::to_string(got));
      }
    }
  }
  if (s.data_end_offset != 0 && s.data_section_crc != 0 && options_.verify_crc) {
    uint32_t crc = crc32(file_->data, s.data_end_offset);
    if (crc != s.data_section_crc) {
      problem(TraceError(path_, s.data_end_offset, "data section CRC mismatch (" + std::to_string(crc) +
                                                       " vs " + std::to_string(s.data_section_crc) + " in DataEnd)")
                  .what());
    } else {
      report.notes.push_back("data section CRC ok");
    }
  }
  report.notes.push_back(std::to_string(report.chunks) + " chunks and " + std::to_string(report.messages) +
                         " messages read and checked against their CRCs" +
                         (s.indexed ? " and message indexes" : ""));
  return report;
}

}  // namespace ajar::trace
