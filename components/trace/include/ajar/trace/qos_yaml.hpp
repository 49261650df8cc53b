// The offered QoS of a recorded topic, stored in each MCAP channel's metadata under
// `offered_qos_profiles` in rosbag2's YAML layout (Humble: enums as integers, durations as
// sec/nsec, infinite = 2147483647 s 4294967295 ns), one list entry per writer seen, so
// `ros2 bag` tools understand it. Fields rosbag2 does not have (ownership, data sharing) are
// extra keys prefixed `ajar_`. History depth is not announced by DDS discovery: recorded as
// unknown (history 3, depth 0) unless the writer's profile is known.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace ajar::trace {

struct OfferedQos {
  enum class History { kUnknown, kKeepLast, kKeepAll };
  enum class Liveliness { kAutomatic, kManualByParticipant, kManualByTopic };
  bool reliable = false;
  bool transient_local = false;
  History history = History::kUnknown;
  int depth = 0;
  double deadline_s = -1;  // [s], -1 = infinite
  double lifespan_s = -1;  // [s], -1 = infinite
  Liveliness liveliness = Liveliness::kAutomatic;
  double lease_s = -1;     // [s], -1 = infinite
  bool exclusive = false;  // ownership
  int strength = 0;        // ownership strength
  bool data_sharing = false;
  bool operator==(const OfferedQos& o) const;
  bool operator!=(const OfferedQos& o) const { return !(*this == o); }
};

std::string qos_to_yaml(const std::vector<OfferedQos>& profiles);
// Parses what qos_to_yaml writes and rosbag2's Humble output, in any YAML style (block or flow:
// yaml-cpp reads it). Throws std::invalid_argument naming the line, column and key for anything
// else (not YAML, not a list of profiles, a value of the wrong kind).
std::vector<OfferedQos> qos_from_yaml(const std::string& yaml);

}  // namespace ajar::trace
