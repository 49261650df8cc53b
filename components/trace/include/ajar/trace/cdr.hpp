// Decoding of CDR samples (as on the wire: 4-byte encapsulation header, then classic CDR / XCDR1
// as Fast CDR 1 writes it, little or big endian) driven by an IDL schema (ajar/trace/idl.hpp),
// so `ajar trace cat`, `ajar echo` (both through sample_json.hpp) and the golden-trace comparisons
// need no compiled types.
// Errors (CdrError) name the byte offset in the sample, header included.
#pragma once

#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>

#include "ajar/trace/idl.hpp"

namespace ajar::trace::cdr {

class CdrError : public std::runtime_error {
 public:
  CdrError(uint64_t offset, const std::string& what)
      : std::runtime_error("CDR byte " + std::to_string(offset) + ": " + what), offset_(offset) {}
  uint64_t offset() const { return offset_; }

 private:
  uint64_t offset_;
};

// Receives the decoded value tree in order.
class Visitor {
 public:
  virtual ~Visitor() = default;
  virtual void begin_struct(const std::string& type) {}
  virtual void end_struct() {}
  virtual void field(const std::string& name) {}  // before each member's value
  virtual void begin_array(uint32_t count) {}     // arrays and sequences alike
  virtual void element(uint32_t index) {}         // before each element
  virtual void end_array() {}
  virtual void value_int(int64_t v) {}
  virtual void value_uint(uint64_t v) {}
  virtual void value_double(double v) {}
  virtual void value_bool(bool v) {}
  virtual void value_string(const std::string& v) {}
  virtual void value_enum(const std::string& name, uint32_t v) {}
  // An array/sequence of `count` primitives of type `p` at `data` (sample byte order; `swap` when
  // it differs from the host's). Return true to consume it whole (e.g. to print a few of 307200
  // depth pixels), false to get element-by-element calls. Called after begin_array.
  virtual bool primitive_block(idl::Prim p, const uint8_t* data, uint32_t count, bool swap) { return false; }
};

// Decodes one sample of `root` (a struct name of `schema`) from [data, data + size).
void decode(const idl::Schema& schema, const std::string& root, const uint8_t* data, uint64_t size,
            Visitor& visitor);

// The sample as one line of JSON; arrays longer than `max_array` show their first elements and a
// count of the rest ("...": N). Members keep their ROS 2 names.
std::string to_json(const idl::Schema& schema, const std::string& root, const uint8_t* data, uint64_t size,
                    uint32_t max_array = 16);

// Every numeric (and boolean) leaf by path, e.g. "header.stamp.sec", "wrench.force.x",
// "counts[17]"; arrays longer than `max_array` elements are left out.
std::map<std::string, double> flatten_numbers(const idl::Schema& schema, const std::string& root,
                                              const uint8_t* data, uint64_t size, uint32_t max_array = 4096);

// `s` as a JSON string, quotes included ('"' and '\\' escaped, control characters as \u00XX).
std::string json_string(const std::string& s);

}  // namespace ajar::trace::cdr
