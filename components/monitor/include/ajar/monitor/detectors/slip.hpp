// SLIP (seed 002 Procedure 2, CHECKEXCEPTION): both finger totals below slip_force_threshold for
// slip_persistence while the planner holds the handle in a phase that loads it. A mistake, not
// final: the planner backs off and retries, so a new grasp may slip again.
#pragma once

#include <optional>

#include "ajar/monitor/settings.hpp"
#include "ajar/monitor/types.hpp"

namespace ajar::monitor {

class SlipDetector {
 public:
  explicit SlipDetector(const MonitorSettings& s)
      : threshold_(s.slip_force_threshold), persistence_(s.slip_persistence) {}

  // force_a, force_b: tactile/features finger totals [N], empty before the first sample.
  // now [s] on the node's clock, >= 0. Raised once per grasp: releasing the handle re-arms it.
  std::optional<Finding> step(const TaskView& t, std::optional<double> force_a,
                              std::optional<double> force_b, double now);

 private:
  double threshold_;    // [N]
  double persistence_;  // [s]
  bool raised_ = false;
  double low_since_ = -1.0;  // [s] both fingers low since; < 0 = not low
};

}  // namespace ajar::monitor
