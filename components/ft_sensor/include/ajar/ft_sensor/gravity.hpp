// Gravity load of the gripper below the F/T sensor and the sensor -> world rotation
// (seed 000 section V: "we deduct its weight from the sensor values before transforming them
// from the local coordinate system to world coordinates").
// Sign convention (contract with the emulated world, device::msg::RawWrench): the sensor reports
// the wrench that everything below it (gripper weight + contact) applies to its tool side,
// expressed in S, torque about the origin of S. A gripper of mass m with centre of mass c_S
// therefore reads
//   f_g_S = m * R_WS^T * (0, 0, -g),   tau_g_S = c_S x f_g_S,
// and the external (contact) wrench is the reading minus that load.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "ajar/ft_sensor/filters.hpp"

namespace ajar::ft_sensor {

struct GripperLoad {
  double mass_kg = 0.9;                                 // robots/iiwa14.pbtxt gripper body
  Eigen::Vector3d com_S = Eigen::Vector3d(0, 0, 0.055);  // [m] in S
  double gravity = 9.81;                                // [m/s^2], along -z of W
};

// The wrench the gripper's weight applies to the sensor, in S, for sensor orientation R_WS.
Vector6 gravity_wrench_S(const GripperLoad& load, const Eigen::Matrix3d& R_WS);

// Re-expresses a wrench given in S in W (same point: the sensor origin): f_W = R_WS f_S,
// tau_W = R_WS tau_S.
Vector6 rotate_to_world(const Vector6& wrench_S, const Eigen::Matrix3d& R_WS);

}  // namespace ajar::ft_sensor
