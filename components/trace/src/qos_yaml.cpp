#include "ajar/trace/qos_yaml.hpp"

#include <cmath>
#include <sstream>

#include <yaml-cpp/yaml.h>

namespace ajar::trace {
namespace {

constexpr long long kInfSec = 2147483647;
constexpr long long kInfNsec = 4294967295;

void duration(std::ostringstream& o, const char* key, double s) {
  long long sec = kInfSec;
  long long nsec = kInfNsec;
  if (s >= 0) {
    sec = static_cast<long long>(std::floor(s));
    nsec = std::llround((s - static_cast<double>(sec)) * 1e9);
    if (nsec >= 1000000000) { ++sec; nsec -= 1000000000; }
  }
  o << "  " << key << ":\n    sec: " << sec << "\n    nsec: " << nsec << "\n";
}

// "offered_qos_profiles line L, column C: " (yaml-cpp counts from 0; editors from 1).
std::string where(const YAML::Mark& m) {
  if (m.is_null()) return "offered_qos_profiles: ";
  return "offered_qos_profiles line " + std::to_string(m.line + 1) + ", column " + std::to_string(m.column + 1) + ": ";
}

std::string scalar(const std::string& key, const YAML::Node& v) {
  if (!v.IsScalar()) throw std::invalid_argument(where(v.Mark()) + key + ": expected a value, not a list or map");
  return v.Scalar();
}

long long integer(const std::string& key, const YAML::Node& v) {
  const std::string text = scalar(key, v);
  try {
    size_t used = 0;
    const long long n = std::stoll(text, &used);
    if (used == text.size()) return n;
  } catch (const std::invalid_argument&) {
  } catch (const std::out_of_range&) {
    throw std::invalid_argument(where(v.Mark()) + key + ": integer out of range ('" + text + "')");
  }
  throw std::invalid_argument(where(v.Mark()) + key + ": expected an integer ('" + text + "')");
}

// A rosbag2 duration {sec, nsec} [s]; rosbag2's infinity is -1.
double seconds(const std::string& key, const YAML::Node& v) {
  if (!v.IsMap() || !v["sec"] || !v["nsec"]) {
    throw std::invalid_argument(where(v.Mark()) + key + ": expected a duration {sec: S, nsec: N}");
  }
  const long long sec = integer(key + ".sec", v["sec"]);
  const long long nsec = integer(key + ".nsec", v["nsec"]);
  return (sec == kInfSec && nsec == kInfNsec) ? -1 : static_cast<double>(sec) + static_cast<double>(nsec) * 1e-9;
}

}  // namespace

bool OfferedQos::operator==(const OfferedQos& o) const {
  auto same = [](double a, double b) { return std::fabs(a - b) < 1e-9; };
  return reliable == o.reliable && transient_local == o.transient_local && history == o.history &&
         depth == o.depth && same(deadline_s, o.deadline_s) && same(lifespan_s, o.lifespan_s) &&
         liveliness == o.liveliness && same(lease_s, o.lease_s) && exclusive == o.exclusive &&
         strength == o.strength && data_sharing == o.data_sharing;
}

std::string qos_to_yaml(const std::vector<OfferedQos>& profiles) {
  std::ostringstream o;
  for (const OfferedQos& q : profiles) {
    const int history = q.history == OfferedQos::History::kKeepLast ? 1 : q.history == OfferedQos::History::kKeepAll ? 2 : 3;
    o << "- history: " << history << "\n";
    o << "  depth: " << q.depth << "\n";
    o << "  reliability: " << (q.reliable ? 1 : 2) << "\n";
    o << "  durability: " << (q.transient_local ? 1 : 2) << "\n";
    duration(o, "deadline", q.deadline_s);
    duration(o, "lifespan", q.lifespan_s);
    o << "  liveliness: "
      << (q.liveliness == OfferedQos::Liveliness::kAutomatic ? 1
          : q.liveliness == OfferedQos::Liveliness::kManualByParticipant ? 2 : 3)
      << "\n";
    duration(o, "liveliness_lease_duration", q.lease_s);
    o << "  avoid_ros_namespace_conventions: false\n";
    o << "  ajar_ownership: " << (q.exclusive ? "exclusive" : "shared") << "\n";
    o << "  ajar_ownership_strength: " << q.strength << "\n";
    o << "  ajar_data_sharing: " << (q.data_sharing ? "true" : "false") << "\n";
  }
  return o.str();
}

std::vector<OfferedQos> qos_from_yaml(const std::string& yaml) {
  // yaml-cpp reads any YAML layout of the same data: the block style qos_to_yaml and rosbag2
  // write, and flow style ("[{history: 1, deadline: {sec: 0, nsec: 50000000}}]") as other
  // writers of MCAP files may.
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(where(e.mark) + "not YAML: " + e.msg);
  }
  std::vector<OfferedQos> out;
  if (root.IsNull()) return out;  // no writer seen
  if (!root.IsSequence()) throw std::invalid_argument(where(root.Mark()) + "expected a list of profiles ('- history: ...')");
  for (const YAML::Node& entry : root) {
    if (!entry.IsMap()) throw std::invalid_argument(where(entry.Mark()) + "expected a profile ('key: value' pairs)");
    OfferedQos q;
    for (const auto& kv : entry) {
      const std::string key = kv.first.Scalar();
      const YAML::Node& value = kv.second;
      if (key == "history") {
        const long long v = integer(key, value);
        q.history = v == 1 ? OfferedQos::History::kKeepLast : v == 2 ? OfferedQos::History::kKeepAll : OfferedQos::History::kUnknown;
      } else if (key == "depth") {
        q.depth = static_cast<int>(integer(key, value));
      } else if (key == "reliability") {
        q.reliable = integer(key, value) == 1;
      } else if (key == "durability") {
        q.transient_local = integer(key, value) == 1;
      } else if (key == "deadline") {
        q.deadline_s = seconds(key, value);
      } else if (key == "lifespan") {
        q.lifespan_s = seconds(key, value);
      } else if (key == "liveliness_lease_duration") {
        q.lease_s = seconds(key, value);
      } else if (key == "liveliness") {
        const long long v = integer(key, value);
        q.liveliness = v == 2 ? OfferedQos::Liveliness::kManualByParticipant
                     : v == 3 ? OfferedQos::Liveliness::kManualByTopic : OfferedQos::Liveliness::kAutomatic;
      } else if (key == "ajar_ownership") {
        q.exclusive = scalar(key, value) == "exclusive";
      } else if (key == "ajar_ownership_strength") {
        q.strength = static_cast<int>(integer(key, value));
      } else if (key == "ajar_data_sharing") {
        q.data_sharing = scalar(key, value) == "true";
      }
      // Other keys (avoid_ros_namespace_conventions, later rosbag2 additions) are ignored.
    }
    out.push_back(q);
  }
  return out;
}

}  // namespace ajar::trace
