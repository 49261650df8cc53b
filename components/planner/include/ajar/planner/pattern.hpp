// Door-opening patterns (seed 002 II-B): per handle type, the sequence of sub-operations and the
// order in which the variants (direction x tip or turning sense) are tried, using prior knowledge
// of what worked before for that type. The planner asks a PatternSource, so a knowledge base
// (idl/config/knowledge_base.proto, filled by perception) can replace the built-in table.
#pragma once

#include <map>
#include <optional>
#include <tuple>
#include <string>
#include <vector>

#include "ajar/planner/types.hpp"

namespace ajar::planner {

using task::Operation;
using task::Side;

struct Variant {
  Direction direction = Direction::kPull;  // kPush or kPull
  // Hook: left or right tip (seen from the robot). Grasped lever: free end down or up. Knob:
  // counter-clockwise or clockwise seen from the robot. kNone: the handle type has no choice.
  Side side = Side::kNone;
  std::vector<Operation> ops;
  task::VariantId id() const { return {direction, side}; }
  std::string name() const { return task::to_string(id()); }  // "push/left", "pull/none", ...
};

// What prior knowledge counts: a direction for a handle type, or one side of that direction.
struct PriorKey {
  HandleType handle = HandleType::kUnknown;
  Direction direction = Direction::kPush;
  std::optional<Side> side;  // none: the direction as a whole
  friend bool operator<(const PriorKey& a, const PriorKey& b) {
    return std::tie(a.handle, a.direction, a.side) < std::tie(b.handle, b.direction, b.side);
  }
  friend bool operator==(const PriorKey& a, const PriorKey& b) {
    return a.handle == b.handle && a.direction == b.direction && a.side == b.side;
  }
};
// "lever/push", "knob/pull/ccw", for logs and files; parse_prior_key is its inverse.
std::string to_string(const PriorKey& k);
bool parse_prior_key(const std::string& s, PriorKey& out);

class PatternSource {
 public:
  virtual ~PatternSource() = default;
  // Variants to try for this handle, best first. `requested` kPush/kPull restricts the direction.
  virtual std::vector<Variant> variants(HandleType type, Direction requested,
                                        const DoorView& door) const = 0;
  // Prior knowledge update after an attempt (seed 002 II-B.2).
  virtual void record(HandleType type, const Variant& v, bool success) = 0;
};

// The built-in table: every type pulls first (seeds 000, 002), the prior's direction first once
// it knows one. A lever of unknown direction is grasped first: per turning sense (down, then up)
// the grasped pull and the grasped push, the second done in place when the first is refused;
// then seed 001's hook and twist push on both tips. A push asked for on a lever starts with seed
// 001's two tips (the first the free end on the hinge side, left when the hinge is unknown), then
// the grasped pushes down and up. Other types interleave the directions so that failing both
// sides of one direction or both directions means the door is locked (seed 001 VI-D).
class BuiltinPatterns : public PatternSource {
 public:
  std::vector<Variant> variants(HandleType type, Direction requested,
                                const DoorView& door) const override;
  void record(HandleType type, const Variant& v, bool success) override;
  // Net successes (successes - failures) per direction and per side of a direction.
  const std::map<PriorKey, int>& prior() const { return prior_; }
  // Starts from knowledge gathered elsewhere (e.g. a knowledge base file), same keys.
  void set_prior(std::map<PriorKey, int> prior) { prior_ = std::move(prior); }

 private:
  int score(const PriorKey& key) const;
  std::map<PriorKey, int> prior_;
};

// The variant of `type` in direction `d` on its first side (sign > 0: left tip, free end down,
// counter-clockwise), the other (< 0), or none (0, or a type without sides).
Variant make_variant(HandleType type, Direction d, int sign);
// A lever pushed the way a pull works it: grasped, its free end turned to `side` (kUp or kDown),
// the door pushed with the grasped handle along its arc.
Variant make_grasped_lever_push(Side side);

}  // namespace ajar::planner
