#include "ajar/monitor/detectors/locked.hpp"

#include <algorithm>

namespace ajar::monitor {

void LockedDetector::close_variant() {
  if (current_.empty()) return;
  const VariantRecord& r = variants_[current_];
  if (r.peak >= locked_force_ && !r.motion) failed_.insert(current_);
}

bool LockedDetector::locked_now(uint32_t variants_total) const {
  // Failed variants are distinct (a set), so two that count are two that differ.
  std::size_t counted = 0;
  for (const auto& v : failed_) {
    auto it = variants_.find(v);
    if (it != variants_.end() && !it->second.wrong_direction) ++counted;
  }
  if (counted >= 2) return true;
  // Every variant of the pattern failed, mistakes included.
  return variants_total > 0 && failed_.size() >= variants_total;
}

std::optional<Finding> LockedDetector::step(const TaskView& t, const TaskView& prev, double force,
                                            bool moved) {
  std::optional<Finding> found;
  const bool is_active = active(t.phase);
  const bool ended = t.variant != current_ || (t.phase == Phase::kRetreat && prev.phase != Phase::kRetreat) ||
                     (!is_active && active(prev.phase));
  if (ended) {
    close_variant();
    current_ = is_active ? t.variant : VariantId{};
    if (locked_now(t.variants_total)) {
      // Listed by name ("pull/down" before "push/left"), as people read them.
      std::map<std::string, double> peaks;
      for (const auto& v : failed_) peaks[to_string(v)] = variants_[v].peak;
      std::string list;
      for (const auto& [name, peak] : peaks)
        list += (list.empty() ? "" : ", ") + name + " (" + format_number(peak) + " N)";
      found = Finding{EventKind::kLocked, true, "ft/wrench_world, door/motion",
                      "force reached locked_force " + format_number(locked_force_) +
                          " N without door motion on: " + list};
    }
  }
  if (!current_.empty() && acting(t.phase)) {
    VariantRecord& r = variants_[current_];
    r.peak = std::max(r.peak, force);
    if (moved) r.motion = true;
  }
  return found;
}

}  // namespace ajar::monitor
