#include "ajar/sim/random_world.hpp"

#include <algorithm>
#include <random>

#include "ajar/sim/world_file.hpp"

namespace ajar::sim {
namespace {

constexpr double kCodeForce = 22.0;  // [N] ADA 404.2.9 (22.2 N), latch retraction excluded
using ajar::config::Handle;

// Draws with one generator in a fixed order: the same seed, the same world.
struct Draw {
  std::mt19937_64 rng;
  double U(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }
  bool coin(double p) { return U(0, 1) < p; }
};

void draw_knob(Draw& r, Handle& h) {
  h.set_kind(ajar::config::KNOB);
  h.set_radius(r.U(0.024, 0.035));
  h.set_spring(r.U(1.0, 1.49) * 0.5);  // DoorGym's knob spring range, scaled for a 3 cm knob
  h.set_damping(r.U(0.01, 0.1));
  h.set_max_angle(r.U(1.31, 1.40));    // DoorGym knob rotation 75-80 deg
  h.set_latch_angle(h.max_angle() * r.U(0.5, 0.8));
  h.set_turn(r.coin(0.5) ? ajar::config::TURN_BOTH : (r.coin(0.5) ? ajar::config::TURN_DOWN : ajar::config::TURN_UP));
}

void draw_drawer(Draw& r, ajar::config::World& w, double handle_height) {
  auto& d = *w.mutable_drawer();
  auto& h = *d.mutable_handle();
  const double k = r.U(0, 1);
  h.set_kind(k < 0.5 ? ajar::config::CABINET_BAR : k < 0.75 ? ajar::config::PULL_HANDLE : ajar::config::KNOB);
  d.set_width(r.U(0.35, 0.8));
  d.set_height(h.kind() == ajar::config::PULL_HANDLE ? r.U(0.22, 0.35) : r.U(0.14, 0.3));
  d.set_depth(r.U(0.35, 0.55));
  d.set_mass(r.U(2, 8));
  d.set_travel(r.U(0.3, std::min(0.45, d.depth() - 0.05)));
  d.set_friction(r.U(1, 8));
  d.set_damping(r.U(2, 10));
  d.set_front_height(handle_height);
  if (h.kind() == ajar::config::CABINET_BAR) h.set_length(r.U(0.10, std::min(0.25, d.width() - 0.1)));
  if (h.kind() == ajar::config::PULL_HANDLE) h.set_length(r.U(0.10, std::min(0.2, d.height() - 0.06)));
  if (h.kind() == ajar::config::KNOB) draw_knob(r, h);
  h.set_friction(r.U(0.6, 1.2));
}

void draw_door(Draw& r, ajar::config::World& w, double handle_height) {
  auto& d = *w.mutable_door();
  d.set_width(r.U(0.75, 1.2));
  d.set_height(r.U(2.0, 2.5));
  d.set_thickness(r.U(0.02, 0.045));
  d.set_mass(d.width() * d.height() * d.thickness() * r.U(200, 300));  // DoorGym density
  d.set_hinge(r.coin(0.5) ? ajar::config::HINGE_LEFT : ajar::config::HINGE_RIGHT);
  d.set_opens(r.coin(0.5) ? ajar::config::PUSH : ajar::config::PULL);
  d.set_damping(r.U(1.0, 1.9));
  d.set_spring(r.U(0.10, 0.19));
  d.set_friction(r.U(0.05, 0.5));
  auto& h = *d.mutable_handle();
  const double k = r.U(0, 1);
  h.set_height(handle_height);
  h.set_offset_from_edge(d.width() * r.U(0.10, 0.20));
  if (k < 0.5) {
    h.set_kind(ajar::config::LEVER);
    h.set_length(r.U(0.10, 0.15));
    h.set_spring(r.U(0.8, 2.0));
    h.set_preload(r.U(0.1, 0.5));
    h.set_damping(r.U(0.01, 0.2));
    h.set_latch_angle(r.U(0.35, 0.7));
    h.set_max_angle(h.latch_angle() + r.U(0.15, 0.4));
    h.set_turn(r.coin(0.7) ? ajar::config::TURN_DOWN : ajar::config::TURN_UP);
  } else if (k < 0.8) {
    draw_knob(r, h);
  } else {
    h.set_kind(ajar::config::PULL_HANDLE);
    h.set_length(r.U(0.15, 0.30));
    d.set_opens(ajar::config::PULL);  // a fixed handle is pulled; its push side has a plate
  }
  h.set_friction(r.U(0.5, 1.0));  // DoorGym knob friction
  if (h.kind() == ajar::config::PULL_HANDLE || r.coin(0.3)) {
    auto& c = *d.mutable_closer();
    c.set_enabled(true);
    c.set_stiffness(r.U(0.5, 3.0));
    c.set_damping(r.U(2.0, 6.0));
    c.set_torque_closed(r.U(1.5, 4.0));
  }
}

}  // namespace

double opening_force_at_handle(const ajar::config::World& w, double angle) {
  if (!w.has_door()) return w.has_drawer() ? w.drawer().friction() : 0.0;
  const auto& d = w.door();
  double torque = d.friction() + d.spring() * angle;
  if (d.closer().enabled()) torque += d.closer().torque_closed() + d.closer().stiffness() * angle;
  const double arm = d.width() - d.handle().offset_from_edge();
  return torque / arm;
}

ajar::config::World random_world(uint64_t seed, const std::string& robot) {
  Draw r{std::mt19937_64(seed)};
  ajar::config::World w;
  w.set_name("random_" + std::to_string(seed));
  w.set_robot(robot);
  const bool drawer = r.coin(0.25);
  const double handle_height = r.U(0.85, 1.15);
  if (drawer) draw_drawer(r, w, handle_height);
  else draw_door(r, w, handle_height);
  auto* start = w.mutable_robot_start();
  start->set_x(-r.U(0.75, 1.5));
  start->set_y(r.U(-0.35, 0.35));
  start->set_yaw(r.U(-0.15, 0.15));
  const double state = r.U(0, 1);
  const bool locked = state < 0.15, blocked = !locked && state < 0.25;
  if (drawer) {
    w.mutable_drawer()->set_locked(locked);
    if (blocked) w.mutable_drawer()->set_blocked_at(r.U(0.04, 0.12));
  } else {
    w.mutable_door()->set_locked(locked);
    if (blocked) w.mutable_door()->set_blocked_at(r.U(0.12, 0.35));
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
