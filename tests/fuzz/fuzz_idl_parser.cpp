// libFuzzer target for the IDL parser (components/trace/src/idl_parser.cpp): a trace's
// `omgidl` schema is text from the file, so any text must give a Schema or an IdlError naming
// line and column, never a crash, a hang or unbounded memory. Each parsed struct's largest CDR
// size is computed too (recursive types, huge array dimensions).
// Seeds: the self-contained IDL of every type in idl/msg, as the recorder writes it.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "ajar/trace/idl.hpp"
#include "ajar/trace/schemas.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  namespace idl = ajar::trace::idl;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const idl::Schema schema = idl::parse(text);
    for (const std::string& name : schema.struct_order) {
      (void)schema.find(name);
      (void)idl::max_cdr_size(schema, name);
    }
  } catch (const idl::IdlError&) {
  }
  return 0;
}

std::vector<std::vector<uint8_t>> ajar_fuzz_seeds() {
  std::vector<std::vector<uint8_t>> out;
  for (const auto& s : ajar::trace::known_schemas()) {
    const std::string text = s.idl;
    out.emplace_back(text.begin(), text.end());
  }
  return out;
}
