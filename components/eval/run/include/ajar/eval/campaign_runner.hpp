// `ajar eval`'s campaign: draws (or takes) the worlds, plans the trials (campaign.hpp), runs the
// shard's share `jobs` at a time, each trial in its own DDS domain (`domain` + a free slot, claimed
// with the same lock files as the tests' domains, tests/support/domains.hpp, so a test and an eval
// never share one), prints a progress line per trial on `progress`, and returns the report.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "config/eval.pb.h"

namespace ajar::eval {

struct CampaignOptions {
  uint64_t seed = 1;
  uint32_t worlds = 0;                  // random worlds to draw (or world_files)
  std::vector<std::string> world_files;
  std::string strategy = "fused";       // or "all"
  std::string perception = "geometric";
  std::string knowledge_base;           // for recognition
  double sim_time_limit = 90;           // [s] per trial
  std::string shard;                    // "K/M"
  std::string deployment = "deployments/sim.pbtxt";
  std::string robot = "hw_emulators/worlds/robots/iiwa14_mobile.pbtxt";  // of random worlds
  std::string report_dir = "eval_report";
  uint32_t jobs = 1;
  int domain = 150;                     // first DDS domain of the trials
  uint32_t kinect_downsample = 2;
  bool trace = true;
  // The report of an earlier run of the same campaign (`ajar eval --resume`): its trials are kept
  // and not run again, but for those with an `error` (they did not run). Its options must be
  // these (EvalError otherwise): a campaign stopped by a crash, a signal or the end of a session
  // is finished later without losing what it measured.
  std::optional<ajar::config::EvalReport> resume;
};

/// Throws EvalError for bad options (missing files, bad shard, unknown strategy); a trial that
/// fails to run is a FAILED trial with its `error`, not an exception. `on_trial` gets the report
/// so far (trials done, summary) after each trial, so a campaign cut short leaves its results;
/// `cancel`, once set, stops the running trials and starts no new one.
ajar::config::EvalReport run_campaign(const CampaignOptions& options, std::ostream& progress,
                                      const std::function<void(const ajar::config::EvalReport&)>& on_trial = {},
                                      const std::atomic<bool>* cancel = nullptr);

}  // namespace ajar::eval
