// An eval campaign without DDS: which trials it has (worlds x strategies), which of them a shard
// runs, the seeds, the designated point a person gives, and the JSON files (protobuf's JSON
// mapping, snake_case) that shards write and `ajar eval merge` joins.
//
// Trial i of a campaign of W worlds and S strategies is world i / S with strategy i % S (so the
// strategies of one world run next to each other). Random world k (0-based) of seed s is
// `ajar world random --seed world_seed(s, k)`.
#pragma once

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "ajar/sim/world_truth.hpp"
#include "config/eval.pb.h"

namespace ajar::eval {

class EvalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Shard {
  uint32_t index = 0;  // K, 0 <= K < count
  uint32_t count = 1;  // M
  bool selects(uint32_t trial) const { return trial % count == index; }
};

/// "K/M" with 0 <= K < M (empty: 0/1, every trial). Throws EvalError saying what is wrong.
Shard parse_shard(const std::string& spec);

/// The seed of random world k (0-based) of campaign seed s.
uint64_t world_seed(uint64_t campaign_seed, uint32_t k);

/// "fused", "ft_only", "tactile_only" or "all" (the three); throws EvalError otherwise.
std::vector<std::string> parse_strategies(const std::string& spec);
/// "geometric", "recognition" or "colour"; throws EvalError otherwise.
void check_perception(const std::string& strategy);

/// The point a person designates: the true grip point plus an offset uniform in the 2 cm ball,
/// drawn from `seed` (the same seed, the same point). [m] in W.
std::array<double, 3> designated_point(const ajar::sim::HandleTruth& truth, uint64_t seed);

/// Reads / writes an EvalReport as JSON. Throws EvalError naming the file.
ajar::config::EvalReport read_report(const std::string& path);
void write_report(const ajar::config::EvalReport& report, const std::string& path);
std::string to_json(const google::protobuf::Message& message);

/// Joins shard reports: same campaign (seed, worlds, files, strategies, perception, limit and
/// total trials) or EvalError; every trial index once or EvalError; trials sorted by index, the
/// summary recomputed, options.shard cleared.
ajar::config::EvalReport merge(const std::vector<ajar::config::EvalReport>& parts);

/// A copy with every wall_* field zeroed: what two runs with the same seed and options must share.
ajar::config::EvalReport without_wall_times(const ajar::config::EvalReport& report);

}  // namespace ajar::eval
