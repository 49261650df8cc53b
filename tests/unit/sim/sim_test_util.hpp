// Shared helpers of the sim unit tests: world paths, holding the arm still.
#pragma once

#include <array>
#include <memory>
#include <string>

#include "ajar/sim/world.hpp"

namespace ajar::sim::test {

/// hw_emulators/worlds/<name>.pbtxt under AJAR_SOURCE_DIR (CTest sets it; else the cwd).
std::string world_path(const std::string& name);
std::unique_ptr<World> load(const std::string& name, const World::Options& options = {},
                            const ajar::config::WorldOverrides& overrides = {});
/// Ideal sensors (no noise, no bias).
ajar::config::WorldOverrides noise_off();
/// One step holding the arm at q_hold: gravity compensation plus a stiff joint PD.
void hold_step(World& w, const std::array<double, 7>& q_hold);
std::array<double, 7> start_q(const World& w);

}  // namespace ajar::sim::test
