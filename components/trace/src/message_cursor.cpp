// MessageCursor: messages in log_time order, merged across chunks whose time ranges overlap.
// Chunks are loaded (decompressed) lazily, only when their start time is reached, so memory is a
// few chunks however long the trace; a start time skips whole chunks through the chunk index and
// messages within a chunk through its message index.
#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <exception>
#include <future>
#include <queue>

#include "reader_impl.hpp"
#include "records_io.hpp"

namespace ajar::trace::detail {

std::vector<std::pair<uint64_t, uint64_t>> read_message_index(const MappedFile& file, uint64_t offset,
                                                              uint16_t channel) {
  RecordRef r = read_record(file.data, file.size, offset, 0, "message index");
  if (r.opcode != static_cast<uint8_t>(Opcode::kMessageIndex)) {
    throw TraceError(offset, std::string("the chunk index points to a ") + opcode_name(r.opcode) +
                                 " record (opcode " + hex_byte(r.opcode) + "), not a MessageIndex");
  }
  ByteCursor c(r.content, r.length, offset + kRecordPrefix, "MessageIndex");
  uint16_t got = 0;
  auto entries = parse_message_index(c, got);
  if (got != channel) {
    throw TraceError(offset, "MessageIndex is for channel " + std::to_string(got) +
                                 " but the chunk index lists it for channel " + std::to_string(channel));
  }
  return entries;
}

Message message_at(const ChunkRecords& records, uint64_t offset) {
  try {
    RecordRef r = read_record(records.data, records.size, offset, 0, "message");
    if (r.opcode != static_cast<uint8_t>(Opcode::kMessage)) {
      throw TraceError(offset, std::string("the message index points to a ") + opcode_name(r.opcode) +
                                   " record (opcode " + hex_byte(r.opcode) + "), not a Message");
    }
    ByteCursor c(r.content, r.length, offset + kRecordPrefix, "Message");
    return parse_message(c);
  } catch (const TraceError& e) {
    rethrow_in_records(records, e);
  }
}

class CursorImpl {
 public:
  CursorImpl(const McapReader& reader, const MessageFilter& filter) : reader_(reader), filter_(filter) {
    const TraceSummary& s = reader.summary();
    for (const auto& [id, ch] : s.channels) {
      if (!filter.topics.empty() && filter.topics.count(ch.topic) == 0) continue;
      if (filter.exclude.count(ch.topic)) continue;
      wanted_.insert(id);
    }
    for (const ChunkInfo& c : s.chunks) {
      if (c.index.message_end_time < filter.start_time || c.index.message_start_time > filter.end_time) continue;
      if (!c.loose && !c.index.message_index_offsets.empty()) {
        bool any = false;
        for (const auto& [id, off] : c.index.message_index_offsets) any = any || wanted_.count(id);
        if (!any) continue;
      }
      chunks_.push_back(&c);
    }
  }

  const std::string& path() const { return reader_.path(); }

  bool next(MessageView& out) {
    if (done_) {
      recycle(std::move(done_));
    }
    while (next_chunk_ < chunks_.size() &&
           (heap_.empty() || chunks_[next_chunk_]->index.message_start_time <= heap_.top().log_time)) {
      load(*chunks_[next_chunk_++]);
    }
    if (heap_.empty()) return false;
    Head h = heap_.top();
    heap_.pop();
    Loaded* l = h.chunk;
    const Entry& e = l->entries[l->next++];
    Message m = message_at(l->records, e.offset);
    auto ch = reader_.summary().channels.find(m.channel_id);
    if (ch == reader_.summary().channels.end() || wanted_.count(m.channel_id) == 0) {
      throw TraceError(l->records.chunk_offset, "the message index points to a message of channel " +
                                                    std::to_string(m.channel_id) + ", not of the indexed channel");
    }
    out.channel = &ch->second;
    auto sc = reader_.summary().schemas.find(ch->second.schema_id);
    out.schema = sc == reader_.summary().schemas.end() ? nullptr : &sc->second;
    out.sequence = m.sequence;
    out.log_time = m.log_time;
    out.publish_time = m.publish_time;
    out.data = m.data;
    out.size = m.size;
    if (l->next < l->entries.size()) {
      heap_.push(Head{l->entries[l->next].log_time, l->load_order, l});
    } else {
      done_ = take(l);  // kept alive until the next call: `out.data` may point into it
    }
    return true;
  }

 private:
  struct Entry {
    uint64_t log_time;
    uint64_t offset;
  };
  struct Loaded {
    std::vector<uint8_t> buffer;
    ChunkRecords records;
    std::vector<Entry> entries;
    size_t next = 0;
    uint64_t load_order = 0;
  };
  struct Head {
    uint64_t log_time;
    uint64_t load_order;
    Loaded* chunk;
    bool operator<(const Head& o) const {  // min-heap on (time, order of loading)
      return log_time != o.log_time ? log_time > o.log_time : load_order > o.load_order;
    }
  };

  // The chunk's records, decompressed into a spare buffer, either now or by the prefetch worker.
  struct Prepared {
    std::vector<uint8_t> buffer;
    ChunkRecords records;
  };

  std::vector<uint8_t> spare_buffer() {
    if (spare_buffers_.empty()) return {};
    std::vector<uint8_t> b = std::move(spare_buffers_.back());
    spare_buffers_.pop_back();
    return b;
  }

  // Runs on the worker: no member but the worker's decompressor is touched.
  static Prepared prepare(const McapReader& reader, const ChunkInfo* info, Decompressor* d, std::vector<uint8_t> buf) {
    Prepared p;
    p.buffer = std::move(buf);
    p.records = read_chunk_records(reader.file(), *info, reader.options(), *d, p.buffer);
    if (p.records.in_file && p.records.size > 0) {
      // Page-table entries for the mapped records now, not as page faults in the caller's copy.
      static const uintptr_t page = static_cast<uintptr_t>(::sysconf(_SC_PAGESIZE));
      const auto begin = reinterpret_cast<uintptr_t>(p.records.data) & ~(page - 1);
      const auto end = reinterpret_cast<uintptr_t>(p.records.data) + p.records.size;
      ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_POPULATE_READ);  // best effort (Linux >= 5.14)
    }
    return p;
  }

  void start_prefetch() {
    if (!filter_.prefetch || next_chunk_ >= chunks_.size()) return;
    pending_index_ = next_chunk_;
    pending_ = std::async(std::launch::async, &CursorImpl::prepare, std::cref(reader_), chunks_[next_chunk_],
                          &worker_decompressor_, spare_buffer());
  }

  void load(const ChunkInfo& info) {
    auto l = std::make_unique<Loaded>();
    const size_t index = next_chunk_ - 1;  // load() is called after next_chunk_++
    if (pending_.valid() && pending_index_ == index) {
      Prepared p = pending_.get();  // rethrows the worker's TraceError
      l->buffer = std::move(p.buffer);
      l->records = p.records;
    } else {
      if (pending_.valid()) pending_.wait();
      l->buffer = spare_buffer();
      l->records = read_chunk_records(reader_.file(), info, reader_.options(), decompressor_, l->buffer);
    }
    start_prefetch();
    if (!info.loose && !info.index.message_index_offsets.empty()) {
      for (const auto& [channel, off] : info.index.message_index_offsets) {
        if (!wanted_.count(channel)) continue;
        for (const auto& [t, o] : read_message_index(reader_.file(), off, channel)) {
          if (t >= filter_.start_time && t <= filter_.end_time) l->entries.push_back(Entry{t, o});
        }
      }
    } else {
      const auto& channels = reader_.summary().channels;
      walk_chunk_records(l->records, [&](uint64_t at, const Message& m) {
        if (channels.count(m.channel_id) == 0) {
          throw TraceError(at, "Message refers to channel " + std::to_string(m.channel_id) +
                                   " which no Channel record defines");
        }
        if (wanted_.count(m.channel_id) && m.log_time >= filter_.start_time && m.log_time <= filter_.end_time) {
          l->entries.push_back(Entry{m.log_time, at});
        }
      });
    }
    std::sort(l->entries.begin(), l->entries.end(), [](const Entry& a, const Entry& b) {
      return a.log_time != b.log_time ? a.log_time < b.log_time : a.offset < b.offset;
    });
    l->load_order = load_counter_++;
    if (l->entries.empty()) {
      recycle(std::move(l));
      return;
    }
    heap_.push(Head{l->entries.front().log_time, l->load_order, l.get()});
    live_.push_back(std::move(l));
  }

  std::unique_ptr<Loaded> take(Loaded* l) {
    auto it = std::find_if(live_.begin(), live_.end(), [l](const auto& p) { return p.get() == l; });
    std::unique_ptr<Loaded> owned = std::move(*it);
    live_.erase(it);
    return owned;
  }

  void recycle(std::unique_ptr<Loaded> l) {
    if (spare_buffers_.size() < 4 && l->buffer.capacity() > 0) spare_buffers_.push_back(std::move(l->buffer));
  }

  const McapReader& reader_;
  MessageFilter filter_;
  std::set<uint16_t> wanted_;
  std::vector<const ChunkInfo*> chunks_;
  size_t next_chunk_ = 0;
  uint64_t load_counter_ = 0;
  std::priority_queue<Head> heap_;
  std::vector<std::unique_ptr<Loaded>> live_;
  std::unique_ptr<Loaded> done_;
  std::vector<std::vector<uint8_t>> spare_buffers_;
  Decompressor decompressor_;
  Decompressor worker_decompressor_;  // used only by the prefetch task
  size_t pending_index_ = 0;
  std::future<Prepared> pending_;  // last: its destructor waits for the task, which uses the above
};

}  // namespace ajar::trace::detail

namespace ajar::trace {

MessageCursor::MessageCursor(std::unique_ptr<detail::CursorImpl> impl) : impl_(std::move(impl)) {}
MessageCursor::MessageCursor(MessageCursor&&) noexcept = default;
MessageCursor& MessageCursor::operator=(MessageCursor&&) noexcept = default;
MessageCursor::~MessageCursor() = default;

bool MessageCursor::next(MessageView& out) {
  try {
    return impl_->next(out);
  } catch (const TraceError& e) {
    if (e.file().empty()) throw e.in_file(impl_->path());
    throw;
  }
}

MessageCursor McapReader::messages(const MessageFilter& filter) const {
  return MessageCursor(std::make_unique<detail::CursorImpl>(*this, filter));
}

}  // namespace ajar::trace
