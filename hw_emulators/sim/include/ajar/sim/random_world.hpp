// Random worlds for evaluation (`ajar world random --seed S -o FILE`). Ranges at least as wide as
// DoorGym's generator (door width 0.75-1.2 m, handle height 0.9-1.1 m, hinge damping 1.0-1.9
// N m s/rad, hinge spring 0.10-0.19 N m/rad, handle spring and friction), forces kept within
// what the building code allows for an interior door (22 N at the handle to swing it).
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
