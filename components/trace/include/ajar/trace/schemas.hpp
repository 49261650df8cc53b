// The IDL schemas of every type in idl/msg, as the recorder writes them into traces: one
// self-contained OMG IDL text per type (its #includes inlined once each, preprocessor lines
// removed), MCAP schema encoding `omgidl`. The table is generated at build time from idl/msg
// (tools/schema_bundle.cpp); nothing generated is committed.
#pragma once

#include <string>
#include <vector>

namespace ajar::trace {

struct KnownSchema {
  const char* idl_name;  // the IDL struct, e.g. "geometry_msgs::msg::WrenchStamped" (MCAP schema name)
  const char* dds_name;  // the type name on the wire, e.g. "geometry_msgs::msg::dds_::WrenchStamped_"
  const char* ros_name;  // ROS 2 style, e.g. "geometry_msgs/msg/WrenchStamped"
  const char* idl;       // self-contained IDL text
};

const std::vector<KnownSchema>& known_schemas();
// By DDS type name, IDL name or ROS 2 name; nullptr for a type ajar does not know.
const KnownSchema* find_known_schema(const std::string& name);
// "geometry_msgs::msg::dds_::WrenchStamped_" -> "geometry_msgs::msg::WrenchStamped" (ROS 2
// naming convention); other names are returned unchanged.
std::string idl_name_from_dds_name(const std::string& dds_name);

}  // namespace ajar::trace
