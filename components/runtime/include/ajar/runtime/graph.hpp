// What is on the bus: every writer and reader discovered on a domain, with topic, type, QoS and
// owning participant. Used by `ajar topics`, `ajar echo`, the recorder, and tests that wait for
// a component to come up.
#pragma once

#include <chrono>
#include <condition_variable>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>

#include "ajar/runtime/network.hpp"

namespace ajar::runtime {

struct EndpointInfo {
  std::string guid;
  std::string participant;  // participant name (the component name for ajar components)
  bool is_writer = false;
  std::string topic;        // wire name, e.g. "rt/ft/wrench"
  std::string type;         // e.g. "geometry_msgs::msg::dds_::WrenchStamped_"
  std::string reliability;  // "RELIABLE" / "BEST_EFFORT"
  std::string durability;   // "VOLATILE" / "TRANSIENT_LOCAL" / ...
  std::string ownership;    // "SHARED" / "EXCLUSIVE"
  int32_t ownership_strength = 0;
  double deadline_s = -1;   // -1 = infinite
  std::string liveliness;   // "AUTOMATIC" / "MANUAL_BY_PARTICIPANT" / "MANUAL_BY_TOPIC"
  double lease_s = -1;      // -1 = infinite
  bool data_sharing = false;
};

class GraphMonitor final : private eprosima::fastdds::dds::DomainParticipantListener {
 public:
  /// Joins `domain_id` with a participant of its own named `name` (it is visible on the bus),
  /// reaching the others as `network` says (a multi-host deployment's plan for this host; over a
  /// Discovery Server take NetworkPlan::Discovery::kSuperClient to see every participant).
  explicit GraphMonitor(uint32_t domain_id, const std::string& name = "ajar_graph", const NetworkPlan& network = {});
  ~GraphMonitor() override;
  GraphMonitor(const GraphMonitor&) = delete;
  GraphMonitor& operator=(const GraphMonitor&) = delete;

  std::vector<EndpointInfo> endpoints() const;
  /// Type of the first writer (else reader) seen on `wire_topic`.
  std::optional<std::string> type_of(const std::string& wire_topic) const;
  std::optional<EndpointInfo> first_writer(const std::string& wire_topic) const;
  /// Waits until a writer on `wire_topic` is discovered. Returns false on timeout.
  bool wait_for_writer(const std::string& wire_topic, std::chrono::milliseconds timeout) const;
  eprosima::fastdds::dds::DomainParticipant* raw() const { return participant_; }

  /// What became of the participant named `name` (ajar components' participants carry their
  /// component's name): kUnseen, kPresent, kLeft (deleted its participant: a clean end), kLost
  /// (its lease expired: it died or the network between is cut).
  enum class Presence { kUnseen, kPresent, kLeft, kLost };
  Presence presence(const std::string& name) const;

 private:
  void on_participant_discovery(eprosima::fastdds::dds::DomainParticipant*,
                                eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override;
  void on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant*,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override;
  void on_subscriber_discovery(eprosima::fastdds::dds::DomainParticipant*,
                               eprosima::fastrtps::rtps::ReaderDiscoveryInfo&& info) override;

  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  mutable std::mutex mutex_;
  mutable std::condition_variable cv_;
  std::map<std::string, EndpointInfo> endpoints_;          // by guid
  std::map<std::string, std::string> participant_names_;   // by guid prefix
  std::map<std::string, Presence> presence_;               // by participant name, the latest news
};

}  // namespace ajar::runtime
