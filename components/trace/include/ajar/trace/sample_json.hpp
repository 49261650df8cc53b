// One JSON line per sample: what `ajar trace cat` prints of a recorded sample and `ajar echo` of
// a live one (taken from DDS as CDR bytes with RawPayloadType). Both go through this one decoder
// (cdr.hpp, driven by the type's IDL schema) and this one printer, so a sample prints the same
// from the bus as from its recording:
//   {"topic":"/ft/wrench","log_time":NS,"publish_time":NS,"sequence":N,"data":{...}}
// topic: the channel name, ROS 2 style ("rt/ft/wrench" on the wire); log_time: when the sample
// was received (recorded) [ns, the receiving machine's clock]; publish_time: the writer's source
// timestamp [ns]; sequence: the writer's sequence number (its low 32 bits, as MCAP stores it).
// In place of "data": "error":"..." when the schema or the bytes do not decode, or
// "size":N,"hex":"..." (the first 32 bytes) for a sample without a schema.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "ajar/trace/idl.hpp"

namespace ajar::trace {

struct SampleMeta {
  std::string topic;          // channel name, e.g. "/ft/wrench"
  uint64_t log_time = 0;      // [ns]
  uint64_t publish_time = 0;  // [ns]
  uint64_t sequence = 0;
};

class SampleDecoder {
 public:
  // No schema: samples print as their size and first bytes in hex.
  SampleDecoder() = default;
  // Samples of the struct `root` (fully qualified, e.g. "geometry_msgs::msg::WrenchStamped") of
  // the self-contained IDL `idl_text`. A schema that does not parse throws nothing: schema_error()
  // says why ("schema: IDL line L, column C: ..."), and every sample is reported with it.
  SampleDecoder(std::string root, const std::string& idl_text);

  bool has_schema() const { return schema_ != nullptr; }
  const idl::Schema* schema() const { return schema_.get(); }  // nullptr without one
  const std::string& schema_error() const { return schema_error_; }
  const std::string& root() const { return root_; }

  // The sample as one line of JSON ({...}), arrays longer than `max_array` elided. Throws
  // cdr::CdrError (naming the byte) on bytes that do not decode, std::logic_error without a schema.
  std::string decode(const uint8_t* data, uint64_t size, uint32_t max_array) const;
  // What a line carries after the meta fields: "data":{...}, or "error":"..." (schema or bytes),
  // or "size":N,"hex":"..." without a schema.
  std::string payload_fields(const uint8_t* data, uint64_t size, uint32_t max_array) const;

 private:
  std::string root_;
  std::shared_ptr<const idl::Schema> schema_;
  std::string schema_error_;
};

// {"topic":...,"log_time":...,"publish_time":...,"sequence":...,<payload_fields>} (no newline).
std::string sample_json_line(const SampleMeta& meta, const std::string& payload_fields);
// The same with the decoded sample: ...,"data":<data_json>}.
std::string sample_json_line_with_data(const SampleMeta& meta, const std::string& data_json);

}  // namespace ajar::trace
