// Topic names in traces. Channels carry ROS 2 style names ("/hw/ft/raw"), as rosbag2 writes
// them; on the wire ROS 2 topics are "rt/hw/ft/raw". Users may write any of "hw/ft/raw",
// "/hw/ft/raw" or "rt/hw/ft/raw". Non-ROS DDS topics (no "rt/" prefix) keep their wire name.
// Each channel also stores its exact wire name in the metadata key `dds_topic`.
#pragma once

#include <string>

namespace ajar::trace {

// "rt/hw/ft/raw" -> "/hw/ft/raw"; a name without "rt/" is kept as it is.
std::string channel_topic_from_wire(const std::string& wire);
// "hw/ft/raw", "/hw/ft/raw", "rt/hw/ft/raw" -> "/hw/ft/raw" (for filters).
std::string normalize_topic(const std::string& user);
// "/hw/ft/raw" or "hw/ft/raw" -> "rt/hw/ft/raw"; "rt/..." kept.
std::string wire_topic_from_name(const std::string& name);
// DDS and ROS 2 bookkeeping topics (ros_discovery_info, rq/ rr/ services, Fast DDS statistics):
// not data, and their types are not ours to decode. `ajar record --all` and the bridge skip them.
bool is_internal_topic(const std::string& wire);

}  // namespace ajar::trace
