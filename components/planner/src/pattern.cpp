#include "ajar/planner/pattern.hpp"

#include <algorithm>

namespace ajar::planner {

namespace {

Side side_of(HandleType type, Direction d, int sign) {
  if (sign == 0) return Side::kNone;
  if (type == HandleType::kLever && d == Direction::kPush) return sign > 0 ? Side::kLeft : Side::kRight;
  if (type == HandleType::kLever) return sign > 0 ? Side::kDown : Side::kUp;
  return sign > 0 ? Side::kCounterClockwise : Side::kClockwise;
}

bool has_sides(HandleType type) { return type == HandleType::kLever || type == HandleType::kKnob; }

}  // namespace

std::string to_string(const PriorKey& k) {
  std::string s = std::string(to_string(k.handle)) + "/" + task::to_string(k.direction);
  if (k.side) s += std::string("/") + task::to_string(*k.side);
  return s;
}

bool parse_prior_key(const std::string& s, PriorKey& out) {
  std::vector<std::string> parts;
  for (std::size_t start = 0;;) {
    const std::size_t slash = s.find('/', start);
    parts.push_back(s.substr(start, slash == std::string::npos ? std::string::npos : slash - start));
    if (slash == std::string::npos) break;
    start = slash + 1;
  }
  if (parts.size() < 2 || parts.size() > 3) return false;
  PriorKey k;
  k.handle = parse_handle_type(parts[0]);
  if (k.handle == HandleType::kUnknown && parts[0] != to_string(HandleType::kUnknown)) return false;
  if (!task::parse(parts[1], k.direction) || k.direction == Direction::kAuto) return false;
  if (parts.size() == 3) {
    Side side;
    if (!task::parse(parts[2], side)) return false;
    k.side = side;
  }
  out = k;
  return true;
}

Variant make_variant(HandleType type, Direction d, int sign) {
  Variant v;
  v.direction = d;
  v.side = has_sides(type) ? side_of(type, d, sign) : Side::kNone;
  const bool push = d == Direction::kPush;
  switch (type) {
    case HandleType::kLever:
      v.ops = push ? std::vector<Operation>{Operation::kHook, Operation::kTwist, Operation::kPush}
                   : std::vector<Operation>{Operation::kGrasp, Operation::kRotateLever, Operation::kPull};
      break;
    case HandleType::kKnob:
      v.ops = {Operation::kGrasp, Operation::kRotateKnob, push ? Operation::kPush : Operation::kPull};
      break;
    default:
      v.ops = {Operation::kGrasp, push ? Operation::kPush : Operation::kPull};
      break;
  }
  return v;
}

Variant make_grasped_lever_push(Side side) {
  Variant v;
  v.direction = Direction::kPush;
  v.side = side;
  v.ops = {Operation::kGrasp, Operation::kRotateLever, Operation::kPush};
  return v;
}

int BuiltinPatterns::score(const PriorKey& key) const {
  auto it = prior_.find(key);
  return it == prior_.end() ? 0 : it->second;
}

std::vector<Variant> BuiltinPatterns::variants(HandleType type, Direction requested,
                                               const DoorView& door) const {
  std::vector<Direction> dirs;
  if (requested == Direction::kPush || requested == Direction::kPull) {
    dirs = {requested};
  } else {
    // Pull first for every type (a lever's grasped pull pushes in place when refused, below).
    Direction first = Direction::kPull, second = Direction::kPush;
    // Prior knowledge: the direction that worked more often for this type goes first.
    if (score({type, second, std::nullopt}) > score({type, first, std::nullopt})) std::swap(first, second);
    dirs = {first, second};
  }
  auto first_sign = [&](Direction d) {
    int sign = 1;
    if (type == HandleType::kLever && d == Direction::kPush && door.hinge_side == 2) sign = -1;
    const Variant a = make_variant(type, d, sign), b = make_variant(type, d, -sign);
    if (score({type, d, b.side}) > score({type, d, a.side})) sign = -sign;
    return sign;
  };
  std::vector<Variant> out;
  if (!has_sides(type)) {
    for (Direction d : dirs) out.push_back(make_variant(type, d, 0));
    return out;
  }
  if (type == HandleType::kLever && requested != Direction::kPush) {
    // A lever of unknown direction: grasped first. The grasped turn, then the pull; a door that
    // does not come (probe_force within probe_travel) is pushed at once with the same grasp
    // (Planner::switch_direction_in_place takes the next variant when it differs in direction
    // only), so one grasp per turning sense finds the direction. Seed 001's hook and twist push
    // comes after, on both tips. Measured 2026-12-21 on 25 worlds of `ajar eval --worlds 100
    // --seed 1 --shard 1/4`: pushed first, 6 of 8 openable lever push doors ended unopened (the
    // push met 35 N at once: the lever let go after the twist, the latch caught again) and the
    // grasped pull/down that followed, refused, went on to the twist of the other tip, never to
    // a grasped push with the lever held down.
    const int pull_sign = first_sign(Direction::kPull);
    for (int round = 0; round < 2; ++round) {
      const Variant pull = make_variant(type, Direction::kPull, round == 0 ? pull_sign : -pull_sign);
      for (Direction d : dirs) out.push_back(d == Direction::kPull ? pull : make_grasped_lever_push(pull.side));
    }
    if (std::find(dirs.begin(), dirs.end(), Direction::kPush) != dirs.end()) {
      const int tip = first_sign(Direction::kPush);
      out.push_back(make_variant(type, Direction::kPush, tip));
      out.push_back(make_variant(type, Direction::kPush, -tip));
    }
    return out;
  }
  // Interleave: d1/s1, d2/s1, d1/s2, d2/s2.
  std::vector<int> signs;
  for (Direction d : dirs) signs.push_back(first_sign(d));
  for (int round = 0; round < 2; ++round)
    for (std::size_t i = 0; i < dirs.size(); ++i)
      out.push_back(make_variant(type, dirs[i], round == 0 ? signs[i] : -signs[i]));
  // A push asked for on a lever: seed 001's hook and twist on both tips first. Its twist only
  // pushes the free end down; a lever that unlatches upwards, or one the twist lets go of, needs
  // the grasped turn and the grasped push, down and up (seen: such a door reported LOCKED after
  // both tips and both pulls).
  if (type == HandleType::kLever) {
    out.push_back(make_grasped_lever_push(Side::kDown));
    out.push_back(make_grasped_lever_push(Side::kUp));
  }
  return out;
}

void BuiltinPatterns::record(HandleType type, const Variant& v, bool success) {
  const int delta = success ? 1 : -1;
  prior_[{type, v.direction, std::nullopt}] += delta;
  prior_[{type, v.direction, v.side}] += delta;
}

}  // namespace ajar::planner
