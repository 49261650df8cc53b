#include "ajar/trace/qos_yaml.hpp"

#include <cmath>
#include <sstream>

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

std::string trim(const std::string& s) {
  size_t a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  size_t b = s.find_last_not_of(" \t\r");
  return s.substr(a, b - a + 1);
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
  std::vector<OfferedQos> out;
  std::istringstream in(yaml);
  std::string line;
  int n = 0;
  std::string open_duration;  // key whose sec/nsec lines follow
  long long sec = 0;
  auto fail = [&](const std::string& what) {
    throw std::invalid_argument("offered_qos_profiles line " + std::to_string(n) + ": " + what + " ('" + line + "')");
  };
  auto set_duration = [&](const std::string& key, double v) {
    OfferedQos& q = out.back();
    if (key == "deadline") q.deadline_s = v;
    else if (key == "lifespan") q.lifespan_s = v;
    else if (key == "liveliness_lease_duration") q.lease_s = v;
  };
  while (std::getline(in, line)) {
    ++n;
    std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    if (t == "[]") continue;
    if (t.rfind("- ", 0) == 0) {
      out.emplace_back();
      t = trim(t.substr(2));
    }
    if (out.empty()) fail("expected a list entry '- '");
    const size_t colon = t.find(':');
    if (colon == std::string::npos) fail("expected 'key: value'");
    const std::string key = trim(t.substr(0, colon));
    const std::string value = trim(t.substr(colon + 1));
    OfferedQos& q = out.back();
    auto integer = [&]() -> long long {
      try {
        size_t used = 0;
        long long v = std::stoll(value, &used);
        if (used != value.size()) fail("expected an integer");
        return v;
      } catch (const std::invalid_argument&) {
        fail("expected an integer");
      } catch (const std::out_of_range&) {
        fail("integer out of range");
      }
      return 0;
    };
    if (value.empty()) {
      open_duration = key;
      continue;
    }
    if (key == "sec" && !open_duration.empty()) {
      sec = integer();
    } else if (key == "nsec" && !open_duration.empty()) {
      long long nsec = integer();
      set_duration(open_duration, (sec == kInfSec && nsec == kInfNsec) ? -1 : static_cast<double>(sec) + nsec * 1e-9);
      open_duration.clear();
    } else if (key == "history") {
      long long v = integer();
      q.history = v == 1 ? OfferedQos::History::kKeepLast : v == 2 ? OfferedQos::History::kKeepAll : OfferedQos::History::kUnknown;
    } else if (key == "depth") {
      q.depth = static_cast<int>(integer());
    } else if (key == "reliability") {
      q.reliable = integer() == 1;
    } else if (key == "durability") {
      q.transient_local = integer() == 1;
    } else if (key == "liveliness") {
      long long v = integer();
      q.liveliness = v == 2 ? OfferedQos::Liveliness::kManualByParticipant
                   : v == 3 ? OfferedQos::Liveliness::kManualByTopic : OfferedQos::Liveliness::kAutomatic;
    } else if (key == "ajar_ownership") {
      q.exclusive = value == "exclusive";
    } else if (key == "ajar_ownership_strength") {
      q.strength = static_cast<int>(integer());
    } else if (key == "ajar_data_sharing") {
      q.data_sharing = value == "true";
    }
    // Other keys (avoid_ros_namespace_conventions, later rosbag2 additions) are ignored.
  }
  return out;
}

}  // namespace ajar::trace
