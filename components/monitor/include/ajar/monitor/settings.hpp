// The monitor's settings, resolved from ajar::config::MonitorParameters (idl/config/monitor.proto:
// a field left at 0 keeps the default here). Defaults are the papers' numbers (seeds 000-002) or,
// where a paper gives none, what the emulated worlds need. SI units; [1] = a dimensionless fraction.
#pragma once

#include <cstdint>
#include <string>

#include "config/monitor.pb.h"

namespace ajar::monitor {

struct MonitorSettings {
  // SLIP (detectors/slip.hpp)
  double slip_force_threshold = 0.5;  // [N] per finger total, Procedure 2 SLIP FORCE THRESHOLD
  double slip_persistence = 0.05;     // [s] both fingers below it this long: one low sample is noise

  // WRONG_DIRECTION (detectors/wrong_direction.hpp)
  double force_limit = 45.0;          // [N] |F| at which the planner stops a motion (seed 001)
  // [1] of force_limit: the planner stops a motion short of force_limit (its force_stop_margin),
  // so a rotation against its stop may never show the full limit.
  double wrong_direction_force_fraction = 0.9;
  double wrong_direction_travel = 0.015;  // [m] a rotation that moved less than this hit its stop

  // LOCKED (detectors/locked.hpp)
  double locked_force = 27.0;         // [N] a variant that reached this without motion failed

  // door motion, for LOCKED and the verdict
  double motion_travel = 0.05;        // [m] gripper travel in OPEN that proves the door moved
  uint32_t motion_points = 20;        // door/motion moved scan points that prove the door moved

  // BLOCKED (detectors/blocked.hpp)
  double blocked_window = 0.5;        // [s] progress and force rise are measured over this window
  // [1] of blocked_window: the oldest sample kept is at most blocked_window old, and samples come
  // at the step period, so the window counts as full a little before it spans blocked_window.
  double blocked_window_fill = 0.9;
  double blocked_progress = 0.005;    // [m] less travel than this in the window = stopped
  double blocked_force = 25.0;        // [N] |F| at least this ...
  double blocked_rise = 2.0;          // [N] ... having risen at least this in the window

  // SENSOR_LOST (detectors/sensor_watchdog.hpp)
  double sensor_deadline = 0.5;           // [s] a stream seen during the task, silent this long
  double sensor_startup_deadline = 10.0;  // [s] a stream never seen since the task began

  // verdict (detectors/verdict.hpp)
  double success_angle = 35.0 * 3.14159265358979323846 / 180.0;  // [rad] door open (seed 000)
  double success_travel = 0.25;       // [m] drawer open (seed 000)
  // [1] of success_angle and success_travel: the planner ends the opening on its own criteria
  // (door_done_angle, drawer_done_travel) and may stop a little short of the monitor's.
  double success_fraction = 0.95;
  double push_success_travel = 0.25;  // [m] pushed this far with door motion = open
  // [1] of push_success_travel: a push ends by distance along a straight line that a swinging
  // door leaves, so the gripper may stop well short of it.
  double push_success_fraction = 0.8;
  double partial_travel = 0.03;       // [m] moved this much = partial rather than fail
};

// Fills `out` from `p` (defaults for fields at 0); false with `error` naming the field otherwise.
bool resolve_settings(const ajar::config::MonitorParameters& p, MonitorSettings& out,
                      std::string& error);

}  // namespace ajar::monitor
