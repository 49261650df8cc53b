// RawTopicReader: a DDS reader of any type that hands over each sample's serialized CDR bytes
// (4-byte encapsulation header included) as they arrived, through RawPayloadType. The recorder
// (`ajar record`) and the Foxglove bridge (`ajar bridge`) take samples of types they were not
// compiled with through it.
//
// Reader QoS follows the discovered writers (as rosbag2): reliable only if every writer is,
// transient local only if every writer is (so late-joiner data is taken), exclusive ownership if
// one is; keep last 1000 samples (16 for samples above 256 KiB) so bursts are not dropped.
// The participant must not have the type registered as a compiled type (raw and compiled types of
// one name cannot share a participant): record, play and the bridge use participants of their own.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <fastdds/dds/subscriber/DataReaderListener.hpp>

#include "ajar/runtime/graph.hpp"
#include "ajar/runtime/participant.hpp"
#include "ajar/trace/raw_type.hpp"

namespace ajar::trace {

// What a sample carries besides its bytes. Times in ns (the hosts' wall clocks, or the writer's
// sim time for the source timestamp on a CLOCK_SIM deployment).
struct RawSampleInfo {
  uint64_t reception_ns = 0;
  uint64_t source_ns = 0;
  uint32_t sequence = 0;  // the DDS sequence number the writer assigned (low 32 bits)
};

// Registers RawPayloadType under `type` on `participant` (once); throws TraceError if the name is
// registered there as a compiled type.
void register_raw_type(eprosima::fastdds::dds::DomainParticipant* participant, const std::string& type,
                       uint32_t max_size);
// The largest serialized sample of `type` (encapsulation included) when ajar knows the type and
// it is bounded, else 0.
uint32_t max_serialized_size(const std::string& type);

class RawTopicReader : private eprosima::fastdds::dds::DataReaderListener {
 public:
  // Called on a DDS thread for each valid sample; the bytes are valid only during the call.
  using Callback = std::function<void(const uint8_t* data, size_t size, const RawSampleInfo& info)>;

  // Subscribes to `wire` (e.g. "rt/ft/wrench") of DDS type `type`; `writers` are the discovered
  // writers whose QoS the reader follows. Throws TraceError if the reader cannot be created.
  RawTopicReader(runtime::Participant& participant, const std::string& wire, const std::string& type,
                 const std::vector<runtime::EndpointInfo>& writers, Callback callback);
  ~RawTopicReader() override;  // stop()
  RawTopicReader(const RawTopicReader&) = delete;
  RawTopicReader& operator=(const RawTopicReader&) = delete;

  // Deletes the reader; no callback runs after it returns. Idempotent.
  void stop();
  size_t matched() const { return matched_.load(); }
  const std::string& wire() const { return wire_; }
  const std::string& type() const { return type_; }

 private:
  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override;
  void on_subscription_matched(eprosima::fastdds::dds::DataReader*,
                               const eprosima::fastdds::dds::SubscriptionMatchedStatus& s) override;

  std::string wire_;
  std::string type_;
  Callback callback_;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
  std::atomic<size_t> matched_{0};
  // One sample buffer, reused: a fresh 1.5 MB Kinect frame per call would page-fault.
  RawSample sample_;
};

}  // namespace ajar::trace
