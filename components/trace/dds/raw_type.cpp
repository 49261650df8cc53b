#include "ajar/trace/raw_type.hpp"

#include <cstring>

namespace ajar::trace {

namespace {
// Initial payload size for types of unknown size; Fast DDS grows payloads beyond it on demand
// (history memory policy PREALLOCATED_WITH_REALLOC, the default).
constexpr uint32_t kUnknownTypeSize = 64 * 1024;
}  // namespace

RawPayloadType::RawPayloadType(const std::string& type_name, uint32_t max_size) : bounded_(max_size > 0) {
  setName(type_name.c_str());
  // Rounded up to 4 bytes as fastddsgen does: RTPS carries payloads padded to a multiple of 4.
  m_typeSize = max_size > 0 ? (max_size + 3) / 4 * 4 : kUnknownTypeSize;
  m_isGetKeyDefined = false;
  auto_fill_type_object(false);
  auto_fill_type_information(false);
}

bool RawPayloadType::serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) {
  const auto* s = static_cast<const RawSample*>(data);
  const uint32_t n = s->length();
  if (n < 4) return false;  // not even an encapsulation header
  if (payload->max_size < n) return false;  // the pool sized it from getSerializedSizeProvider
  std::memcpy(payload->data, s->bytes(), n);
  payload->length = n;
  // The encapsulation kind the recorded bytes start with (CDR_LE = 1, CDR_BE = 0, ...).
  payload->encapsulation = static_cast<uint16_t>(s->bytes()[1]);
  return true;
}

bool RawPayloadType::deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) {
  auto* s = static_cast<RawSample*>(data);
  s->data = nullptr;
  s->owned.assign(payload->data, payload->data + payload->length);
  return true;
}

std::function<uint32_t()> RawPayloadType::getSerializedSizeProvider(void* data) {
  return [data]() { return static_cast<const RawSample*>(data)->length(); };
}

void* RawPayloadType::createData() { return new RawSample(); }

void RawPayloadType::deleteData(void* data) { delete static_cast<RawSample*>(data); }

bool RawPayloadType::getKey(void*, eprosima::fastrtps::rtps::InstanceHandle_t*, bool) { return false; }

}  // namespace ajar::trace
