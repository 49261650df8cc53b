// LOCKED (seed 001 VI-D, seed 002 II-C.3; an environment exception): the planner tries the
// variants of the door-opening pattern (direction x side, e.g. push with the left tip) one after
// the other. A variant failed when |F| reached locked_force while it acted on the handle or door
// without door motion. The door is locked when two failed variants differ (both tips or both
// turning senses of one direction, or both directions), not counting variants that were
// wrong-direction mistakes, or when every variant of the pattern failed, mistakes included.
// Decided when a variant ends (the planner switches variant, retreats, or ends the task); reported
// at every such end once the condition holds; the monitor sends one final event per task.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>

#include "ajar/monitor/settings.hpp"
#include "ajar/monitor/types.hpp"

namespace ajar::monitor {

class LockedDetector {
 public:
  explicit LockedDetector(const MonitorSettings& s) : locked_force_(s.locked_force) {}

  // prev: the task/status of the previous step. force: |F| [N] of ft/wrench_world (world frame),
  // the largest since the last step. moved: the door moved in this step (the monitor's test).
  std::optional<Finding> step(const TaskView& t, const TaskView& prev, double force, bool moved);
  // A WRONG_DIRECTION on `variant`: its failure was the planner's mistake, not the door.
  void mark_wrong_direction(const VariantId& variant) { variants_[variant].wrong_direction = true; }

  // The variant acting now; empty outside a task.
  const VariantId& current_variant() const { return current_; }
  const std::set<VariantId>& failed_variants() const { return failed_; }

 private:
  struct VariantRecord {
    double peak = 0.0;  // [N] largest |F| while acting
    bool motion = false;
    bool wrong_direction = false;
  };
  void close_variant();
  bool locked_now(uint32_t variants_total) const;

  double locked_force_;  // [N]
  VariantId current_;
  std::map<VariantId, VariantRecord> variants_;
  std::set<VariantId> failed_;
};

}  // namespace ajar::monitor
