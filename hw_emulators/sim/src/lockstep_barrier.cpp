#include "ajar/sim/lockstep_barrier.hpp"

#include <algorithm>
#include <cstdio>

namespace ajar::sim {
namespace {

using runtime::EndpointsProgress;
using runtime::Guid;
using runtime::ReaderProgress;
using runtime::WriterProgress;

std::string seconds(int64_t ns) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f s", static_cast<double>(ns) * 1e-9);
  return buf;
}

template <class Pairs>
const uint64_t* find(const Pairs& pairs, const Guid& g) {
  for (const auto& [guid, count] : pairs) {
    if (guid == g) return &count;
  }
  return nullptr;
}

struct Party {
  const std::string* name;
  const EndpointsProgress* endpoints;
};

}  // namespace

LockstepBarrier::LockstepBarrier(std::vector<std::string> components) : names_(std::move(components)) {}

bool LockstepBarrier::update(runtime::ComponentProgress report) {
  const bool member = std::find(names_.begin(), names_.end(), report.component) != names_.end();
  if (!member) {
    latest_[report.component] = std::move(report);
    return false;
  }
  const std::vector<std::string> before = outranked();
  latest_[report.component] = std::move(report);
  // Whoever stops being outranked now (this member, or another whose stronger rival this one was)
  // owes only what it writes from now on.
  for (const auto& name : before) {
    if (is_outranked(name)) continue;
    for (const auto& w : latest_[name].endpoints.writers) owed_after_[w.guid] = w.written;
  }
  return true;
}

bool LockstepBarrier::replace(const std::string& from, const std::string& to) {
  auto it = std::find(names_.begin(), names_.end(), from);
  if (it == names_.end()) return false;
  if (std::find(names_.begin(), names_.end(), to) != names_.end()) {
    names_.erase(it);
  } else {
    *it = to;
  }
  latest_.erase(from);
  return true;
}

bool LockstepBarrier::is_outranked(const std::string& name) const {
  const auto me = latest_.find(name);
  if (me == latest_.end()) return false;
  // Every one of its exclusive writers: a standby raises its writers one by one, and while some
  // are raised and some not, neither it nor its dead primary may be passed over.
  bool any_exclusive = false;
  for (const auto& w : me->second.endpoints.writers) {
    if (w.ownership_strength == runtime::kSharedOwnership) continue;
    any_exclusive = true;
    bool stronger = false;
    for (const auto& other_name : names_) {
      if (other_name == name || stronger) continue;
      const auto other = latest_.find(other_name);
      if (other == latest_.end()) continue;
      for (const auto& o : other->second.endpoints.writers) {
        stronger |= o.topic == w.topic && o.ownership_strength != runtime::kSharedOwnership &&
                    o.ownership_strength > w.ownership_strength;
      }
    }
    if (!stronger) return false;
  }
  return any_exclusive;
}

std::vector<std::string> LockstepBarrier::outranked() const {
  std::vector<std::string> out;
  for (const auto& n : names_) if (is_outranked(n)) out.push_back(n);
  return out;
}

int64_t LockstepBarrier::earliest_wake() const {
  int64_t wake = runtime::kNoWake;
  for (const auto& [name, p] : latest_) wake = std::min(wake, p.next_wake_ns);
  return wake;
}

bool LockstepBarrier::ready(int64_t t_ns, const EndpointsProgress& world, bool loops) const {
  return check(t_ns, world, loops, nullptr);
}

std::vector<std::string> LockstepBarrier::waiting_for(int64_t t_ns, const EndpointsProgress& world, bool loops) const {
  std::vector<std::string> why;
  check(t_ns, world, loops, &why);
  return why;
}

bool LockstepBarrier::check(int64_t t_ns, const EndpointsProgress& world, bool loops,
                            std::vector<std::string>* why) const {
  bool ok = true;
  // Records a reason; true when the walk may stop (nobody wants the reasons).
  auto fail = [&](std::string reason) {
    ok = false;
    if (why != nullptr) why->push_back(std::move(reason));
    return why == nullptr;
  };
  static const std::string kWorld = "world";
  std::vector<Party> parties;
  parties.reserve(latest_.size() + 1);
  parties.push_back({&kWorld, &world});
  for (const auto& name : names_) {
    const auto it = latest_.find(name);
    if (it == latest_.end()) {
      if (fail(name + ": no report yet (not started, or not in this domain)")) return false;
      continue;
    }
    if (is_outranked(name)) continue;  // a standby while its primary lives, or a dead primary
    const auto& p = it->second;
    if (!p.active && fail(name + ": not active yet")) return false;
    if (p.busy > 0 && fail(name + ": " + std::to_string(p.busy) + " job(s) in flight on its worker threads")) return false;
    if (loops && p.next_wake_ns <= t_ns &&
        fail(name + ": periodic step or timer due at " + seconds(p.next_wake_ns) + " not done yet")) {
      return false;
    }
    parties.push_back({&it->first, &p.endpoints});
  }
  for (const Party& writer_party : parties) {
    for (const WriterProgress& w : writer_party.endpoints->writers) {
      for (const Party& reader_party : parties) {
        for (const ReaderProgress& r : reader_party.endpoints->readers) {
          if (r.topic != w.topic) continue;
          const uint64_t* before_match = find(w.matched_readers, r.guid);
          const uint64_t* taken = find(r.matched_writers, w.guid);
          if (before_match == nullptr || taken == nullptr) {
            if (fail(*reader_party.name + "'s reader of " + r.topic + " and " + *writer_party.name +
                     "'s writer are not matched yet (incompatible QoS? see the error above)")) {
              return false;
            }
            continue;
          }
          const auto after = owed_after_.find(w.guid);
          // A standby that took over: a reader owes it nothing until it has taken one of its new
          // samples. Its DDS owner changes when the raised strength reaches it (discovery
          // traffic, not the data's path) or its deadline passes the dead owner by; a sample that
          // came before that was dropped by DDS and will never be taken.
          if (after != owed_after_.end() && *taken <= after->second) continue;
          const uint64_t not_owed = std::max(*before_match, after == owed_after_.end() ? 0 : after->second);
          if (w.written > not_owed && *taken < w.written &&
              fail(*reader_party.name + " has not taken " + std::to_string(w.written - std::max(*taken, not_owed)) +
                   " sample(s) of " + w.topic + " from " + *writer_party.name)) {
            return false;
          }
        }
      }
    }
  }
  return ok;
}

}  // namespace ajar::sim
