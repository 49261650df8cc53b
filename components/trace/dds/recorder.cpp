#include "ajar/trace/recorder.hpp"

#include <thread>

#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include "ajar/trace/error.hpp"
#include "ajar/trace/idl.hpp"
#include "ajar/trace/raw_type.hpp"
#include "ajar/trace/schemas.hpp"
#include "ajar/trace/topic_names.hpp"

namespace ajar::trace {

namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

namespace {

uint64_t to_ns(const eprosima::fastrtps::rtps::Time_t& t) {
  if (t.seconds() < 0) return 0;
  return static_cast<uint64_t>(t.seconds()) * 1000000000ull + t.nanosec();
}

// DDS and ROS 2 bookkeeping topics: not data, and their types are not ours to decode.
bool is_internal(const std::string& wire) {
  return wire == "ros_discovery_info" || wire.rfind("rq/", 0) == 0 || wire.rfind("rr/", 0) == 0 ||
         wire.rfind("fastdds_statistics", 0) == 0 || wire.rfind("_fastdds", 0) == 0;
}

// Registers RawPayloadType under `type` on the participant (once); the max sample size comes
// from the schema when the type is known and bounded.
void register_raw_type(dds::DomainParticipant* p, const std::string& type, uint32_t max_size) {
  dds::TypeSupport existing = p->find_type(type);
  if (!existing.empty()) {
    if (dynamic_cast<RawPayloadType*>(existing.get()) == nullptr) {
      throw TraceError("type '" + type + "' is registered as a compiled type on this participant; "
                       "record and play need a participant of their own");
    }
    return;
  }
  dds::TypeSupport support(new RawPayloadType(type, max_size));
  if (support.register_type(p) != ReturnCode_t::RETCODE_OK) throw TraceError("cannot register type '" + type + "'");
}

}  // namespace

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

class Recorder::Subscription : public dds::DataReaderListener {
 public:
  Subscription(Recorder& owner, uint16_t channel) : owner_(owner), channel_(channel) {}
  ~Subscription() override { stop(); }
  void stop() {
    if (reader_ && subscriber_) {
      reader_->set_listener(nullptr);
      subscriber_->delete_datareader(reader_);
    }
    reader_ = nullptr;
  }
  void on_data_available(dds::DataReader* reader) override {
    // One sample buffer per reader, reused: a fresh 1.5 MB Kinect frame per call would page-fault.
    RawSample& sample = sample_;
    dds::SampleInfo info;
    while (reader->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      owner_.on_sample(channel_, sample.owned.data(), sample.owned.size(), to_ns(info.reception_timestamp),
                       to_ns(info.source_timestamp), info.sample_identity.sequence_number().low);
    }
  }
  void on_subscription_matched(dds::DataReader*, const dds::SubscriptionMatchedStatus& s) override {
    matched_ = s.current_count < 0 ? 0 : static_cast<size_t>(s.current_count);
  }
  Recorder& owner_;
  uint16_t channel_;
  dds::DataReader* reader_ = nullptr;
  dds::Subscriber* subscriber_ = nullptr;
  std::atomic<size_t> matched_{0};
  RawSample sample_;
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
  return options_.all && !is_internal(wire);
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
  uint32_t max_size = 0;
  std::string schema_name;
  std::string schema_text;
  if (const KnownSchema* k = find_known_schema(type)) {
    schema_name = k->idl_name;
    schema_text = k->idl;
    int64_t m = idl::max_cdr_size(idl::parse(schema_text), schema_name);
    if (m > 0 && m < (int64_t{1} << 31)) max_size = static_cast<uint32_t>(m + 4);
  }
  std::vector<OfferedQos> offered;
  bool all_reliable = true;
  bool all_transient = true;
  bool exclusive = false;
  for (const auto& w : writers) {
    offered.push_back(offered_qos_of(w));
    all_reliable = all_reliable && offered.back().reliable;
    all_transient = all_transient && offered.back().transient_local;
    exclusive = exclusive || offered.back().exclusive;
  }

  register_raw_type(participant_.raw(), type, max_size);
  dds::Topic* topic = participant_.topic(wire, type);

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

  dds::Subscriber* sub = participant_.subscriber();
  dds::DataReaderQos q = sub->get_default_datareader_qos();
  q.reliability().kind = all_reliable ? dds::RELIABLE_RELIABILITY_QOS : dds::BEST_EFFORT_RELIABILITY_QOS;
  q.durability().kind = all_transient ? dds::TRANSIENT_LOCAL_DURABILITY_QOS : dds::VOLATILE_DURABILITY_QOS;
  q.ownership().kind = exclusive ? dds::EXCLUSIVE_OWNERSHIP_QOS : dds::SHARED_OWNERSHIP_QOS;
  const int depth = max_size > 256 * 1024 ? 16 : 1000;
  q.history().kind = dds::KEEP_LAST_HISTORY_QOS;
  q.history().depth = depth;
  q.resource_limits().max_samples = depth;
  q.resource_limits().max_instances = 1;
  q.resource_limits().max_samples_per_instance = depth;
  q.resource_limits().allocated_samples = std::min(depth, 100);

  auto s = std::make_unique<Subscription>(*this, channel);
  s->subscriber_ = sub;
  s->reader_ = sub->create_datareader(topic, q, s.get(), dds::StatusMask::data_available() << dds::StatusMask::subscription_matched());
  if (s->reader_ == nullptr) throw TraceError("cannot create a reader on '" + wire + "' of type " + type);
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
  return it == subscriptions_.end() ? 0 : it->second->matched_.load();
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
