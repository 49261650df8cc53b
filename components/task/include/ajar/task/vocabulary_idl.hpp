// The vocabulary (vocabulary.hpp) on the wire: conversions to and from the numbers of
// task/status (idl/msg/ajar/TaskStatus.idl) and task/event (SemanticEvent.idl), and the
// static_asserts that keep both numberings equal, so a value added on one side and not the other
// stops the build. For nodes only: it includes the generated DDS types (link ajar_msgs).
#pragma once

#include "ajar/SemanticEvent.h"
#include "ajar/TaskStatus.h"
#include "ajar/task/vocabulary.hpp"

namespace ajar::task {

namespace idl_status = ajar::msg::TaskStatus_Constants;
namespace idl_event = ajar::msg::SemanticEvent_Constants;

template <class Enum>
constexpr uint8_t wire(Enum e) { return static_cast<uint8_t>(e); }

static_assert(wire(Phase::kIdle) == idl_status::IDLE && wire(Phase::kPerceive) == idl_status::PERCEIVE &&
              wire(Phase::kApproach) == idl_status::APPROACH && wire(Phase::kGrasp) == idl_status::GRASP &&
              wire(Phase::kOperateHandle) == idl_status::OPERATE_HANDLE && wire(Phase::kOpen) == idl_status::OPEN &&
              wire(Phase::kCheck) == idl_status::CHECK && wire(Phase::kRetreat) == idl_status::RETREAT &&
              wire(Phase::kDone) == idl_status::DONE && wire(Phase::kFailed) == idl_status::FAILED);
static_assert(wire(Operation::kNone) == idl_status::OP_NONE && wire(Operation::kGrasp) == idl_status::OP_GRASP &&
              wire(Operation::kHook) == idl_status::OP_HOOK && wire(Operation::kTwist) == idl_status::OP_TWIST &&
              wire(Operation::kRotateLever) == idl_status::OP_ROTATE_LEVER &&
              wire(Operation::kRotateKnob) == idl_status::OP_ROTATE_KNOB &&
              wire(Operation::kPull) == idl_status::OP_PULL && wire(Operation::kPush) == idl_status::OP_PUSH);
static_assert(wire(Direction::kAuto) == idl_status::DIRECTION_AUTO &&
              wire(Direction::kPush) == idl_status::DIRECTION_PUSH &&
              wire(Direction::kPull) == idl_status::DIRECTION_PULL);
static_assert(wire(Side::kNone) == idl_status::SIDE_NONE && wire(Side::kLeft) == idl_status::SIDE_LEFT &&
              wire(Side::kRight) == idl_status::SIDE_RIGHT && wire(Side::kDown) == idl_status::SIDE_DOWN &&
              wire(Side::kUp) == idl_status::SIDE_UP && wire(Side::kCounterClockwise) == idl_status::SIDE_CCW &&
              wire(Side::kClockwise) == idl_status::SIDE_CW);
static_assert(wire(ObjectKind::kUnknown) == idl_status::KIND_UNKNOWN &&
              wire(ObjectKind::kDoor) == idl_status::KIND_DOOR && wire(ObjectKind::kDrawer) == idl_status::KIND_DRAWER);
static_assert(wire(Outcome::kNone) == idl_status::OUTCOME_NONE && wire(Outcome::kSuccess) == idl_status::OUTCOME_SUCCESS &&
              wire(Outcome::kPartial) == idl_status::OUTCOME_PARTIAL && wire(Outcome::kLocked) == idl_status::OUTCOME_LOCKED &&
              wire(Outcome::kBlocked) == idl_status::OUTCOME_BLOCKED &&
              wire(Outcome::kMistakes) == idl_status::OUTCOME_MISTAKES &&
              wire(Outcome::kTimeout) == idl_status::OUTCOME_TIMEOUT &&
              wire(Outcome::kSensorLost) == idl_status::OUTCOME_SENSOR_LOST &&
              wire(Outcome::kComponentLost) == idl_status::OUTCOME_COMPONENT_LOST &&
              wire(Outcome::kCancelled) == idl_status::OUTCOME_CANCELLED &&
              wire(Outcome::kNotFound) == idl_status::OUTCOME_NOT_FOUND &&
              wire(Outcome::kNoArm) == idl_status::OUTCOME_NO_ARM &&
              wire(Outcome::kNoPattern) == idl_status::OUTCOME_NO_PATTERN &&
              wire(Outcome::kOutOfReach) == idl_status::OUTCOME_OUT_OF_REACH);
static_assert(wire(EventKind::kSuccess) == idl_event::SUCCESS && wire(EventKind::kFail) == idl_event::FAIL &&
              wire(EventKind::kPartial) == idl_event::PARTIAL && wire(EventKind::kSlip) == idl_event::SLIP &&
              wire(EventKind::kLocked) == idl_event::LOCKED && wire(EventKind::kBlocked) == idl_event::BLOCKED &&
              wire(EventKind::kWrongDirection) == idl_event::WRONG_DIRECTION &&
              wire(EventKind::kSensorLost) == idl_event::SENSOR_LOST &&
              wire(EventKind::kComponentLost) == idl_event::COMPONENT_LOST);

// From the wire: a number outside the vocabulary (a newer writer) reads as its "none" value, or
// false for the event kinds, rather than as an enum value no switch handles.
constexpr Phase phase_from_wire(uint8_t v) { return v <= wire(Phase::kFailed) ? Phase(v) : Phase::kIdle; }
constexpr Operation operation_from_wire(uint8_t v) {
  return v <= wire(Operation::kPush) ? Operation(v) : Operation::kNone;
}
constexpr Direction direction_from_wire(uint8_t v) {
  return v <= wire(Direction::kPull) ? Direction(v) : Direction::kAuto;
}
constexpr Side side_from_wire(uint8_t v) { return v <= wire(Side::kClockwise) ? Side(v) : Side::kNone; }
constexpr ObjectKind object_kind_from_wire(uint8_t v) {
  return v <= wire(ObjectKind::kDrawer) ? ObjectKind(v) : ObjectKind::kUnknown;
}
constexpr Outcome outcome_from_wire(uint8_t v) {
  return v <= wire(Outcome::kOutOfReach) ? Outcome(v) : Outcome::kNone;
}
constexpr bool event_kind_from_wire(uint8_t v, EventKind& out) {
  if (v > wire(EventKind::kComponentLost)) return false;
  out = EventKind(v);
  return true;
}

}  // namespace ajar::task
