// Summary statistics of an eval campaign (idl/config/eval.proto GroupSummary): rates over the
// openable and the locked-or-blocked trials, mean and p90 (nearest rank) of the time to open over
// the opened trials, p90 and max of the peak handle force over every trial; for all trials and
// per handle type, direction, fixture and strategy (groups sorted by key).
#pragma once

#include <vector>

#include "config/eval.pb.h"

namespace ajar::eval {

/// Nearest-rank percentile (p in (0, 100]) of `values`; 0 when empty.
double percentile(std::vector<double> values, double p);

ajar::config::GroupSummary summarize_group(const std::vector<const ajar::config::Trial*>& trials, const std::string& key);

/// The summary of report.trials(); wall times are summed separately (the only run-dependent figures).
ajar::config::Summary summarize(const ajar::config::EvalReport& report);

}  // namespace ajar::eval
