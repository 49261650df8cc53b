#include "ajar/sim/random_world.hpp"

#include <algorithm>
#include <random>

#include "ajar/sim/world_file.hpp"

namespace ajar::sim {
namespace {
constexpr double kCodeForce = 22.0;  // [N] ADA 404.2.9 (22.2 N), latch retraction excluded
}

double opening_force_at_handle(const ajar::config::World& w, double angle) {
  if (!w.has_door()) return w.has_drawer() ? w.drawer().friction() : 0.0;
  const auto& d = w.door();
  double torque = d.friction() + d.spring() * angle;
  if (d.closer().enabled()) torque += d.closer().torque_closed() + d.closer().stiffness() * angle;
  const double arm = d.width() - d.handle().offset_from_edge();
  return torque / arm;
}

ajar::config::World random_world(uint64_t seed, const std::string& robot) {
  std::mt19937_64 rng(seed);
  auto U = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  auto coin = [&](double p) { return U(0, 1) < p; };
  ajar::config::World w;
  w.set_name("random_" + std::to_string(seed));
  w.set_robot(robot);
  auto* start = w.mutable_robot_start();
  start->set_yaw(U(-0.08, 0.08));
  if (coin(0.15)) {
    auto& d = *w.mutable_drawer();
    d.set_width(U(0.35, 0.8));
    d.set_height(U(0.14, 0.3));
    d.set_depth(U(0.35, 0.55));
    d.set_mass(U(2, 8));
    d.set_travel(U(0.25, std::min(0.45, d.depth() - 0.05)));
    d.set_friction(U(1, 8));
    d.set_damping(U(2, 10));
    d.set_front_height(U(0.8, 1.0));
    d.mutable_handle()->set_kind(coin(0.75) ? ajar::config::CABINET_BAR : ajar::config::PULL_HANDLE);
    d.mutable_handle()->set_friction(U(0.6, 1.2));
    // Far enough back that the arm can pull it 25 cm with the gripper level, to one side.
    start->set_x(-U(0.88, 0.95));
    start->set_y((coin(0.5) ? 1 : -1) * U(0.2, 0.3));
  } else {
    auto& d = *w.mutable_door();
    d.set_width(U(0.75, 1.2));
    d.set_height(U(2.0, 2.5));
    d.set_thickness(U(0.02, 0.045));
    d.set_mass(d.width() * d.height() * d.thickness() * U(200, 300));  // DoorGym density
    d.set_hinge(coin(0.5) ? ajar::config::HINGE_LEFT : ajar::config::HINGE_RIGHT);
    d.set_opens(coin(0.5) ? ajar::config::PUSH : ajar::config::PULL);
    d.set_damping(U(1.0, 1.9));
    d.set_spring(U(0.10, 0.19));
    d.set_friction(U(0.05, 0.5));
    auto& h = *d.mutable_handle();
    const double r = U(0, 1);
    h.set_kind(r < 0.6 ? ajar::config::LEVER : r < 0.85 ? ajar::config::KNOB : ajar::config::PULL_HANDLE);
    if (h.kind() == ajar::config::PULL_HANDLE) d.set_opens(ajar::config::PULL);
    h.set_height(U(0.9, 1.1));
    h.set_offset_from_edge(d.width() * U(0.10, 0.20));
    h.set_friction(U(0.5, 1.0));  // DoorGym knob friction
    if (h.kind() == ajar::config::LEVER) {
      h.set_length(U(0.10, 0.15));
      h.set_spring(U(0.8, 2.0));
      h.set_preload(U(0.1, 0.5));
      h.set_damping(U(0.01, 0.2));
      h.set_latch_angle(U(0.35, 0.7));
      h.set_max_angle(h.latch_angle() + U(0.15, 0.4));
      h.set_turn(coin(0.9) ? ajar::config::TURN_DOWN : ajar::config::TURN_UP);
    } else if (h.kind() == ajar::config::KNOB) {
      h.set_spring(U(1.0, 1.49) * 0.5);  // DoorGym's knob spring range, scaled for a 3 cm knob
      h.set_damping(U(0.01, 0.1));
      h.set_radius(U(0.025, 0.035));
      h.set_max_angle(U(1.31, 1.40));  // DoorGym knob rotation 75-80 deg
      h.set_latch_angle(h.max_angle() * U(0.5, 0.8));
      h.set_turn(coin(0.6) ? ajar::config::TURN_BOTH : (coin(0.5) ? ajar::config::TURN_DOWN : ajar::config::TURN_UP));
    }
    // Pull doors: stand back and to the latch side, so the door swings past the robot; push
    // doors: closer and nearly in front. (The ready pose's fingertips reach x = 0.69 m.)
    const double latch_side = d.hinge() == ajar::config::HINGE_RIGHT ? 1.0 : -1.0;
    if (d.opens() == ajar::config::PULL) {
      start->set_x(-U(0.76, 0.86));
      start->set_y(latch_side * U(0.15, 0.3));
    } else {
      start->set_x(-U(0.75, 0.82));
      start->set_y(latch_side * U(0.0, 0.2));
    }
    if (h.kind() == ajar::config::PULL_HANDLE || coin(0.3)) {
      auto& c = *d.mutable_closer();
      c.set_enabled(true);
      c.set_stiffness(U(0.5, 3.0));
      c.set_damping(U(2.0, 6.0));
      c.set_torque_closed(U(1.5, 4.0));
    }
  }
  apply_defaults(w);
  if (w.has_door()) {
    // Keep the swing within the code: scale the closer and spring down until the force needed at
    // 90 degrees is at most 22 N.
    auto& d = *w.mutable_door();
    for (int i = 0; i < 20 && opening_force_at_handle(w, 1.5708) > kCodeForce; ++i) {
      d.set_spring(d.spring() * 0.8);
      if (d.closer().enabled()) {
        d.mutable_closer()->set_torque_closed(d.closer().torque_closed() * 0.8);
        d.mutable_closer()->set_stiffness(d.closer().stiffness() * 0.8);
      }
    }
  }
  return w;
}

}  // namespace ajar::sim
