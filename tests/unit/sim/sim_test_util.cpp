#include "sim_test_util.hpp"

#include <cstdlib>

namespace ajar::sim::test {

std::string world_path(const std::string& name) {
  const char* root = std::getenv("AJAR_SOURCE_DIR");
  return std::string(root ? root : ".") + "/hw_emulators/worlds/" + name + ".pbtxt";
}

std::unique_ptr<World> load(const std::string& name, const World::Options& options,
                            const ajar::config::WorldOverrides& overrides) {
  return World::load(world_path(name), options, overrides);
}

ajar::config::WorldOverrides noise_off() {
  ajar::config::WorldOverrides o;
  o.set_noise_off(true);
  return o;
}

void hold_step(World& w, const std::array<double, 7>& q_hold) {
  const ArmReading a = w.arm();
  auto tau = w.gravity_compensation();
  for (int i = 0; i < 7; ++i) tau[i] += 300.0 * (q_hold[i] - a.q[i]) - 30.0 * a.qdot[i];
  w.set_arm_torque(tau);
  w.step();
}

std::array<double, 7> start_q(const World& w) {
  std::array<double, 7> q{};
  for (int i = 0; i < 7; ++i) q[i] = w.config().robot_start().q(i);
  return q;
}

}  // namespace ajar::sim::test
