// McapReader: reads MCAP files (https://mcap.dev/spec) written by ajar or any other writer.
//
// - Indexed: the footer and summary give schemas, channels, statistics and chunk indexes, so
//   messages from a start time on are found through the chunk and message indexes, no scan.
// - Recovery: when the footer or summary is missing or damaged (recorder crashed or was killed),
//   the data section is scanned from the start and everything up to the last complete, valid
//   chunk is readable; summary().recovered says so and recovery_note says why and where it
//   stopped. Files without a summary are scanned the same way (not a recovery).
// - Hostile input: every length is checked against the bytes present, sizes against limits, CRCs
//   against the data. Problems are TraceError naming the file and byte offset; nothing allocates
//   more than ReaderOptions::max_chunk_bytes at once.
//
// The file is memory-mapped; message data points into the map or into a decompressed chunk.
// A reader is read-only after construction: several cursors may run at once, one per thread.
#pragma once

#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "ajar/trace/error.hpp"
#include "ajar/trace/mcap_records.hpp"

namespace ajar::trace {

namespace detail {
struct MappedFile;
class CursorImpl;
}  // namespace detail

enum class RecoverMode {
  kNever,     // a missing or broken footer/summary is a TraceError
  kIfNeeded,  // then scan the data section and keep what is complete
};

struct ReaderOptions {
  bool verify_crc = true;                    // chunk and summary CRCs (0 in the file = not stored)
  uint64_t max_chunk_bytes = uint64_t{1} << 30;  // refuse larger uncompressed chunks
  RecoverMode recover = RecoverMode::kIfNeeded;
};

struct ChunkInfo {
  ChunkIndex index;      // from the summary, or made by the scan (then without message indexes)
  bool loose = false;    // a run of Message records outside chunks (other writers do this)
  uint64_t loose_offset = 0;  // file offset and size of that run
  uint64_t loose_size = 0;
};

struct TraceSummary {
  Header header;
  std::map<uint16_t, Schema> schemas;
  std::map<uint16_t, Channel> channels;
  std::vector<ChunkInfo> chunks;  // sorted by message_start_time, then file offset
  Statistics statistics;          // from the summary, or counted by the scan
  bool has_statistics = false;    // the summary had a Statistics record (or the scan counted)
  bool indexed = false;           // chunk indexes from the summary were used
  bool recovered = false;         // footer or summary missing/broken: data read by a scan
  std::string recovery_note;      // why a scan was needed and where it stopped
  uint64_t readable_bytes = 0;    // bytes up to the end of the last complete record used
  uint64_t file_bytes = 0;
  uint64_t data_end_offset = 0;   // offset of the DataEnd record, 0 = not found
  uint32_t data_section_crc = 0;  // from DataEnd, 0 = not stored
};

struct MessageFilter {
  std::set<std::string> topics;   // empty = all topics
  std::set<std::string> exclude;  // topics to leave out
  uint64_t start_time = 0;        // [ns] log_time >= start_time
  uint64_t end_time = std::numeric_limits<uint64_t>::max();  // [ns] log_time <= end_time
  // Prepare the next chunk on a worker thread while the caller handles this one: decompress it
  // (and check its CRC when asked) or, for an uncompressed chunk, fault its pages of the map in.
  // For replay at full speed; results and errors are the same as without.
  bool prefetch = false;
};

struct MessageView {
  const Channel* channel = nullptr;
  const Schema* schema = nullptr;  // nullptr when the channel has none
  uint32_t sequence = 0;
  uint64_t log_time = 0;      // [ns]
  uint64_t publish_time = 0;  // [ns]
  const uint8_t* data = nullptr;  // valid until the next call to next()
  uint64_t size = 0;
};

class McapReader;

// Messages in log_time order (ties in file order), merged across overlapping chunks.
class MessageCursor {
 public:
  MessageCursor(MessageCursor&&) noexcept;
  MessageCursor& operator=(MessageCursor&&) noexcept;
  ~MessageCursor();
  // Fills `out` and returns true, or returns false at the end. Throws TraceError on bad data.
  bool next(MessageView& out);

 private:
  friend class McapReader;
  explicit MessageCursor(std::unique_ptr<detail::CursorImpl> impl);
  std::unique_ptr<detail::CursorImpl> impl_;
};

struct CheckReport {
  bool ok = true;                     // no problem found in what is readable
  std::vector<std::string> problems;  // each names a byte offset
  std::vector<std::string> notes;     // what was checked, what was recovered
  uint64_t chunks = 0;
  uint64_t messages = 0;
};

class McapReader {
 public:
  // Opens and indexes `path`. Throws TraceError (with file and offset) when it cannot be read at
  // all (bad magic, no header) or, with RecoverMode::kNever, when the summary is unusable.
  explicit McapReader(const std::string& path, ReaderOptions options = {});
  // Reads a trace held in memory; `data` must outlive the reader. `name` is used in errors.
  McapReader(const uint8_t* data, uint64_t size, const std::string& name, ReaderOptions options = {});
  ~McapReader();
  McapReader(const McapReader&) = delete;
  McapReader& operator=(const McapReader&) = delete;

  const TraceSummary& summary() const { return summary_; }
  const std::string& path() const { return path_; }
  const ReaderOptions& options() const { return options_; }
  MessageCursor messages(const MessageFilter& filter = {}) const;
  // Reads every chunk and compares it with the indexes, statistics and CRCs.
  CheckReport check() const;

  // Internals shared with the cursor.
  const detail::MappedFile& file() const { return *file_; }

 private:
  void open();
  void open_indexed();
  std::string path_;
  ReaderOptions options_;
  std::unique_ptr<detail::MappedFile> file_;
  TraceSummary summary_;
};

}  // namespace ajar::trace
