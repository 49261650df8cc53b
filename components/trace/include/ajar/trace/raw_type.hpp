// RawPayloadType: a Fast DDS TopicDataType for any type name that moves the serialized CDR
// bytes (4-byte encapsulation header included) without knowing the type, as rosbag2 does. The
// recorder subscribes with it to types ajar was not compiled with; the player publishes recorded
// bytes with it. Matching with typed endpoints is by type name (no TypeObject is announced).
// Keyed types are not supported (the topic is NO_KEY).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <fastdds/dds/topic/TopicDataType.hpp>

namespace ajar::trace {

// A sample: bytes owned (`owned`, as received) or borrowed (`data`/`size`, e.g. pointing into a
// trace being replayed, valid until write() returns).
struct RawSample {
  std::vector<uint8_t> owned;
  const uint8_t* data = nullptr;
  uint32_t size = 0;
  const uint8_t* bytes() const { return data ? data : owned.data(); }
  uint32_t length() const { return data ? size : static_cast<uint32_t>(owned.size()); }
};

class RawPayloadType : public eprosima::fastdds::dds::TopicDataType {
 public:
  // `max_size`: the largest serialized sample (encapsulation included) when the type is bounded
  // (then data sharing can be used), 0 when unknown/unbounded (payloads grow as needed).
  RawPayloadType(const std::string& type_name, uint32_t max_size);

  bool serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) override;
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override;
  std::function<uint32_t()> getSerializedSizeProvider(void* data) override;
  void* createData() override;
  void deleteData(void* data) override;
  bool getKey(void* data, eprosima::fastrtps::rtps::InstanceHandle_t* handle, bool force_md5) override;
  bool is_bounded() const override { return bounded_; }

 private:
  bool bounded_;
};

}  // namespace ajar::trace
