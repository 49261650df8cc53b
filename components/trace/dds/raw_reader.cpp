#include "ajar/trace/raw_reader.hpp"

#include <algorithm>

#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include "ajar/trace/error.hpp"
#include "ajar/trace/idl.hpp"
#include "ajar/trace/recorder.hpp"
#include "ajar/trace/schemas.hpp"

namespace ajar::trace {

namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

namespace {
uint64_t to_ns(const eprosima::fastrtps::rtps::Time_t& t) {
  if (t.seconds() < 0) return 0;
  return static_cast<uint64_t>(t.seconds()) * 1000000000ull + t.nanosec();
}
}  // namespace

void register_raw_type(dds::DomainParticipant* p, const std::string& type, uint32_t max_size) {
  dds::TypeSupport existing = p->find_type(type);
  if (!existing.empty()) {
    if (dynamic_cast<RawPayloadType*>(existing.get()) == nullptr) {
      throw TraceError("type '" + type + "' is registered as a compiled type on this participant; "
                       "raw samples need a participant of their own");
    }
    return;
  }
  dds::TypeSupport support(new RawPayloadType(type, max_size));
  if (support.register_type(p) != ReturnCode_t::RETCODE_OK) throw TraceError("cannot register type '" + type + "'");
}

uint32_t max_serialized_size(const std::string& type) {
  const KnownSchema* k = find_known_schema(type);
  if (k == nullptr) return 0;
  int64_t m = idl::max_cdr_size(idl::parse(k->idl), k->idl_name);
  return m > 0 && m < (int64_t{1} << 31) ? static_cast<uint32_t>(m + 4) : 0;
}

RawTopicReader::RawTopicReader(runtime::Participant& participant, const std::string& wire, const std::string& type,
                               const std::vector<runtime::EndpointInfo>& writers, Callback callback)
    : wire_(wire), type_(type), callback_(std::move(callback)) {
  const uint32_t max_size = max_serialized_size(type);
  bool all_reliable = !writers.empty();
  bool all_transient = !writers.empty();
  bool exclusive = false;
  for (const auto& w : writers) {
    const OfferedQos q = offered_qos_of(w);
    all_reliable = all_reliable && q.reliable;
    all_transient = all_transient && q.transient_local;
    exclusive = exclusive || q.exclusive;
  }
  register_raw_type(participant.raw(), type, max_size);
  dds::Topic* topic = participant.topic(wire, type);
  subscriber_ = participant.subscriber();
  dds::DataReaderQos q = subscriber_->get_default_datareader_qos();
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
  reader_ = subscriber_->create_datareader(topic, q, this,
                                           dds::StatusMask::data_available() << dds::StatusMask::subscription_matched());
  if (reader_ == nullptr) throw TraceError("cannot create a reader on '" + wire + "' of type " + type);
}

RawTopicReader::~RawTopicReader() { stop(); }

void RawTopicReader::stop() {
  if (reader_ != nullptr && subscriber_ != nullptr) {
    reader_->set_listener(nullptr);
    subscriber_->delete_datareader(reader_);
  }
  reader_ = nullptr;
}

void RawTopicReader::on_data_available(dds::DataReader* reader) {
  dds::SampleInfo info;
  while (reader->take_next_sample(&sample_, &info) == ReturnCode_t::RETCODE_OK) {
    if (!info.valid_data) continue;
    RawSampleInfo i;
    i.reception_ns = to_ns(info.reception_timestamp);
    i.source_ns = to_ns(info.source_timestamp);
    i.sequence = info.sample_identity.sequence_number().low;
    callback_(sample_.owned.data(), sample_.owned.size(), i);
  }
}

void RawTopicReader::on_subscription_matched(dds::DataReader*, const dds::SubscriptionMatchedStatus& s) {
  matched_ = s.current_count < 0 ? 0 : static_cast<size_t>(s.current_count);
}

}  // namespace ajar::trace
