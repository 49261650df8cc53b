#include "ajar/trace/topic_names.hpp"

namespace ajar::trace {

std::string channel_topic_from_wire(const std::string& wire) {
  if (wire.rfind("rt/", 0) == 0) return "/" + wire.substr(3);
  return wire;
}

std::string normalize_topic(const std::string& user) {
  if (user.rfind("rt/", 0) == 0) return "/" + user.substr(3);
  if (user.rfind('/', 0) == 0) return user;
  return "/" + user;
}

std::string wire_topic_from_name(const std::string& name) {
  if (name.rfind("rt/", 0) == 0) return name;
  return "rt/" + (name.rfind('/', 0) == 0 ? name.substr(1) : name);
}

bool is_internal_topic(const std::string& wire) {
  return wire == "ros_discovery_info" || wire.rfind("rq/", 0) == 0 || wire.rfind("rr/", 0) == 0 ||
         wire.rfind("fastdds_statistics", 0) == 0 || wire.rfind("_fastdds", 0) == 0;
}

}  // namespace ajar::trace
