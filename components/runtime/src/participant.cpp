#include "ajar/runtime/participant.hpp"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/qos/PublisherQos.hpp>
#include <fastdds/dds/subscriber/qos/SubscriberQos.hpp>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <set>
#include <stdexcept>

#include "ajar/runtime/log.hpp"
#include "participant_network.hpp"

namespace ajar::msgs { void register_all_type_objects(); }

namespace ajar::runtime {

using eprosima::fastrtps::types::ReturnCode_t;

std::string wire_topic_name(const std::string& name) {
  if (name.rfind("rt/", 0) == 0) return name;
  return "rt/" + (name.rfind('/', 0) == 0 ? name.substr(1) : name);
}

std::string qos_policy_name(uint32_t id) {
  switch (id) {
    case dds::DURABILITY_QOS_POLICY_ID: return "DURABILITY";
    case dds::PRESENTATION_QOS_POLICY_ID: return "PRESENTATION";
    case dds::DEADLINE_QOS_POLICY_ID: return "DEADLINE";
    case dds::LATENCYBUDGET_QOS_POLICY_ID: return "LATENCY_BUDGET";
    case dds::OWNERSHIP_QOS_POLICY_ID: return "OWNERSHIP";
    case dds::LIVELINESS_QOS_POLICY_ID: return "LIVELINESS";
    case dds::PARTITION_QOS_POLICY_ID: return "PARTITION";
    case dds::RELIABILITY_QOS_POLICY_ID: return "RELIABILITY";
    case dds::DESTINATIONORDER_QOS_POLICY_ID: return "DESTINATION_ORDER";
    case dds::DATAREPRESENTATION_QOS_POLICY_ID: return "DATA_REPRESENTATION";
    case dds::DISABLEPOSITIVEACKS_QOS_POLICY_ID: return "DISABLE_POSITIVE_ACKS";
    default: return "policy #" + std::to_string(id);
  }
}

bool EndpointStatus::wait_for_matched(size_t count, std::chrono::milliseconds timeout) const {
  std::unique_lock<std::mutex> lock(mutex_);
  return cv_.wait_for(lock, timeout, [&] { return matched_.load() >= count; });
}

void EndpointStatus::set_matched(int current) {
  std::lock_guard<std::mutex> lock(mutex_);
  matched_ = current < 0 ? 0 : static_cast<size_t>(current);
  cv_.notify_all();
}

namespace {

Guid to_guid(const eprosima::fastrtps::rtps::GUID_t& g) {
  Guid out{};
  std::memcpy(out.data(), g.guidPrefix.value, 12);
  std::memcpy(out.data() + 12, g.entityId.value, 4);
  return out;
}

Guid to_guid(const dds::InstanceHandle_t& h) { return to_guid(eprosima::fastrtps::rtps::iHandle2GUID(h)); }

}  // namespace

bool operator==(const WriterProgress& a, const WriterProgress& b) {
  return a.written == b.written && a.guid == b.guid && a.ownership_strength == b.ownership_strength &&
         a.matched_readers == b.matched_readers && a.topic == b.topic;
}
bool operator==(const ReaderProgress& a, const ReaderProgress& b) {
  return a.guid == b.guid && a.matched_writers == b.matched_writers && a.topic == b.topic;
}
bool operator==(const ComponentProgress& a, const ComponentProgress& b) {
  return a.active == b.active && a.next_wake_ns == b.next_wake_ns && a.busy == b.busy &&
         a.component == b.component && a.endpoints.writers == b.endpoints.writers &&
         a.endpoints.readers == b.endpoints.readers;
}

void WriterBase::on_publication_matched(dds::DataWriter*, const dds::PublicationMatchedStatus& s) {
  {
    std::lock_guard<std::mutex> lock(progress_mutex_);
    const Guid reader = to_guid(s.last_subscription_handle);
    if (s.current_count_change > 0) {
      matched_readers_[reader] = written_.load();
    } else if (s.current_count_change < 0) {
      matched_readers_.erase(reader);
    }
  }
  set_matched(s.current_count);
  if (participant_ != nullptr) participant_->notify_progress(false);
}

bool WriterBase::write_stamped(void* sample) {
  if (participant_ == nullptr || !participant_->sim_stamped()) return writer_->write(sample);
  const int64_t ns = participant_->sim_now();
  eprosima::fastrtps::Time_t stamp(static_cast<int32_t>(ns / 1000000000), static_cast<uint32_t>(ns % 1000000000));
  return writer_->write_w_timestamp(sample, dds::HANDLE_NIL, stamp) == ReturnCode_t::RETCODE_OK;
}

bool WriterBase::set_ownership_strength(uint32_t strength) {
  if (strength_.load() == kSharedOwnership) return false;
  dds::DataWriterQos q = writer_->get_qos();
  q.ownership_strength().value = strength;
  if (writer_->set_qos(q) != ReturnCode_t::RETCODE_OK) return false;
  strength_ = strength;
  if (participant_ != nullptr) participant_->notify_progress(false);
  return true;
}

WriterProgress WriterBase::progress() const {
  WriterProgress p;
  p.topic = topic_;
  p.guid = guid_;
  p.ownership_strength = strength_.load();
  std::lock_guard<std::mutex> lock(progress_mutex_);
  p.written = written_.load();
  p.matched_readers.assign(matched_readers_.begin(), matched_readers_.end());
  return p;
}

void WriterBase::on_offered_incompatible_qos(dds::DataWriter*, const dds::OfferedIncompatibleQosStatus& s) {
  ++incompatible_;
  log_->error("incompatible QoS on '{}': a reader requests a {} this writer does not offer "
              "(check the qos_profile of both ends in the deployment)",
              topic_, qos_policy_name(s.last_policy_id));
}

void WriterBase::on_offered_deadline_missed(dds::DataWriter*, const dds::OfferedDeadlineMissedStatus& s) {
  log_->debug("offered deadline missed on '{}' ({} in all)", topic_, s.total_count);
}

void WriterBase::on_liveliness_lost(dds::DataWriter*, const dds::LivelinessLostStatus& s) {
  log_->warn("liveliness lost on '{}' ({} in all)", topic_, s.total_count);
}

WriterBase::~WriterBase() {
  if (participant_ != nullptr) participant_->forget(this);
  if (writer_ != nullptr && owner_ != nullptr) {
    writer_->set_listener(nullptr);
    owner_->delete_datawriter(writer_);
  }
}

ReaderBase::~ReaderBase() {
  if (participant_ != nullptr) participant_->forget(this);
  if (reader_ != nullptr && owner_ != nullptr) {
    reader_->set_listener(nullptr);
    owner_->delete_datareader(reader_);
  }
}

void ReaderBase::on_deadline_missed(std::function<void()> fn) {
  std::lock_guard<std::mutex> lock(callbacks_mutex_);
  deadline_fn_ = std::move(fn);
}

void ReaderBase::on_liveliness_changed(std::function<void(bool)> fn) {
  std::lock_guard<std::mutex> lock(callbacks_mutex_);
  liveliness_fn_ = std::move(fn);
}

void ReaderBase::on_subscription_matched(dds::DataReader*, const dds::SubscriptionMatchedStatus& s) {
  {
    std::lock_guard<std::mutex> lock(progress_mutex_);
    const Guid writer = to_guid(s.last_publication_handle);
    if (s.current_count_change > 0) {
      matched_writers_.emplace(writer, 0);  // a sample taken before the match (raced) is kept
    } else if (s.current_count_change < 0) {
      matched_writers_.erase(writer);
    }
  }
  set_matched(s.current_count);
  notify_progress(false);
}

void ReaderBase::note_taken(const dds::SampleInfo& info) {
  const Guid writer = to_guid(info.sample_identity.writer_guid());
  const uint64_t seq = info.sample_identity.sequence_number().to64long();
  std::lock_guard<std::mutex> lock(progress_mutex_);
  uint64_t& taken = matched_writers_[writer];
  taken = std::max(taken, seq);
}

// Stamps below this are sim time (31 years of it); above, a writer on wall time (dates).
constexpr int64_t kSimStampLimitNs = 1000000000LL * 1000000000LL;

bool ReaderBase::hold(const dds::SampleInfo& info) const {
  if (exempt_ || participant_ == nullptr || !participant_->sim_stamped()) return false;
  const int64_t s = static_cast<int64_t>(info.source_timestamp.seconds()) * 1000000000LL + info.source_timestamp.nanosec();
  if (s < 0 || s >= kSimStampLimitNs) return false;
  return s >= participant_->next_step();
}

void ReaderBase::notify_progress(bool after_callbacks) {
  if (participant_ != nullptr) participant_->notify_progress(after_callbacks);
}

ReaderProgress ReaderBase::progress() const {
  ReaderProgress p;
  p.topic = topic_;
  p.guid = guid_;
  std::lock_guard<std::mutex> lock(progress_mutex_);
  p.matched_writers.assign(matched_writers_.begin(), matched_writers_.end());
  return p;
}

void ReaderBase::on_requested_incompatible_qos(dds::DataReader*, const dds::RequestedIncompatibleQosStatus& s) {
  ++incompatible_;
  log_->error("incompatible QoS on '{}': this reader requests a {} no writer offers "
              "(check the qos_profile of both ends in the deployment)",
              topic_, qos_policy_name(s.last_policy_id));
}

void ReaderBase::on_requested_deadline_missed(dds::DataReader*, const dds::RequestedDeadlineMissedStatus&) {
  std::function<void()> fn;
  {
    std::lock_guard<std::mutex> lock(callbacks_mutex_);
    fn = deadline_fn_;
  }
  if (fn && gate_open()) fn();
}

void ReaderBase::on_liveliness_changed(dds::DataReader*, const dds::LivelinessChangedStatus& s) {
  alive_ = s.alive_count < 0 ? 0 : static_cast<size_t>(s.alive_count);
  std::function<void(bool)> fn;
  {
    std::lock_guard<std::mutex> lock(callbacks_mutex_);
    fn = liveliness_fn_;
  }
  if (!fn || !gate_open()) return;
  if (s.alive_count == 0 && s.alive_count_change < 0) fn(true);
  if (s.alive_count_change > 0) fn(false);
}

namespace {
// A process that makes several participants from one file (`ajar eval`, a trial per deployment;
// tests) loads it once: Fast DDS logs an "Error adding profile" for every profile of a file
// loaded again (28 lines per trial of `ajar eval` with ajar_qos.xml), though nothing is wrong.
bool load_profiles_once(dds::DomainParticipantFactory& factory, const std::string& file) {
  static std::mutex mutex;
  static std::set<std::string> loaded;
  std::error_code ec;
  const std::filesystem::path canonical = std::filesystem::weakly_canonical(file, ec);
  const std::string key = ec ? file : canonical.string();
  std::lock_guard<std::mutex> lock(mutex);
  if (loaded.count(key)) return true;
  if (factory.load_XML_profiles_file(file) != ReturnCode_t::RETCODE_OK) return false;
  loaded.insert(key);
  return true;
}
}  // namespace

// With DDS-Security, Fast DDS's access control refuses an endpoint its permissions do not grant
// (and logs "topic not found in allow rule"): say so next to the QoS question.
namespace {
std::string security_hint(const NetworkPlan& network, const std::string& action) {
  if (!network.security.enabled()) return "";
  return " Or DDS-Security: identity '" + network.security.identity + "' may not " + action +
         " it (its permissions.p7s; deployments/secure/topics.txt, make_keys.sh)";
}
}  // namespace

Participant::Participant(const ParticipantOptions& options)
    : network_(options.network), ownership_strength_(options.ownership_strength), log_(logger(options.name)), domain_id_(options.domain_id), qos_file_(options.qos_file) {
  ajar::msgs::register_all_type_objects();
  auto* factory = dds::DomainParticipantFactory::get_instance();
  if (!options.qos_file.empty() && !load_profiles_once(*factory, options.qos_file)) {
    throw std::runtime_error("cannot load Fast DDS XML profiles '" + options.qos_file +
                             "' (check the deployment's qos_file and the XML syntax)");
  }
  // The participant's QoS: the named profile, else the QoS file's kDefaultParticipantProfile when it
  // has one (ajar's own file turns the shared-memory transport off, see there), else Fast DDS's.
  dds::DomainParticipantQos qos = factory->get_default_participant_qos();
  std::string profile = options.participant_profile;
  if (!profile.empty()) {
    if (factory->get_participant_qos_from_profile(profile, qos) != ReturnCode_t::RETCODE_OK) {
      throw std::runtime_error("no participant profile '" + profile + "' in '" + options.qos_file +
                               "' (define it as <participant profile_name=...> there, or name another)");
    }
  } else if (factory->get_participant_qos_from_profile(kDefaultParticipantProfile, qos) == ReturnCode_t::RETCODE_OK) {
    profile = kDefaultParticipantProfile;
  }
  qos.name(options.name);
  apply_network(options.network, qos);
  participant_ = factory->create_participant(options.domain_id, qos);
  if (participant_ == nullptr) {
    throw std::runtime_error("cannot create a DDS participant on domain " + std::to_string(options.domain_id) +
                             (profile.empty() ? "" : " with profile '" + profile + "'") + " (" +
                             options.network.describe() + ")");
  }
  publisher_ = participant_->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
}

void Participant::set_progress_hook(std::function<void(bool)> hook) {
  std::lock_guard<std::mutex> lock(hook_mutex_);
  progress_hook_ = std::move(hook);
}

void Participant::notify_progress(bool after_callbacks) {
  std::function<void(bool)> hook;
  {
    std::lock_guard<std::mutex> lock(hook_mutex_);
    hook = progress_hook_;
  }
  if (hook) hook(after_callbacks);
}

void Participant::set_sim_time(std::function<int64_t()> now, std::function<int64_t()> next_step) {
  sim_now_ = std::move(now);
  next_step_ = std::move(next_step);
}

void Participant::release_held() {
  std::vector<ReaderBase*> readers;
  {
    std::lock_guard<std::mutex> lock(endpoints_mutex_);
    for (const ReaderBase* r : readers_) readers.push_back(const_cast<ReaderBase*>(r));
  }
  for (ReaderBase* r : readers) {
    if (!r->lockstep_exempt()) r->release_held();
  }
}

EndpointsProgress Participant::progress() const {
  EndpointsProgress p;
  std::lock_guard<std::mutex> lock(endpoints_mutex_);
  for (const WriterBase* w : writers_) {
    if (!w->lockstep_exempt()) p.writers.push_back(w->progress());
  }
  for (const ReaderBase* r : readers_) {
    if (!r->lockstep_exempt()) p.readers.push_back(r->progress());
  }
  return p;
}

std::vector<WriterBase*> Participant::writers() const {
  std::lock_guard<std::mutex> lock(endpoints_mutex_);
  std::vector<WriterBase*> out;
  for (const WriterBase* w : writers_) out.push_back(const_cast<WriterBase*>(w));
  return out;
}

void Participant::forget(const WriterBase* w) {
  std::lock_guard<std::mutex> lock(endpoints_mutex_);
  writers_.erase(w);
}

void Participant::forget(const ReaderBase* r) {
  std::lock_guard<std::mutex> lock(endpoints_mutex_);
  readers_.erase(r);
}

Participant::~Participant() {
  if (participant_ == nullptr) return;
  participant_->delete_contained_entities();
  dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

void Participant::confine_data_sharing(dds::DataWriterQos& qos) const { confine(qos.data_sharing()); }
void Participant::confine_data_sharing(dds::DataReaderQos& qos) const { confine(qos.data_sharing()); }

void Participant::confine(dds::DataSharingQosPolicy& ds) const {
  if (!network_.share_memory) {
    ds.off();
    return;
  }
  if (network_.data_sharing_domain < 0) return;
  if (ds.kind() == dds::OFF) return;
  // Memory is shared only between endpoints with a data-sharing domain in common: this host's.
  const std::vector<uint16_t> ids{static_cast<uint16_t>(network_.data_sharing_domain)};
  const std::string dir = ds.shm_directory();
  if (ds.kind() == dds::ON) {
    ds.on(dir, ids);
  } else {
    ds.automatic(dir, ids);
  }
}

std::string Participant::register_type(dds::TopicDataType* type) {
  dds::TypeSupport support(type);
  const std::string name = support.get_type_name();
  std::lock_guard<std::mutex> lock(mutex_);
  if (participant_->find_type(name).empty()) support.register_type(participant_);
  return name;
}

dds::Topic* Participant::topic(const std::string& wire_name, const std::string& type_name) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = topics_.find(wire_name);
  if (it != topics_.end()) {
    if (it->second->get_type_name() != type_name) {
      throw std::runtime_error("topic '" + wire_name + "' is used with two types: " +
                               it->second->get_type_name() + " and " + type_name);
    }
    return it->second;
  }
  dds::Topic* t = participant_->create_topic(wire_name, type_name, dds::TOPIC_QOS_DEFAULT);
  if (t == nullptr) throw std::runtime_error("cannot create topic '" + wire_name + "' of type " + type_name);
  topics_[wire_name] = t;
  return t;
}

void Participant::attach_writer(WriterBase& w, const std::string& topic_name, const std::string& type,
                                const std::string& profile) {
  w.topic_ = topic_name;
  w.log_ = log_;
  w.owner_ = publisher_;
  w.participant_ = this;
  dds::Topic* t = topic(wire_topic_name(topic_name), type);
  dds::DataWriterQos q = publisher_->get_default_datawriter_qos();
  if (profile.empty() || publisher_->get_datawriter_qos_from_profile(profile, q) == ReturnCode_t::RETCODE_OK) {
    // Fast DDS's default QoS shares memory too (AUTO): on a multi-host deployment every endpoint
    // is confined to its host, or shares none.
    if (network_.data_sharing_domain >= 0 || !network_.share_memory) confine_data_sharing(q);
    // EXCLUSIVE ownership (a driver's outputs): the deployment's strength of this component.
    if (q.ownership().kind == dds::EXCLUSIVE_OWNERSHIP_QOS) {
      q.ownership_strength().value = ownership_strength_;
      w.strength_ = ownership_strength_;
    }
    w.writer_ = publisher_->create_datawriter(t, q, &w);
  }
  if (w.writer_ == nullptr) {
    throw std::runtime_error("cannot create a writer on '" + topic_name + "' with QoS profile '" + profile +
                             "' (is the profile defined as <data_writer> in " + qos_file_ + "?" +
                             security_hint(network_, "publish") + ")");
  }
  w.guid_ = to_guid(w.writer_->guid());
  std::lock_guard<std::mutex> lock(endpoints_mutex_);
  writers_.insert(&w);
}

void Participant::attach_reader(ReaderBase& r, const std::string& topic_name, const std::string& type,
                                const std::string& profile) {
  r.topic_ = topic_name;
  r.log_ = log_;
  r.owner_ = subscriber_;
  r.participant_ = this;
  dds::Topic* t = topic(wire_topic_name(topic_name), type);
  if (network_.data_sharing_domain >= 0 || !network_.share_memory) {
    dds::DataReaderQos q = subscriber_->get_default_datareader_qos();
    if (profile.empty() || subscriber_->get_datareader_qos_from_profile(profile, q) == ReturnCode_t::RETCODE_OK) {
      confine_data_sharing(q);
      r.reader_ = subscriber_->create_datareader(t, q, &r);
    }
  } else {
    r.reader_ = profile.empty() ? subscriber_->create_datareader(t, dds::DATAREADER_QOS_DEFAULT, &r)
                                : subscriber_->create_datareader_with_profile(t, profile, &r);
  }
  if (r.reader_ == nullptr) {
    throw std::runtime_error("cannot create a reader on '" + topic_name + "' with QoS profile '" + profile +
                             "' (is the profile defined as <data_reader> in " + qos_file_ + "?" +
                             security_hint(network_, "subscribe") + ")");
  }
  r.guid_ = to_guid(const_cast<const dds::DataReader*>(r.reader_)->guid());
  std::lock_guard<std::mutex> lock(endpoints_mutex_);
  readers_.insert(&r);
}

}  // namespace ajar::runtime
