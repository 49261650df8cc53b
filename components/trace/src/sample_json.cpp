#include "ajar/trace/sample_json.hpp"

#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "ajar/trace/cdr.hpp"

namespace ajar::trace {

namespace {
constexpr uint64_t kHexBytes = 32;  // bytes shown of a sample without a schema
}  // namespace

SampleDecoder::SampleDecoder(std::string root, const std::string& idl_text) : root_(std::move(root)) {
  try {
    schema_ = std::make_shared<const idl::Schema>(idl::parse(idl_text));
  } catch (const idl::IdlError& e) {
    schema_error_ = std::string("schema: ") + e.what();
  }
}

std::string SampleDecoder::decode(const uint8_t* data, uint64_t size, uint32_t max_array) const {
  if (!schema_) throw std::logic_error("SampleDecoder::decode of '" + root_ + "' without a schema");
  return cdr::to_json(*schema_, root_, data, size, max_array);
}

std::string SampleDecoder::payload_fields(const uint8_t* data, uint64_t size, uint32_t max_array) const {
  if (schema_) {
    try {
      return "\"data\":" + decode(data, size, max_array);
    } catch (const cdr::CdrError& e) {
      return "\"error\":" + cdr::json_string(e.what());
    }
  }
  if (!schema_error_.empty()) return "\"error\":" + cdr::json_string(schema_error_);
  std::ostringstream hex;
  for (uint64_t i = 0; i < size && i < kHexBytes; ++i) hex << std::hex << std::setw(2) << std::setfill('0') << int(data[i]);
  return "\"size\":" + std::to_string(size) + ",\"hex\":\"" + hex.str() + "\"";
}

std::string sample_json_line(const SampleMeta& meta, const std::string& payload_fields) {
  return "{\"topic\":" + cdr::json_string(meta.topic) + ",\"log_time\":" + std::to_string(meta.log_time) +
         ",\"publish_time\":" + std::to_string(meta.publish_time) + ",\"sequence\":" + std::to_string(meta.sequence) +
         "," + payload_fields + "}";
}

std::string sample_json_line_with_data(const SampleMeta& meta, const std::string& data_json) {
  return sample_json_line(meta, "\"data\":" + data_json);
}

}  // namespace ajar::trace
