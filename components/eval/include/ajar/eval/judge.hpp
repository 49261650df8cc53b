// Judging a trial from the truth (DESIGN.md: "the monitor says what the robot believes; an
// evaluation says what happened, from sim/truth"):
//   OPENED            sim/truth's door angle reached 35 degrees or the drawer 25 cm, at any time
//                     within the sim-time limit (whatever the monitor said);
//   REPORTED_LOCKED / REPORTED_BLOCKED  a locked or blocked fixture whose first final task/event
//                     was LOCKED / BLOCKED (either counts as detected: it cannot be opened);
//   FALSE_LOCKED      an openable fixture, not opened, reported LOCKED or BLOCKED;
//   TIMED_OUT         no final event before the sim-time limit;
//   FAILED            anything else (a final FAIL / PARTIAL / SUCCESS short of the threshold, a
//                     deployment that stopped, a locked door reported otherwise).
// Only samples at or before the sim-time limit count, so where eval's stop lands does not matter.
#pragma once

#include "ajar/eval/trial_record.hpp"
#include "ajar/sim/world_truth.hpp"
#include "config/eval.pb.h"
#include "config/world.pb.h"

namespace ajar::eval {

inline constexpr double kDoorOpenedAngle = 0.610865238;  // [rad] 35 degrees
inline constexpr double kDrawerOpenedTravel = 0.25;      // [m]
inline constexpr double kForceLimit = 45.0;              // [N] seed 001's limit at the handle

/// Fills `trial`'s world fields (fixture, handle type, direction, hinge, locked, blocked, closer,
/// openable) from the world (defaults applied).
void describe_world(const ajar::config::World& world, ajar::config::Trial& trial);

/// Fills the outcome and every figure of `trial` from `record`, for a world described by
/// describe_world; `truth` is the world's true handle (perception's error is measured against it);
/// `sim_time_limit` [s] cuts the record.
void judge(const TrialRecord& record, const ajar::sim::HandleTruth& truth, double sim_time_limit,
           ajar::config::Trial& trial);

/// The monitor's verdict name says what the outcome says (SUCCESS for OPENED, LOCKED for
/// REPORTED_LOCKED, ...; FAILED matches FAIL or PARTIAL, TIMED_OUT no verdict).
bool monitor_agrees(ajar::config::TrialOutcome outcome, const std::string& final_event);

}  // namespace ajar::eval
