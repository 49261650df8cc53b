// Random worlds for evaluation (`ajar world random --seed S -o FILE`, `ajar eval`). What a
// building has, in these proportions:
//   doors 75 %: lever 50 % (turning down 70 %, up 30 %), knob 30 % (radius 2.4-3.5 cm; unlatching
//               either way 50 %, one way 50 %), vertical pull handle 20 % (15-30 cm, no latch,
//               always a pull door with a closer); push or pull 50/50; hinge left or right 50/50;
//               a closer on 30 % of the others; width 0.75-1.2 m, height 2.0-2.5 m, hinge damping,
//               spring and handle friction as DoorGym's generator draws them;
//   drawers 25 %: horizontal bar 50 %, vertical pull handle 25 %, knob 25 % (fixed);
//   handle height 0.85-1.15 m (a drawer's handle is at the centre of its front);
//   the robot 0.75-1.5 m before the door face (the planner drives the base where the arm does not
//   reach: write the worlds with a robot that has a base, robots/iiwa14_mobile.pbtxt), up to
//   0.35 m to either side of the handle, facing the door within +-0.15 rad;
//   15 % locked, 10 % blocked (a door stopped at 7-20 degrees, a drawer at 4-12 cm), the others
//   openable; forces to swing a door kept within what the building code allows (22 N at 90 deg).
#pragma once

#include <cstdint>
#include <string>

#include "config/world.pb.h"

namespace ajar::sim {

/// The same seed gives the same world (on one standard library). `robot` is written as is.
ajar::config::World random_world(uint64_t seed, const std::string& robot);

/// Largest steady force [N] needed at the handle to keep the door swinging slowly at `angle`
/// (friction, spring and closer over the handle's lever arm): the building-code check.
double opening_force_at_handle(const ajar::config::World& world, double angle);

}  // namespace ajar::sim
