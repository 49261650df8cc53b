// Door-opening patterns (seed 002 II-B): per handle type, the sequence of sub-operations and the
// order in which the variants (direction x tip or turning sense) are tried, using prior knowledge
// of what worked before for that type. The planner asks a PatternSource, so a knowledge base
// (idl/config/knowledge_base.proto, filled by perception) can replace the built-in table.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "ajar/planner/types.hpp"

namespace ajar::planner {

enum class SubOp {
  kGrasp,        // seed 000 VI: coarse, fine, close (Procedure 1), align, depart
  kHook,         // seed 001 VI-B: reach until contact with the door, back off, down onto the tip
  kTwist,        // seed 001 VI-C: line at +-twist_angle from vertical with the bang-bang push
  kRotateLever,  // grasped lever: arc about the lever pivot (normal to the door)
  kRotateKnob,   // seed 002 II-B.3: arc about the knob axis
  kPull,         // seed 000 VII: pull back along -z_G with the fused loops
  kPush,         // seed 001 VI-D: straight line until push_distance or push_force_limit
};
const char* to_string(SubOp op);

struct Variant {
  Direction direction = Direction::kPull;  // kPush or kPull
  // Hook: +1 left tip, -1 right tip (seen from the robot). Grasped lever: +1 free end down,
  // -1 up. Knob: +1 counter-clockwise seen from the robot, -1 clockwise. 0: no choice.
  int side = 0;
  std::vector<SubOp> ops;
  std::string name;  // "<direction>/<side>", e.g. "push/left", "pull/down", "pull/none"
};

class PatternSource {
 public:
  virtual ~PatternSource() = default;
  // Variants to try for this handle, best first. `requested` kPush/kPull restricts the direction.
  virtual std::vector<Variant> variants(HandleType type, Direction requested,
                                        const DoorView& door) const = 0;
  // Prior knowledge update after an attempt (seed 002 II-B.2).
  virtual void record(HandleType type, const Variant& v, bool success) = 0;
};

// The built-in table: lever push first (seed 001), knob / pull handle / bar pull first (seeds
// 000, 002); the first lever tip is the free end on the hinge side (seed 001's heuristic), left
// when the hinge is unknown. Directions are interleaved so that failing both tips of one
// direction or both directions means the door is locked (seed 001 VI-D).
class BuiltinPatterns : public PatternSource {
 public:
  std::vector<Variant> variants(HandleType type, Direction requested,
                                const DoorView& door) const override;
  void record(HandleType type, const Variant& v, bool success) override;
  // Net successes (successes - failures) per "type/direction" and "type/direction/side" key.
  const std::map<std::string, int>& prior() const { return prior_; }
  // Starts from knowledge gathered elsewhere (e.g. a knowledge base file), same keys.
  void set_prior(std::map<std::string, int> prior) { prior_ = std::move(prior); }

 private:
  int score(const std::string& key) const;
  std::map<std::string, int> prior_;
};

Variant make_variant(HandleType type, Direction direction, int side);

}  // namespace ajar::planner
