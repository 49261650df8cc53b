#include "ajar/trace/mcap_writer.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "ajar/trace/crc32.hpp"
#include "ajar/trace/error.hpp"
#include "compression.hpp"
#include "records_io.hpp"

namespace ajar::trace {

using detail::ByteWriter;

McapWriter::McapWriter(const std::string& path, WriterOptions options)
    : path_(path), options_(std::move(options)) {
  file_ = std::fopen(path.c_str(), "wb");
  if (!file_) {
    throw TraceError("cannot create trace file '" + path + "': " + std::strerror(errno));
  }
  std::setvbuf(file_, nullptr, _IOFBF, 1 << 20);
  compressor_ = std::make_unique<detail::Compressor>(options_.compression, options_.compression_level);
  chunk_records_.reserve(options_.chunk_size + (1 << 16));
  put(kMagic, sizeof(kMagic));
  scratch_.clear();
  ByteWriter w(scratch_);
  detail::write_header(w, Header{options_.profile, options_.library});
  put(scratch_.data(), scratch_.size());
}

McapWriter::~McapWriter() {
  try {
    close();
  } catch (...) {
  }
  if (file_) std::fclose(file_);
}

void McapWriter::put(const void* data, size_t n) {
  if (n == 0) return;
  if (std::fwrite(data, 1, n, file_) != n) {
    throw TraceError(offset_, "cannot write trace file '" + path_ + "': " + std::strerror(errno));
  }
  if (options_.data_section_crc) data_crc_ = crc32_update(data_crc_, data, n);
  offset_ += n;
}

uint16_t McapWriter::add_schema(const std::string& name, const std::string& encoding,
                                const std::string& data) {
  for (const Schema& s : schemas_) {
    if (s.name == name && s.encoding == encoding && s.data == data) return s.id;
  }
  if (schemas_.size() >= 0xFFFE) throw TraceError("too many schemas for one MCAP file (65534)");
  Schema s{static_cast<uint16_t>(schemas_.size() + 1), name, encoding, data};
  ByteWriter w(chunk_records_);
  detail::write_schema(w, s);  // in the chunk, before any message that needs it
  schemas_.push_back(std::move(s));
  return schemas_.back().id;
}

uint16_t McapWriter::add_channel(const std::string& topic, const std::string& message_encoding,
                                 uint16_t schema_id,
                                 const std::map<std::string, std::string>& metadata) {
  if (schema_id > schemas_.size()) {
    throw TraceError("channel '" + topic + "' refers to schema " + std::to_string(schema_id) +
                     " which was not added");
  }
  if (channels_.size() >= 0xFFFF) throw TraceError("too many channels for one MCAP file (65535)");
  Channel c{static_cast<uint16_t>(channels_.size()), schema_id, topic, message_encoding, metadata};
  ByteWriter w(chunk_records_);
  detail::write_channel(w, c);
  channels_.push_back(std::move(c));
  statistics_.channel_message_counts[channels_.back().id] = 0;
  return channels_.back().id;
}

void McapWriter::write(uint16_t channel_id, uint32_t sequence, uint64_t log_time,
                       uint64_t publish_time, const uint8_t* data, uint64_t size) {
  if (closed_) throw TraceError("write to trace '" + path_ + "' after close()");
  if (channel_id >= channels_.size()) {
    throw TraceError("write to channel " + std::to_string(channel_id) + " which was not added");
  }
  uint64_t offset_in_chunk = chunk_records_.size();
  ByteWriter w(chunk_records_);
  detail::write_message(w, channel_id, sequence, log_time, publish_time, data, size);
  chunk_message_index_[channel_id].emplace_back(log_time, offset_in_chunk);
  if (!chunk_has_messages_) {
    chunk_start_time_ = chunk_end_time_ = log_time;
    chunk_has_messages_ = true;
  } else {
    chunk_start_time_ = std::min(chunk_start_time_, log_time);
    chunk_end_time_ = std::max(chunk_end_time_, log_time);
  }
  if (statistics_.message_count == 0) {
    statistics_.message_start_time = statistics_.message_end_time = log_time;
  } else {
    statistics_.message_start_time = std::min(statistics_.message_start_time, log_time);
    statistics_.message_end_time = std::max(statistics_.message_end_time, log_time);
  }
  ++statistics_.message_count;
  ++statistics_.channel_message_counts[channel_id];
  ++stats_.messages;
  stats_.message_bytes += size;
  if (chunk_records_.size() >= options_.chunk_size) flush_chunk();
}

void McapWriter::flush_chunk() {
  if (chunk_records_.empty()) return;
  const uint32_t crc = crc32(chunk_records_.data(), chunk_records_.size());
  compressor_->compress(chunk_records_.data(), chunk_records_.size(), compressed_);
  // Compression that does not pay (already compressed or random data) is stored plain.
  std::string compression = compression_name(compressor_->kind());
  const uint8_t* records = compressed_.data();
  uint64_t records_size = compressed_.size();
  if (!compression.empty() && records_size >= chunk_records_.size()) {
    compression.clear();
    records = chunk_records_.data();
    records_size = chunk_records_.size();
  }

  ChunkIndex ci;
  ci.message_start_time = chunk_has_messages_ ? chunk_start_time_ : 0;
  ci.message_end_time = chunk_has_messages_ ? chunk_end_time_ : 0;
  ci.chunk_start_offset = offset_;
  ci.compression = compression;
  ci.compressed_size = records_size;
  ci.uncompressed_size = chunk_records_.size();

  scratch_.clear();
  ByteWriter w(scratch_);
  w.u8(static_cast<uint8_t>(Opcode::kChunk));
  const uint64_t content = 8 + 8 + 8 + 4 + 4 + compression.size() + 8 + records_size;
  w.u64(content);
  w.u64(ci.message_start_time);
  w.u64(ci.message_end_time);
  w.u64(ci.uncompressed_size);
  w.u32(crc);
  w.str(compression);
  w.u64(records_size);
  put(scratch_.data(), scratch_.size());
  put(records, records_size);
  ci.chunk_length = kRecordPrefix + content;

  scratch_.clear();
  const uint64_t index_start = offset_;
  for (const auto& [channel, entries] : chunk_message_index_) {
    ci.message_index_offsets[channel] = index_start + scratch_.size();
    ByteWriter iw(scratch_);
    detail::write_message_index(iw, channel, entries);
  }
  put(scratch_.data(), scratch_.size());
  ci.message_index_length = scratch_.size();
  if (options_.flush_each_chunk) std::fflush(file_);

  ++statistics_.chunk_count;
  ++stats_.chunks;
  stats_.uncompressed_bytes += chunk_records_.size();
  stats_.compressed_bytes += records_size;
  chunk_indexes_.push_back(std::move(ci));
  chunk_records_.clear();
  chunk_message_index_.clear();
  chunk_has_messages_ = false;
}

void McapWriter::close() {
  if (closed_ || !file_) return;
  closed_ = true;
  flush_chunk();
  scratch_.clear();
  {
    ByteWriter w(scratch_);
    detail::write_data_end(w, options_.data_section_crc ? data_crc_ : 0);  // CRC of magic, header, data records
  }
  put(scratch_.data(), scratch_.size());

  // Summary, grouped by opcode; then one Summary Offset per group.
  const uint64_t summary_start = offset_;
  std::vector<uint8_t> summary;
  ByteWriter w(summary);
  struct Group { uint8_t op; uint64_t start; uint64_t length; };
  std::vector<Group> groups;
  auto group = [&](Opcode op, auto&& body) {
    size_t before = summary.size();
    body();
    if (summary.size() > before) {
      groups.push_back({static_cast<uint8_t>(op), summary_start + before, summary.size() - before});
    }
  };
  group(Opcode::kSchema, [&] { for (const Schema& s : schemas_) detail::write_schema(w, s); });
  group(Opcode::kChannel, [&] { for (const Channel& c : channels_) detail::write_channel(w, c); });
  statistics_.schema_count = static_cast<uint16_t>(schemas_.size());
  statistics_.channel_count = static_cast<uint32_t>(channels_.size());
  group(Opcode::kStatistics, [&] { detail::write_statistics(w, statistics_); });
  group(Opcode::kChunkIndex, [&] { for (const ChunkIndex& ci : chunk_indexes_) detail::write_chunk_index(w, ci); });
  const uint64_t summary_offset_start = summary_start + summary.size();
  for (const Group& g : groups) detail::write_summary_offset(w, g.op, g.start, g.length);

  // Footer; its CRC covers the summary, the summary offsets and the footer up to the CRC field.
  w.u8(static_cast<uint8_t>(Opcode::kFooter));
  w.u64(20);
  w.u64(summary_start);
  w.u64(summary_offset_start);
  w.u32(crc32(summary.data(), summary.size()));
  put(summary.data(), summary.size());
  put(kMagic, sizeof(kMagic));
  stats_.file_bytes = offset_;
  if (std::fflush(file_) != 0) {
    throw TraceError("cannot flush trace file '" + path_ + "': " + std::strerror(errno));
  }
}

}  // namespace ajar::trace
