#include "ajar/trace/schemas.hpp"

namespace ajar::trace {

namespace generated {
extern const KnownSchema kSchemas[];
extern const unsigned kSchemaCount;
}  // namespace generated

const std::vector<KnownSchema>& known_schemas() {
  static const std::vector<KnownSchema> all(generated::kSchemas, generated::kSchemas + generated::kSchemaCount);
  return all;
}

const KnownSchema* find_known_schema(const std::string& name) {
  for (const KnownSchema& s : known_schemas()) {
    if (name == s.dds_name || name == s.idl_name || name == s.ros_name) return &s;
  }
  return nullptr;
}

std::string idl_name_from_dds_name(const std::string& dds_name) {
  const std::string marker = "::dds_::";
  auto at = dds_name.find(marker);
  if (at == std::string::npos || dds_name.empty() || dds_name.back() != '_') return dds_name;
  return dds_name.substr(0, at) + "::" + dds_name.substr(at + marker.size(), dds_name.size() - at - marker.size() - 1);
}

}  // namespace ajar::trace
