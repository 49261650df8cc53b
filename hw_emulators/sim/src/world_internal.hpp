// Internals shared by world.cpp and world_sensors.cpp (MuJoCo ids, the noise generator).
#pragma once

#include <random>
#include <vector>

#include <mujoco/mujoco.h>

#include "ajar/sim/mjcf_builder.hpp"
#include "ajar/sim/world.hpp"

namespace ajar::sim {

struct World::Ids {
  int arm_qpos[7], arm_dof[7], arm_act[7];
  int finger_qpos[2], finger_dof[2], finger_act[2];
  int base_qpos[3] = {-1, -1, -1}, base_act[3] = {-1, -1, -1};
  int fixture_joint = -1, fixture_qpos = -1, fixture_dof = -1;
  int latch_joint = -1, latch_qpos = -1, latch_dof = -1;
  int handle_body = -1;
  std::vector<int> handle_geoms;
  int pad_geoms[4];
  int finger_body[2];
  int gripper_body = -1, ft_site = -1, tcp_site = -1, camera = -1;
  int ft_force_adr = -1, ft_torque_adr = -1;
  double fixture_stop = 0;   // [rad] or [m] upper range when unlatched
  double latch_play = 0;
  double latch_release = 0;  // |latch angle| past which the latch lets go
  bool latch_both_ways = false;
  bool locked = false;
  bool is_drawer = false;
  PadLayout pads;
};

struct World::Rng {
  explicit Rng(uint64_t seed) : engine(seed) {}
  std::mt19937_64 engine;
  std::normal_distribution<double> normal{0.0, 1.0};
};

}  // namespace ajar::sim
