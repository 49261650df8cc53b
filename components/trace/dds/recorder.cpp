#include "ajar/trace/recorder.hpp"

#include <thread>

#include "ajar/trace/error.hpp"
#include "ajar/trace/raw_reader.hpp"
#include "ajar/trace/schemas.hpp"
#include "ajar/trace/topic_names.hpp"

namespace ajar::trace {

OfferedQos offered_qos_of(const runtime::EndpointInfo& w) {
  OfferedQos q;
  q.reliable = w.reliability == "RELIABLE";
  q.transient_local = w.durability == "TRANSIENT_LOCAL" || w.durability == "TRANSIENT" || w.durability == "PERSISTENT";
  q.deadline_s = w.deadline_s;
  q.liveliness = w.liveliness == "MANUAL_BY_PARTICIPANT" ? OfferedQos::Liveliness::kManualByParticipant
               : w.liveliness == "MANUAL_BY_TOPIC" ? OfferedQos::Liveliness::kManualByTopic
               : OfferedQos::Liveliness::kAutomatic;
  q.lease_s = w.lease_s;
  q.exclusive = w.ownership == "EXCLUSIVE";
  q.strength = w.ownership_strength;
  q.data_sharing = w.data_sharing;
  return q;
}

// A channel's reader: the shared raw reader (raw_reader.hpp), its samples written to the channel.
class Recorder::Subscription {
 public:
  std::unique_ptr<RawTopicReader> reader;
  void stop() {
    if (reader) reader->stop();
  }
};

Recorder::Recorder(runtime::Participant& participant, const runtime::GraphMonitor& graph, RecordOptions options)
    : participant_(participant), graph_(graph), options_(std::move(options)) {
  for (const auto& t : options_.topics) topics_.insert(normalize_topic(t));
  for (const auto& t : options_.exclude) exclude_.insert(normalize_topic(t));
  writer_ = std::make_unique<McapWriter>(options_.output, options_.writer);
}

Recorder::~Recorder() {
  try {
    close();
  } catch (...) {
  }
}

bool Recorder::wants(const std::string& wire) const {
  const std::string name = channel_topic_from_wire(wire);
  if (exclude_.count(name)) return false;
  if (!topics_.empty()) return topics_.count(name) > 0;
  return options_.all && !is_internal_topic(wire);
}

size_t Recorder::poll() {
  if (closed_) return 0;
  std::map<std::string, std::vector<runtime::EndpointInfo>> writers;
  for (const runtime::EndpointInfo& e : graph_.endpoints()) {
    if (!e.is_writer || subscriptions_.count(e.topic) || !wants(e.topic)) continue;
    writers[e.topic].push_back(e);
  }
  size_t added = 0;
  for (const auto& [wire, list] : writers) {
    std::vector<runtime::EndpointInfo> same_type;
    for (const auto& w : list) if (w.type == list.front().type) same_type.push_back(w);
    subscribe(wire, list.front().type, same_type);
    ++added;
  }
  return added;
}

void Recorder::poll_until(const std::atomic<bool>& stop, std::chrono::milliseconds period) {
  while (!stop.load() && !closed_.load()) {
    poll();
    std::this_thread::sleep_for(period);  // discovery has no "new writer" wait: poll its table
  }
}

void Recorder::subscribe(const std::string& wire, const std::string& type,
                         const std::vector<runtime::EndpointInfo>& writers) {
  // Schema: the self-contained IDL when ajar knows the type.
  std::string schema_name;
  std::string schema_text;
  if (const KnownSchema* k = find_known_schema(type)) {
    schema_name = k->idl_name;
    schema_text = k->idl;
  }
  std::vector<OfferedQos> offered;
  for (const auto& w : writers) offered.push_back(offered_qos_of(w));

  uint16_t channel = 0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    uint16_t schema_id = schema_text.empty() ? 0 : writer_->add_schema(schema_name, "omgidl", schema_text);
    channel = writer_->add_channel(channel_topic_from_wire(wire), "cdr", schema_id,
                                   {{"offered_qos_profiles", qos_to_yaml(offered)},
                                    {"dds_type", type},
                                    {"dds_topic", wire}});
    stats_.channels += 1;
  }

  auto s = std::make_unique<Subscription>();
  s->reader = std::make_unique<RawTopicReader>(
      participant_, wire, type, writers, [this, channel](const uint8_t* data, size_t size, const RawSampleInfo& i) {
        on_sample(channel, data, size, i.reception_ns, i.source_ns, i.sequence);
      });
  subscriptions_[wire] = std::move(s);
}

void Recorder::on_sample(uint16_t channel, const uint8_t* data, size_t size, uint64_t log_time,
                         uint64_t publish_time, uint32_t sequence) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (closed_) return;
  writer_->write(channel, sequence, log_time, publish_time, data, size);
  ++stats_.messages;
  stats_.bytes += size;
}

std::vector<std::string> Recorder::subscribed() const {
  std::vector<std::string> out;
  for (const auto& [wire, s] : subscriptions_) out.push_back(channel_topic_from_wire(wire));
  return out;
}

size_t Recorder::matched(const std::string& topic) const {
  auto it = subscriptions_.find(wire_topic_from_name(normalize_topic(topic)));
  return it == subscriptions_.end() || !it->second->reader ? 0 : it->second->reader->matched();
}

RecordStats Recorder::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stats_;
}

void Recorder::close() {
  if (closed_.exchange(true)) return;
  for (auto& [wire, s] : subscriptions_) s->stop();  // no callback runs after this
  std::lock_guard<std::mutex> lock(mutex_);
  writer_->close();
  stats_.file_bytes = writer_->stats().file_bytes;
}

}  // namespace ajar::trace
