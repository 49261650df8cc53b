#include "ajar/planner/pattern.hpp"

#include <algorithm>

namespace ajar::planner {

const char* to_string(SubOp op) {
  switch (op) {
    case SubOp::kGrasp: return "grasp";
    case SubOp::kHook: return "hook";
    case SubOp::kTwist: return "twist";
    case SubOp::kRotateLever: return "rotate_lever";
    case SubOp::kRotateKnob: return "rotate_knob";
    case SubOp::kPull: return "pull";
    case SubOp::kPush: return "push";
  }
  return "?";
}

namespace {

std::string side_name(HandleType type, Direction d, int side) {
  if (side == 0) return "none";
  if (type == HandleType::kLever && d == Direction::kPush) return side > 0 ? "left" : "right";
  if (type == HandleType::kLever) return side > 0 ? "down" : "up";
  return side > 0 ? "ccw" : "cw";
}

bool has_sides(HandleType type) { return type == HandleType::kLever || type == HandleType::kKnob; }

}  // namespace

Variant make_variant(HandleType type, Direction d, int side) {
  Variant v;
  v.direction = d;
  v.side = has_sides(type) ? side : 0;
  const bool push = d == Direction::kPush;
  switch (type) {
    case HandleType::kLever:
      v.ops = push ? std::vector<SubOp>{SubOp::kHook, SubOp::kTwist, SubOp::kPush}
                   : std::vector<SubOp>{SubOp::kGrasp, SubOp::kRotateLever, SubOp::kPull};
      break;
    case HandleType::kKnob:
      v.ops = {SubOp::kGrasp, SubOp::kRotateKnob, push ? SubOp::kPush : SubOp::kPull};
      break;
    default:
      v.ops = {SubOp::kGrasp, push ? SubOp::kPush : SubOp::kPull};
      break;
  }
  v.name = std::string(to_string(d)) + "/" + side_name(type, d, v.side);
  return v;
}

int BuiltinPatterns::score(const std::string& key) const {
  auto it = prior_.find(key);
  return it == prior_.end() ? 0 : it->second;
}

std::vector<Variant> BuiltinPatterns::variants(HandleType type, Direction requested,
                                               const DoorView& door) const {
  const std::string t = to_string(type);
  std::vector<Direction> dirs;
  if (requested == Direction::kPush || requested == Direction::kPull) {
    dirs = {requested};
  } else {
    Direction first = type == HandleType::kLever ? Direction::kPush : Direction::kPull;
    Direction second = first == Direction::kPush ? Direction::kPull : Direction::kPush;
    // Prior knowledge: the direction that worked more often for this type goes first.
    if (score(t + "/" + to_string(second)) > score(t + "/" + to_string(first))) std::swap(first, second);
    dirs = {first, second};
  }
  auto first_side = [&](Direction d) {
    int side = 1;
    if (type == HandleType::kLever && d == Direction::kPush && door.hinge_side == 2) side = -1;
    const std::string key = t + "/" + to_string(d) + "/";
    Variant a = make_variant(type, d, side), b = make_variant(type, d, -side);
    if (score(key + b.name) > score(key + a.name)) side = -side;
    return side;
  };
  std::vector<Variant> out;
  if (!has_sides(type)) {
    for (Direction d : dirs) out.push_back(make_variant(type, d, 0));
    return out;
  }
  // Interleave: d1/s1, d2/s1, d1/s2, d2/s2.
  std::vector<int> sides;
  for (Direction d : dirs) sides.push_back(first_side(d));
  for (int round = 0; round < 2; ++round)
    for (std::size_t i = 0; i < dirs.size(); ++i)
      out.push_back(make_variant(type, dirs[i], round == 0 ? sides[i] : -sides[i]));
  return out;
}

void BuiltinPatterns::record(HandleType type, const Variant& v, bool success) {
  const std::string t = to_string(type);
  const int delta = success ? 1 : -1;
  prior_[t + "/" + to_string(v.direction)] += delta;
  prior_[t + "/" + to_string(v.direction) + "/" + v.name] += delta;
}

}  // namespace ajar::planner
