#include "ajar/runtime/graph.hpp"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/rtps/participant/ParticipantDiscoveryInfo.h>
#include <fastdds/rtps/reader/ReaderDiscoveryInfo.h>
#include <fastdds/rtps/writer/WriterDiscoveryInfo.h>

#include <sstream>
#include <stdexcept>

#include "participant_network.hpp"

namespace ajar::runtime {
namespace {

namespace dds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

template <class T>
std::string to_text(const T& value) {
  std::ostringstream s;
  s << value;
  return s.str();
}

double seconds(const eprosima::fastrtps::Duration_t& d) {
  if (d == eprosima::fastrtps::c_TimeInfinite) return -1;
  return d.seconds + d.nanosec * 1e-9;
}

template <class Qos>
void fill_qos(const Qos& q, EndpointInfo& e) {
  e.reliability = q.m_reliability.kind == dds::RELIABLE_RELIABILITY_QOS ? "RELIABLE" : "BEST_EFFORT";
  switch (q.m_durability.kind) {
    case dds::VOLATILE_DURABILITY_QOS: e.durability = "VOLATILE"; break;
    case dds::TRANSIENT_LOCAL_DURABILITY_QOS: e.durability = "TRANSIENT_LOCAL"; break;
    case dds::TRANSIENT_DURABILITY_QOS: e.durability = "TRANSIENT"; break;
    default: e.durability = "PERSISTENT"; break;
  }
  e.ownership = q.m_ownership.kind == dds::EXCLUSIVE_OWNERSHIP_QOS ? "EXCLUSIVE" : "SHARED";
  e.deadline_s = seconds(q.m_deadline.period);
  switch (q.m_liveliness.kind) {
    case dds::AUTOMATIC_LIVELINESS_QOS: e.liveliness = "AUTOMATIC"; break;
    case dds::MANUAL_BY_PARTICIPANT_LIVELINESS_QOS: e.liveliness = "MANUAL_BY_PARTICIPANT"; break;
    default: e.liveliness = "MANUAL_BY_TOPIC"; break;
  }
  e.lease_s = seconds(q.m_liveliness.lease_duration);
  e.data_sharing = q.data_sharing.kind() != dds::OFF;
}

}  // namespace

GraphMonitor::GraphMonitor(uint32_t domain_id, const std::string& name, const NetworkPlan& network) {
  auto* factory = dds::DomainParticipantFactory::get_instance();
  dds::DomainParticipantQos qos = factory->get_default_participant_qos();
  qos.name(name);
  apply_network(network, qos);
  dds::StatusMask mask = dds::StatusMask::none();
  participant_ = factory->create_participant(domain_id, qos, this, mask);
  if (participant_ == nullptr) throw std::runtime_error("cannot join DDS domain " + std::to_string(domain_id));
}

GraphMonitor::~GraphMonitor() {
  participant_->set_listener(nullptr);
  dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

void GraphMonitor::on_participant_discovery(dds::DomainParticipant*, rtps::ParticipantDiscoveryInfo&& info) {
  const std::string name = info.info.m_participantName.to_string();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    participant_names_[to_text(info.info.m_guid.guidPrefix)] = name;
    switch (info.status) {
      case rtps::ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT:
      case rtps::ParticipantDiscoveryInfo::CHANGED_QOS_PARTICIPANT: presence_[name] = Presence::kPresent; break;
      case rtps::ParticipantDiscoveryInfo::REMOVED_PARTICIPANT: presence_[name] = Presence::kLeft; break;
      case rtps::ParticipantDiscoveryInfo::DROPPED_PARTICIPANT: presence_[name] = Presence::kLost; break;
      default: break;
    }
  }
  cv_.notify_all();
}

GraphMonitor::Presence GraphMonitor::presence(const std::string& name) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = presence_.find(name);
  return it == presence_.end() ? Presence::kUnseen : it->second;
}

void GraphMonitor::on_publisher_discovery(dds::DomainParticipant*, rtps::WriterDiscoveryInfo&& info) {
  const std::string guid = to_text(info.info.guid());
  std::lock_guard<std::mutex> lock(mutex_);
  if (info.status == rtps::WriterDiscoveryInfo::REMOVED_WRITER) {
    endpoints_.erase(guid);
  } else {
    EndpointInfo e;
    e.guid = guid;
    e.is_writer = true;
    e.topic = info.info.topicName().to_string();
    e.type = info.info.typeName().to_string();
    e.participant = participant_names_[to_text(info.info.guid().guidPrefix)];
    fill_qos(info.info.m_qos, e);
    e.ownership_strength = static_cast<int32_t>(info.info.m_qos.m_ownershipStrength.value);
    endpoints_[guid] = e;
  }
  cv_.notify_all();
}

void GraphMonitor::on_subscriber_discovery(dds::DomainParticipant*, rtps::ReaderDiscoveryInfo&& info) {
  const std::string guid = to_text(info.info.guid());
  std::lock_guard<std::mutex> lock(mutex_);
  if (info.status == rtps::ReaderDiscoveryInfo::REMOVED_READER) {
    endpoints_.erase(guid);
  } else {
    EndpointInfo e;
    e.guid = guid;
    e.is_writer = false;
    e.topic = info.info.topicName().to_string();
    e.type = info.info.typeName().to_string();
    e.participant = participant_names_[to_text(info.info.guid().guidPrefix)];
    fill_qos(info.info.m_qos, e);
    endpoints_[guid] = e;
  }
  cv_.notify_all();
}

std::vector<EndpointInfo> GraphMonitor::endpoints() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<EndpointInfo> out;
  for (const auto& [guid, e] : endpoints_) {
    EndpointInfo copy = e;
    // A participant's name can arrive after its endpoints: fill it in late.
    if (copy.participant.empty()) {
      const auto prefix = copy.guid.substr(0, copy.guid.rfind('|'));
      auto it = participant_names_.find(prefix);
      if (it != participant_names_.end()) copy.participant = it->second;
    }
    out.push_back(copy);
  }
  return out;
}

std::optional<EndpointInfo> GraphMonitor::first_writer(const std::string& wire_topic) const {
  std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& [guid, e] : endpoints_) {
    if (e.is_writer && e.topic == wire_topic) return e;
  }
  return std::nullopt;
}

std::optional<std::string> GraphMonitor::type_of(const std::string& wire_topic) const {
  if (auto w = first_writer(wire_topic)) return w->type;
  std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& [guid, e] : endpoints_) {
    if (e.topic == wire_topic) return e.type;
  }
  return std::nullopt;
}

bool GraphMonitor::wait_for_writer(const std::string& wire_topic, std::chrono::milliseconds timeout) const {
  std::unique_lock<std::mutex> lock(mutex_);
  return cv_.wait_for(lock, timeout, [&] {
    for (const auto& [guid, e] : endpoints_) {
      if (e.is_writer && e.topic == wire_topic) return true;
    }
    return false;
  });
}

}  // namespace ajar::runtime
