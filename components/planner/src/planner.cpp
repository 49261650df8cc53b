// Task management, monitor events, and the operations of an attempt (begin_op, do_op) and the
// retreat; PERCEIVE, APPROACH and CHECK are in planner_phases.cpp, each operation in ops/.
#include "ajar/planner/planner.hpp"
#include "ajar/planner/controllers.hpp"

#include <algorithm>

namespace ajar::planner {

using task::Outcome;

Planner::Planner(PlannerSettings settings, std::unique_ptr<PatternSource> patterns)
    : s_(std::move(settings)),
      patterns_(patterns ? std::move(patterns) : std::make_unique<BuiltinPatterns>()) {}

void Planner::start(const Goal& g, double now) {
  goal_ = g;
  has_goal_ = true;
  max_attempts_ = g.max_attempts > 0 ? g.max_attempts : s_.max_attempts;
  status_ = Status{};
  status_.task_id = g.task_id;
  status_.attempt = 1;
  variants_.clear();
  variant_index_ = 0;
  op_index_ = 0;
  op_ = std::monostate{};
  home_valid_ = false;
  hold_ = false;
  approaches_ = 0;
  looked_back_ = false;
  look_ = Look::kAny;
  mistakes_on_variant_ = 0;
  refused_sides_.clear();
  unmoved_.clear();
  door_ = DoorView{};
  evidence_.door_motion_seen = false;
  enter(Phase::kPerceive, now, "perceive", "new task");
}

void Planner::enter(Phase p, double now, const std::string& sub_op, const std::string& reason) {
  status_.phase = p;
  status_.operation = task::Operation::kNone;
  status_.sub_operation = sub_op;
  status_.reason = reason;
  phase_start_ = now;
}

void Planner::end_task(Phase p, Outcome outcome, const std::string& reason) {
  status_.phase = p;
  status_.operation = task::Operation::kNone;
  status_.outcome = outcome;
  status_.reason = reason;
  status_.sub_operation = "";
  status_.progress = p == Phase::kDone ? 1.0 : status_.progress;
  status_.grasped = status_.grasped && s_.keep_holding_after_success && p == Phase::kDone;
  op_ = std::monostate{};
  out_.finished = true;
}

void Planner::start_retreat(double now, After after, Outcome outcome, const std::string& reason) {
  after_ = after;
  after_outcome_ = outcome;
  after_reason_ = reason;
  status_.grasped = false;
  enter(Phase::kRetreat, now, "release", reason);
  const auto& ops = variant().ops;
  op_.emplace<RetreatOp>(std::find(ops.begin(), ops.end(), task::Operation::kGrasp) != ops.end());
}

void Planner::mistake(double now, const std::string& reason, bool next_variant) {
  if (status_.attempt >= max_attempts_) {
    start_retreat(now, After::kFail, Outcome::kMistakes, reason + "; no attempts left");
    return;
  }
  status_.attempt += 1;
  // One retry of the same variant (a slip can be chance); a second mistake on it moves on: the
  // same handle, pose and variant make the same mistake again (seen: three twists of the default
  // lever, each slipping off its end at 32 N, and the task over with its pull never tried).
  ++mistakes_on_variant_;
  if (mistakes_on_variant_ >= 2) next_variant = true;
  if (next_variant && next_variant_after(variant_index_) < variants_.size()) {
    start_retreat(now, After::kNextVariant, Outcome::kNone, reason);
  } else {
    start_retreat(now, After::kRetry, Outcome::kNone, reason);
  }
}

bool Planner::refused(const Variant& v) const {
  const bool turns = std::find(v.ops.begin(), v.ops.end(), task::Operation::kRotateKnob) != v.ops.end() ||
                     std::find(v.ops.begin(), v.ops.end(), task::Operation::kRotateLever) != v.ops.end();
  return turns && side_refused(v.side);
}

bool Planner::side_refused(Side side) const {
  return std::find(refused_sides_.begin(), refused_sides_.end(), side) != refused_sides_.end();
}

std::size_t Planner::next_variant_after(std::size_t i) const {
  std::size_t next = i + 1;
  while (next < variants_.size() && refused(variants_[next])) ++next;
  return next;
}

bool Planner::lever_locked() const {
  // A lever turns one way (the other refused as a turn); turned so, the door neither came
  // towards the robot nor went away from it: nothing else the pattern holds will move it (seen:
  // a locked lever door refused at 21 and 26 N, then pushed by the hook and twist, whose arm in
  // the scan read as motion, and ended PARTIAL).
  if (door_.type != HandleType::kLever) return false;
  const auto unmoved = [this](Direction d, Side side) {
    return std::find(unmoved_.begin(), unmoved_.end(), task::VariantId{d, side}) != unmoved_.end();
  };
  for (const auto& [turns, refused] : {std::pair{Side::kDown, Side::kUp}, std::pair{Side::kUp, Side::kDown}}) {
    if (side_refused(refused) && !side_refused(turns) && unmoved(Direction::kPull, turns) &&
        unmoved(Direction::kPush, turns))
      return true;
  }
  return false;
}

std::string Planner::lever_locked_reason() const {
  return "the lever turns one way only, and turned so the door neither came nor went: locked";
}

void Planner::turn_refused(double now, const std::string& reason) {
  // Not a mistake by chance but a fact about the handle: no attempt is spent on it, and every
  // variant turning it this way is skipped (a knob that does not turn counter-clockwise will not
  // for a push either).
  patterns_->record(door_.type, variant(), false);
  refused_sides_.push_back(variant().side);
  evidence_.turn_refused = false;
  if (lever_locked()) {
    start_retreat(now, After::kFail, Outcome::kLocked, reason + "; " + lever_locked_reason());
    return;
  }
  if (door_.type == HandleType::kLever && side_refused(Side::kDown) && side_refused(Side::kUp)) {
    // A "lever" that turns neither way is a handle that does not turn: a bar seen with a mount at
    // one end (seen: a drawer's bar, both "turns" twisting the gripper round it). What is left of
    // the pattern is a fixed handle's, grasped and pulled or pushed as it is; later looks that
    // call it a lever are not taken (do_perceive keeps the type the variants were made for).
    door_.type = HandleType::kBar;
    const std::vector<Variant> fixed = patterns_->variants(HandleType::kBar, goal_.direction, door_);
    variants_.erase(variants_.begin() + static_cast<std::ptrdiff_t>(variant_index_) + 1, variants_.end());
    variants_.insert(variants_.end(), fixed.begin(), fixed.end());
  }
  if (turn_again_in_place(now, reason)) return;
  if (next_variant_after(variant_index_) < variants_.size()) {
    start_retreat(now, After::kNextVariant, Outcome::kNone, reason);
  } else {
    start_retreat(now, After::kFail, Outcome::kLocked, reason + "; the handle turned no way it was tried");
  }
}

bool Planner::turn_again_in_place(double now, const std::string& reason) {
  // A lever's refused turn was turned back (RotateOp unwinds it), the handle still held: the next
  // variant of the same direction goes on from its grasp (the other sense, or a fixed handle's
  // pull) instead of letting go, going home and grasping again (18 s, seen on levers that turn
  // up). A knob's refusal is its fingers sliding round it: that grasp is let go.
  const Variant& v = variant();
  if (!status_.grasped || std::find(v.ops.begin(), v.ops.end(), task::Operation::kRotateLever) == v.ops.end())
    return false;
  const std::size_t j = next_variant_after(variant_index_);
  if (j >= variants_.size()) return false;
  const Variant& w = variants_[j];
  if (w.direction != v.direction || w.ops.size() < 2 || w.ops.front() != task::Operation::kGrasp) return false;
  variant_index_ = j;
  mistakes_on_variant_ = 0;
  op_index_ = 1;
  begin_op(now, reason + ": " + w.name() + " instead, still holding the handle");
  return true;
}

bool Planner::switch_direction_in_place(double now) {
  const Variant& v = variant();
  const auto last = v.ops.back();
  if (!status_.grasped || op_index_ + 1 != v.ops.size() || (last != task::Operation::kPull && last != task::Operation::kPush))
    return false;
  const std::size_t j = next_variant_after(variant_index_);
  if (j >= variants_.size()) return false;
  const Variant& w = variants_[j];
  const bool same_but_direction = w.direction != v.direction && w.side == v.side && w.ops.size() == v.ops.size() &&
                                  std::equal(v.ops.begin(), v.ops.end() - 1, w.ops.begin());
  if (!same_but_direction) return false;
  patterns_->record(door_.type, v, false);
  unmoved_.push_back(v.id());
  const std::string reason = status_.reason + ": " + (w.direction == Direction::kPush ? "pushing" : "pulling") +
                             " instead, still holding the handle";
  variant_index_ = j;
  mistakes_on_variant_ = 0;
  begin_op(now, reason);  // op_index_ stays on the last operation: w's push or pull
  return true;
}

void Planner::handle_events(const Inputs& in, double now) {
  for (EventKind e : in.events) {
    if (!running()) return;
    const Phase p = status_.phase;
    const bool acting = p == Phase::kGrasp || p == Phase::kOperateHandle || p == Phase::kOpen ||
                        p == Phase::kCheck;
    switch (e) {
      case EventKind::kSlip:
        // Procedure 2: open the gripper, back to the initial position, redo the task. Not once the
        // opening reached its goal: the door is open, a handle let go in CHECK takes nothing back
        // (seen: the default door pulled past 35 degrees, the fingers then at 0 N, and the retry's
        // way home met the open door at 68 N).
        if (acting && !(p == Phase::kCheck && evidence_.goal_reached)) mistake(now, "monitor: SLIP", false);
        break;
      case EventKind::kWrongDirection:
        if (acting) mistake(now, "monitor: WRONG_DIRECTION", true);
        break;
      case EventKind::kLocked:
        start_retreat(now, After::kFail, Outcome::kLocked, "monitor: LOCKED");
        break;
      case EventKind::kBlocked:
        start_retreat(now, After::kFail, Outcome::kBlocked, "monitor: BLOCKED");
        break;
      case EventKind::kSensorLost:
      case EventKind::kComponentLost:
        // Without the sensors or the arm nothing is safe to do but to hold compliantly.
        hold_ = true;
        end_task(Phase::kFailed, e == EventKind::kSensorLost ? Outcome::kSensorLost : Outcome::kComponentLost,
                 std::string("monitor: ") + to_string(e));
        break;
      default:
        break;
    }
  }
}

Outputs Planner::step(const Inputs& in, double now, double period) {
  out_ = Outputs{};
  const double dt = period > 0.0 ? period : s_.loop_period;
  if (in.goal) start(*in.goal, now);
  if (in.cancel && running()) {
    hold_ = true;
    end_task(Phase::kFailed, Outcome::kCancelled, "cancelled");
  }
  if (running() && !ep_valid_ && in.gripper) {
    // Never a jump: the first equilibrium point is where the arm already is.
    ep_ = in.gripper->X_WG;
    ep_valid_ = true;
  }
  if (running() && !home_valid_ && in.gripper) {
    X_home_ = in.gripper->X_WG;
    home_valid_ = true;
  }
  status_.max_force = std::max(status_.max_force, in.wrench ? in.wrench->force_W.norm() : 0.0);
  handle_events(in, now);
  if (running() && now - phase_start_ > s_.phase_timeout && status_.phase != Phase::kRetreat) {
    start_retreat(now, After::kFail, Outcome::kTimeout,
                  std::string(to_string(status_.phase)) + " took longer than phase_timeout");
  }
  switch (status_.phase) {
    case Phase::kPerceive: do_perceive(in, now); break;
    case Phase::kApproach: do_approach(now, dt); break;
    case Phase::kGrasp:
    case Phase::kOperateHandle:
    case Phase::kOpen: do_op(in, now, dt); break;
    case Phase::kCheck: do_check(in, now); break;
    case Phase::kRetreat: do_retreat(in, now, dt); break;
    default: break;
  }
  // Whatever ended the phase that moved the base (a monitor event, a timeout), the base stops.
  const bool base_commanded = out_.base && (out_.base->vx != 0.0 || out_.base->vy != 0.0);
  if (!out_.base && base_commanded_) out_.base = BaseCmd{};
  base_commanded_ = base_commanded;
  // Every operation composes rotations into the equilibrium point: keep it a rotation.
  ep_.linear() = orthonormalized(ep_.linear());
  out_.ep_active = ep_valid_ && has_goal_;
  out_.ep_hold = hold_;
  out_.X_WG_eq = ep_;
  out_.stiffness_scale = s_.stiffness_scale;
  status_.variant = variants_.empty() ? task::VariantId{} : variant().id();
  status_.variants_total = static_cast<uint32_t>(variants_.size());
  out_.status = status_;
  return out_;
}

OpContext Planner::context(const Inputs& in, double now, double dt) {
  return OpContext{s_, in, door_, variant(), goal_.strategy, now, dt, ep_, status_, out_, evidence_, shoulder_W()};
}

void Planner::begin_op(double now, const std::string& reason) {
  const task::Operation op = variant().ops[op_index_];
  Phase p = Phase::kGrasp;
  if (op == task::Operation::kTwist || op == task::Operation::kRotateLever || op == task::Operation::kRotateKnob)
    p = Phase::kOperateHandle;
  if (op == task::Operation::kPull || op == task::Operation::kPush) p = Phase::kOpen;
  enter(p, now, to_string(op), reason);
  status_.operation = op;
  switch (op) {
    case task::Operation::kGrasp: op_.emplace<GraspOp>(now); break;
    case task::Operation::kHook: op_.emplace<HookOp>(now); break;
    case task::Operation::kTwist: op_.emplace<TwistOp>(now); break;
    case task::Operation::kRotateLever: op_.emplace<RotateOp>(RotateOp::Handle::kLever); break;
    case task::Operation::kRotateKnob: op_.emplace<RotateOp>(RotateOp::Handle::kKnob); break;
    case task::Operation::kPull: op_.emplace<PullOp>(s_); break;
    case task::Operation::kPush:
      // A grasped handle is pushed along its arc; a hooked lever by seed 001's straight push.
      if (status_.grasped) op_.emplace<PullOp>(s_, PullOp::Sense::kPush);
      else op_.emplace<PushOp>();
      break;
    case task::Operation::kNone: op_ = std::monostate{}; break;
  }
  evidence_.goal_reached = false;
  status_.angle = 0.0;
  status_.travel = 0.0;
}

void Planner::do_op(const Inputs& in, double now, double dt) {
  if (!in.gripper) return;  // hold the last equilibrium point until the arm reports again
  OpContext c = context(in, now, dt);
  const OpResult r = std::visit(
      [&c](auto& op) {
        using Op = std::decay_t<decltype(op)>;
        if constexpr (std::is_same_v<Op, std::monostate> || std::is_same_v<Op, RetreatOp>) {
          return OpResult::kRunning;  // not an operation of the pattern: never in these phases
        } else {
          return op.step(c);
        }
      },
      op_);
  if (out_.base) {
    // An operation moved the base (a pull backs it away): dead-reckon it as the approach does.
    // The equilibrium point stays where it is in W, on the handle; home is a pose on the base.
    const Eigen::Vector3d step(out_.base->vx * dt, out_.base->vy * dt, 0.0);
    base_offset_W_ += step;
    X_home_.translation() += step;
  }
  if (!running() || status_.phase == Phase::kRetreat) return;
  if (r == OpResult::kMistake) {
    if (evidence_.turn_refused) turn_refused(now, status_.reason);
    else mistake(now, status_.reason, false);
    return;
  }
  if (r != OpResult::kDone) return;
  if (evidence_.direction_refused) {
    evidence_.direction_refused = false;
    if (switch_direction_in_place(now)) return;
  }
  if (op_index_ + 1 < variant().ops.size()) {
    ++op_index_;
    begin_op(now, status_.reason);  // the transition keeps why the last step ended
  } else {
    enter(Phase::kCheck, now, "check", status_.reason);
    op_ = std::monostate{};
  }
}

void Planner::do_retreat(const Inputs& in, double now, double dt) {
  auto* retreat = std::get_if<RetreatOp>(&op_);
  if (!in.gripper || retreat == nullptr) return;
  OpContext c = context(in, now, dt);
  switch (retreat->step(c, X_home_)) {
    case RetreatOp::Result::kRunning:
      return;
    case RetreatOp::Result::kBackedOff:
      // A task that ends on a door it moved stays here, released and backed off: the way home
      // may cross the door left open (seen: 109 N on a door a pull left at 31 degrees). A door
      // that never moved leaves the way home clear.
      if (after_ == After::kDone || (after_ == After::kFail && evidence_.door_motion_seen))
        end_task(after_ == After::kDone ? Phase::kDone : Phase::kFailed, after_outcome_, after_reason_);
      return;
    case RetreatOp::Result::kBumped:
      // A task that ends anyway ends there; else the way home goes on from where it stopped.
      if (after_ == After::kFail)
        end_task(Phase::kFailed, after_outcome_, after_reason_ + "; stopped short of the initial pose (bump)");
      return;
    case RetreatOp::Result::kHome:
      // Home before the next variant, a retry or the end of a task that did not move the door.
      if (after_ == After::kFail) {
        end_task(Phase::kFailed, after_outcome_, after_reason_);
        return;
      }
      if (after_ == After::kNextVariant) {
        variant_index_ = next_variant_after(variant_index_);
        mistakes_on_variant_ = 0;
      }
      evidence_.door_motion_seen = false;
      // Look again with the arm home: an observation made while the gripper was at the door can
      // take the gripper for the handle (seen: its 8 x 14 cm fingers, upright, pass the handle
      // filter), so only frames taken from now on count.
      look_ = Look::kFreshOrLast;
      last_observation_stamp_ = std::max(last_observation_stamp_, now);
      enter(Phase::kPerceive, now, "perceive", after_reason_);
      op_ = std::monostate{};
      return;
  }
}

}  // namespace ajar::planner
