#include "ajar/eval/campaign.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>

#include <google/protobuf/util/json_util.h>

#include "ajar/eval/summary.hpp"

namespace ajar::eval {

Shard parse_shard(const std::string& spec) {
  if (spec.empty()) return {};
  const auto slash = spec.find('/');
  auto number = [&](const std::string& s, const char* what) -> uint32_t {
    if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos || s.size() > 9) {
      throw EvalError("--shard '" + spec + "': " + what + " '" + s + "' is not a whole number (use K/M, 0 <= K < M)");
    }
    return static_cast<uint32_t>(std::stoul(s));
  };
  if (slash == std::string::npos) throw EvalError("--shard '" + spec + "': expected K/M, e.g. 0/4 (0 <= K < M)");
  Shard s;
  s.index = number(spec.substr(0, slash), "K");
  s.count = number(spec.substr(slash + 1), "M");
  if (s.count == 0) throw EvalError("--shard '" + spec + "': M must be at least 1");
  if (s.index >= s.count) {
    throw EvalError("--shard '" + spec + "': K must be below M (shards are 0-based: 0/" + std::to_string(s.count) +
                    " to " + std::to_string(s.count - 1) + "/" + std::to_string(s.count) + ")");
  }
  return s;
}

uint64_t world_seed(uint64_t campaign_seed, uint32_t k) { return campaign_seed * 100000 + k + 1; }

std::vector<std::string> parse_strategies(const std::string& spec) {
  if (spec == "all") return {"ft_only", "tactile_only", "fused"};
  if (spec == "fused" || spec == "ft_only" || spec == "tactile_only") return {spec};
  throw EvalError("--strategy '" + spec + "': use fused, ft_only, tactile_only or all");
}

void check_perception(const std::string& s) {
  if (s != "geometric" && s != "recognition" && s != "colour") {
    throw EvalError("--perception '" + s + "': use geometric, recognition or colour");
  }
}

std::array<double, 3> designated_point(const ajar::sim::HandleTruth& truth, uint64_t seed) {
  std::mt19937_64 rng(seed ^ 0x9e3779b97f4a7c15ull);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double d[3];
  do {  // uniform in the unit ball (rejection)
    for (double& x : d) x = u(rng);
  } while (d[0] * d[0] + d[1] * d[1] + d[2] * d[2] > 1.0);
  constexpr double kRadius = 0.02;  // [m] "within 2 cm of the grip point"
  return {truth.grip_point_W[0] + kRadius * d[0], truth.grip_point_W[1] + kRadius * d[1],
          truth.grip_point_W[2] + kRadius * d[2]};
}

std::string to_json(const google::protobuf::Message& m) {
  google::protobuf::util::JsonPrintOptions o;
  o.add_whitespace = true;
  o.preserve_proto_field_names = true;  // snake_case, as the files on disk are
  o.always_print_primitive_fields = true;
  std::string out;
  const auto status = google::protobuf::util::MessageToJsonString(m, &out, o);
  if (!status.ok()) throw EvalError("JSON: " + status.ToString());
  return out;
}

ajar::config::EvalReport read_report(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw EvalError(path + ": cannot open");
  std::stringstream text;
  text << in.rdbuf();
  ajar::config::EvalReport r;
  const auto status = google::protobuf::util::JsonStringToMessage(text.str(), &r);
  if (!status.ok()) throw EvalError(path + ": not an `ajar eval` JSON report: " + status.ToString());
  return r;
}

void write_report(const ajar::config::EvalReport& report, const std::string& path) {
  const auto dir = std::filesystem::path(path).parent_path();
  std::error_code ec;
  if (!dir.empty()) std::filesystem::create_directories(dir, ec);
  std::ofstream out(path);
  if (!out) throw EvalError(path + ": cannot write");
  out << to_json(report);
  if (!out) throw EvalError(path + ": write failed");
}

namespace {
std::string campaign_of(const ajar::config::EvalOptions& o) {
  ajar::config::EvalOptions c = o;
  c.clear_shard();
  return c.SerializeAsString();
}
}  // namespace

ajar::config::EvalReport merge(const std::vector<ajar::config::EvalReport>& parts) {
  if (parts.empty()) throw EvalError("merge: no reports given");
  ajar::config::EvalReport out;
  *out.mutable_options() = parts.front().options();
  out.mutable_options()->clear_shard();
  std::map<uint32_t, const ajar::config::Trial*> by_index;
  for (size_t i = 0; i < parts.size(); ++i) {
    if (campaign_of(parts[i].options()) != campaign_of(parts.front().options())) {
      throw EvalError("merge: report " + std::to_string(i + 1) +
                      " is of another campaign (seed, worlds, strategies, perception, limit or deployment differ)");
    }
    for (const auto& t : parts[i].trials()) {
      if (!by_index.emplace(t.index(), &t).second) {
        throw EvalError("merge: trial " + std::to_string(t.index()) + " is in more than one report (overlapping shards?)");
      }
    }
  }
  for (const auto& [i, t] : by_index) *out.add_trials() = *t;
  *out.mutable_summary() = summarize(out);
  return out;
}

ajar::config::EvalReport without_wall_times(const ajar::config::EvalReport& report) {
  ajar::config::EvalReport r = report;
  for (auto& t : *r.mutable_trials()) t.clear_wall_time();
  r.mutable_summary()->clear_wall_time_total();
  r.mutable_summary()->clear_wall_time_mean();
  return r;
}

}  // namespace ajar::eval
