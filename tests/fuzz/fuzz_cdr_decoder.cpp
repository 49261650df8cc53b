// libFuzzer target for the schema-driven CDR decoder (components/trace/src/cdr_decoder.cpp)
// that `ajar trace cat`, the golden-trace comparisons and the eval use on samples read from
// trace files: any bytes must decode or give a CdrError naming the byte offset, never a crash,
// a hang or an allocation the sample's size does not justify.
// Input: byte 0 picks the type (index into the types of idl/msg, modulo their count), the rest
// is the sample (4-byte encapsulation header, then CDR). Seeds: a default sample of every type,
// serialized by the generated Fast DDS type support.
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "ajar/trace/cdr.hpp"
#include "ajar/trace/schemas.hpp"
#include "fuzz_types.hpp"

namespace {

struct Parsed {
  std::string root;
  ajar::trace::idl::Schema schema;
};

// The schemas of idl/msg, parsed once (the order of fuzz_types(), so seeds and inputs agree).
const std::vector<Parsed>& parsed() {
  static const std::vector<Parsed> all = [] {
    std::vector<Parsed> out;
    for (const auto& t : ajar::fuzz::fuzz_types()) {
      const ajar::trace::KnownSchema* k = ajar::trace::find_known_schema(t.idl_name);
      if (!k) continue;
      out.push_back({k->idl_name, ajar::trace::idl::parse(k->idl)});
    }
    return out;
  }();
  return all;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  namespace cdr = ajar::trace::cdr;
  if (size < 1) return 0;
  const Parsed& p = parsed()[data[0] % parsed().size()];
  try {
    (void)cdr::to_json(p.schema, p.root, data + 1, size - 1, 8);
    (void)cdr::flatten_numbers(p.schema, p.root, data + 1, size - 1, 64);
  } catch (const cdr::CdrError&) {
  }
  return 0;
}

std::vector<std::vector<uint8_t>> ajar_fuzz_seeds() {
  std::vector<std::vector<uint8_t>> out;
  uint8_t index = 0;
  for (const auto& t : ajar::fuzz::fuzz_types()) {
    if (!ajar::trace::find_known_schema(t.idl_name)) continue;
    std::vector<uint8_t> s = t.default_sample();
    s.insert(s.begin(), index++);
    out.push_back(std::move(s));
  }
  return out;
}
