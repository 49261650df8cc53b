#include "ajar/monitor/detectors/locked.hpp"

#include <algorithm>
#include <utility>
#include <vector>

namespace ajar::monitor {
namespace {

// "push/left" -> {"push", "left"}
std::pair<std::string, std::string> split_variant(const std::string& v) {
  const auto slash = v.find('/');
  if (slash == std::string::npos) return {v, ""};
  return {v.substr(0, slash), v.substr(slash + 1)};
}

}  // namespace

void LockedDetector::close_variant() {
  if (current_.empty()) return;
  const VariantRecord& r = variants_[current_];
  if (r.peak >= locked_force_ && !r.motion) failed_.insert(current_);
}

bool LockedDetector::locked_now(uint32_t variants_total) const {
  std::vector<std::pair<std::string, std::string>> counted;
  for (const auto& v : failed_) {
    auto it = variants_.find(v);
    if (it != variants_.end() && !it->second.wrong_direction) counted.push_back(split_variant(v));
  }
  for (std::size_t i = 0; i < counted.size(); ++i)
    for (std::size_t j = i + 1; j < counted.size(); ++j)
      if (counted[i].first != counted[j].first || counted[i].second != counted[j].second) return true;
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
    current_ = is_active ? t.variant : std::string();
    if (locked_now(t.variants_total)) {
      std::string list;
      for (const auto& v : failed_)
        list += (list.empty() ? "" : ", ") + v + " (" + format_number(variants_[v].peak) + " N)";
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
