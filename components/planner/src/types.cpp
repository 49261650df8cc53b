#include "ajar/planner/types.hpp"

namespace ajar::planner {

bool parse_strategy(const std::string& s, Strategy fallback, Strategy& out) {
  if (s.empty()) { out = fallback; return true; }
  if (s == "fused") { out = Strategy::kFused; return true; }
  if (s == "ft_only") { out = Strategy::kFtOnly; return true; }
  if (s == "tactile_only") { out = Strategy::kTactileOnly; return true; }
  return false;
}

bool parse_direction(const std::string& s, Direction& out) { return task::parse(s, out); }

HandleType parse_handle_type(const std::string& s) {
  if (s == "lever") return HandleType::kLever;
  if (s == "knob") return HandleType::kKnob;
  if (s == "pull") return HandleType::kPull;
  if (s == "bar") return HandleType::kBar;
  return HandleType::kUnknown;
}

const char* to_string(Strategy s) {
  switch (s) {
    case Strategy::kFused: return "fused";
    case Strategy::kFtOnly: return "ft_only";
    case Strategy::kTactileOnly: return "tactile_only";
  }
  return "?";
}

const char* to_string(HandleType t) {
  switch (t) {
    case HandleType::kLever: return "lever";
    case HandleType::kKnob: return "knob";
    case HandleType::kPull: return "pull";
    case HandleType::kBar: return "bar";
    case HandleType::kUnknown: return "unknown";
  }
  return "?";
}

}  // namespace ajar::planner
